#include "plot/plot_samples.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

namespace flypath::plot {

namespace {

double curvatureAt(const path::PathCurve& curve, double t) {
  const spline::CurveDerivatives d = curve.evaluate(t, 2);
  const double speed = glm::length(d.first);
  if (!(speed > 1e-300)) return std::numeric_limits<double>::quiet_NaN();
  return glm::length(glm::cross(d.first, d.second)) / (speed * speed * speed);
}

}  // namespace

std::vector<CurveSample> sampleForPlot(const path::CameraPath& path,
                                       const path::SampledPath& sampled, int minCount) {
  const std::vector<path::CameraFrame>& frames = sampled.frames;
  std::vector<CurveSample> samples;
  if (frames.empty()) return samples;
  const int gaps = static_cast<int>(frames.size()) - 1;
  const int perGap = gaps > 0 ? std::max(1, (minCount + gaps - 1) / gaps) : 1;
  samples.reserve(static_cast<size_t>(gaps * perGap + 1));
  for (size_t f = 0; f < frames.size(); ++f) {
    const path::CameraFrame& a = frames[f];
    const int steps = f + 1 < frames.size() ? perGap : 1;
    for (int k = 0; k < steps; ++k) {
      const double u = static_cast<double>(k) / perGap;
      const path::CameraFrame& b = f + 1 < frames.size() ? frames[f + 1] : a;
      CurveSample s;
      s.t = a.t + u * (b.t - a.t);
      s.timeSeconds = a.timeSeconds + u * (b.timeSeconds - a.timeSeconds);
      s.speed = a.speed + u * (b.speed - a.speed);
      // Frames keep their own sampled positions; in between, the curve itself.
      s.position = k == 0 ? a.position : path.curve.evaluate(s.t, 0).position;
      s.curvature = curvatureAt(path.curve, s.t);
      samples.push_back(s);
    }
  }
  return samples;
}

std::vector<glm::dvec3> knotPositions(const path::PathCurve& curve) {
  std::vector<glm::dvec3> points;
  const std::vector<double> breaks = curve.breakpoints();
  for (size_t k = 1; k + 1 < breaks.size(); ++k)
    points.push_back(curve.evaluate(breaks[k], 0).position);
  return points;
}

}  // namespace flypath::plot
