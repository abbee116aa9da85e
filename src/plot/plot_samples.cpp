#include "plot/plot_samples.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

namespace flypath::plot {

namespace {

double curvature(const spline::CurveDerivatives& d) {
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
  const spline::ArcLengthTable arcLength = path.curve.arcLengthTable();
  samples.reserve(static_cast<size_t>(gaps * perGap + 1));
  for (size_t f = 0; f < frames.size(); ++f) {
    const int steps = f + 1 < frames.size() ? perGap : 1;
    for (int k = 0; k < steps; ++k) {
      CurveSample s;
      if (k == 0) {
        // The frame itself, as sampled.
        s.timeSeconds = frames[f].timeSeconds;
        s.t = frames[f].t;
        s.position = frames[f].position;
        s.speed = frames[f].speed;
        s.curvature = curvature(path.curve.evaluate(s.t, 2));
      } else {
        // Between frames, the motion at that time exactly (timing, easing, arc length).
        s.timeSeconds = (static_cast<double>(f) + static_cast<double>(k) / perGap) / path.fps;
        const path::PathMotion motion = path::motionAt(path, arcLength, s.timeSeconds, 2);
        s.t = motion.t;
        s.position = motion.curve.position;
        s.speed = motion.speed;
        s.curvature = curvature(motion.curve);
      }
      s.fovYDegrees = path.camera.fovYDegrees.valueAt(s.timeSeconds);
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
