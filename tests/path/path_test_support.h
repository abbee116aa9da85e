#pragma once

// Shared pieces of the camera path tests: an independent reference evaluation of the curves
// (Bernstein sums and the seed's recursive Cox-de Boor definition, no spline/ kernels), arc
// length by dense polylines of those positions, the curves of paths/*.yaml built in code,
// angles, and printing for failure messages.

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <span>
#include <sstream>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "path/camera_path.h"
#include "path/frame_sampler.h"
#include "path/path_curve.h"
#include "spline/knots.h"
#include "support/value_text.h"

namespace flypath::path::testing {

using flypath::testing::kSeed;

// --- Printing --------------------------------------------------------------------------------

using flypath::testing::text;  // numbers and point lists (support/value_text.h)

inline std::string text(const PathCurve& curve) {
  return std::string(curveTypeName(curve.type())) + " order=" + std::to_string(curve.order()) +
         " knots=" + text(curve.knots()) + " points=" + text(curve.controlPoints()) +
         " weights=" + text(curve.weights());
}

inline std::string text(const CameraFrame& f) {
  std::ostringstream out;
  out.precision(17);
  out << "frame " << f.frame << " time=" << f.timeSeconds << " t=" << f.t << " s=" << f.s
      << " p=" << text(f.position) << " g=" << text(f.gaze) << " u=" << text(f.up)
      << " r=" << text(f.right) << " speed=" << f.speed;
  return out.str();
}

// --- Angles ----------------------------------------------------------------------------------

// The angle between two non-zero vectors in degrees, accurate also for tiny angles.
inline double angleDegrees(const glm::dvec3& a, const glm::dvec3& b) {
  const double radians = std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
  return radians * 180.0 / std::numbers::pi;
}

inline bool isFinite(const glm::dvec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// --- Reference evaluation --------------------------------------------------------------------

// N_{k,m}(t) by the seed's recursion with N_{k,1}(t) = 1 for t_k < t <= t_{k+1}, or, with
// `rightLimit`, for t_k <= t < t_{k+1} (0/0 := 0).
inline double referenceBasis(std::span<const double> knots, int k, int order, double t,
                             bool rightLimit) {
  if (order == 1)
    return (rightLimit ? (knots[k] <= t && t < knots[k + 1]) : (knots[k] < t && t <= knots[k + 1]))
               ? 1.0
               : 0.0;
  double value = 0.0;
  const double leftWidth = knots[k + order - 1] - knots[k];
  if (leftWidth != 0.0)
    value += (t - knots[k]) / leftWidth * referenceBasis(knots, k, order - 1, t, rightLimit);
  const double rightWidth = knots[k + order] - knots[k + 1];
  if (rightWidth != 0.0)
    value += (knots[k + order] - t) / rightWidth *
             referenceBasis(knots, k + 1, order - 1, t, rightLimit);
  return value;
}

// P(t) straight from the definitions: sum_k B_k^L(t) P_k for a Bezier curve,
// sum_k w_k P_k N_{k,m}(t) / sum_k w_k N_{k,m}(t) for B-splines (all w_k = 1) and NURBS.
// t must lie in the domain.
inline glm::dvec3 referencePoint(const PathCurve& curve, double t) {
  const std::vector<glm::dvec3>& points = curve.controlPoints();
  if (curve.type() == CurveType::Bezier) {
    const int degree = static_cast<int>(points.size()) - 1;
    glm::dvec3 sum(0.0);
    double binomial = 1.0;
    for (int k = 0; k <= degree; ++k) {
      sum += binomial * std::pow(1.0 - t, degree - k) * std::pow(t, k) * points[k];
      binomial = binomial * (degree - k) / (k + 1);
    }
    return sum;
  }
  const std::vector<double> knots = curve.knots();
  const std::vector<double> weights = curve.weights();
  const bool atStart = t <= curve.domain().begin;
  glm::dvec3 numerator(0.0);
  double denominator = 0.0;
  for (size_t k = 0; k < points.size(); ++k) {
    const double n =
        weights[k] * referenceBasis(knots, static_cast<int>(k), curve.order(), t, atStart);
    numerator += n * points[k];
    denominator += n;
  }
  return numerator / denominator;
}

// The length of the curve between parameters a <= b, from polylines through reference points:
// [a, b] is cut at the curve's breakpoints (where the curve may have a corner), and on each
// piece a polyline of `segments` chords is Richardson-extrapolated with the half as fine one
// (the chord error of a smooth piece is O(h^2)). Independent of spline::ArcLengthTable and
// of the spline kernels.
inline double polylineLength(const PathCurve& curve, double a, double b, int segments) {
  auto chords = [&](double lo, double hi, int n) {
    double sum = 0.0;
    glm::dvec3 previous = referencePoint(curve, lo);
    for (int j = 1; j <= n; ++j) {
      const double t = j == n ? hi : lo + (hi - lo) * j / n;
      const glm::dvec3 p = referencePoint(curve, t);
      sum += glm::length(p - previous);
      previous = p;
    }
    return sum;
  };
  std::vector<double> cuts{a};
  for (double knot : curve.breakpoints())
    if (knot > a && knot < b) cuts.push_back(knot);
  cuts.push_back(b);
  double length = 0.0;
  for (size_t j = 0; j + 1 < cuts.size(); ++j) {
    const int n = std::max(8, 2 * static_cast<int>(segments / (cuts.size() - 1) / 2));
    const double fine = chords(cuts[j], cuts[j + 1], n);
    const double coarse = chords(cuts[j], cuts[j + 1], n / 2);
    length += fine + (fine - coarse) / 3.0;
  }
  return length;
}

// --- Curves ----------------------------------------------------------------------------------

// The full circle of `radius` about `center` in the plane spanned by the unit vectors `a`
// (the start direction from the centre) and `b` (the direction of motion at the start): the
// nine-point rational quadratic NURBS with knots 0,0,0,1,1,2,2,3,3,4,4,4. At t = 0, 1, 2, 3
// the camera is at centre + radius * (a, b, -a, -b) moving along (b, -a, -b, a).
inline PathCurve circle(const glm::dvec3& center, double radius, const glm::dvec3& a,
                        const glm::dvec3& b) {
  const double square[9][2] = {{1, 0},   {1, 1},  {0, 1},  {-1, 1}, {-1, 0},
                               {-1, -1}, {0, -1}, {1, -1}, {1, 0}};
  spline::NurbsCurve nurbs;
  nurbs.order = 3;
  nurbs.knots = {0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4};
  for (int j = 0; j < 9; ++j) {
    nurbs.points.push_back(center + radius * (square[j][0] * a + square[j][1] * b));
    nurbs.weights.push_back(j % 2 == 0 ? 1.0 : std::sqrt(0.5));
  }
  return PathCurve(nurbs);
}

// An open (standard knot) B-spline of `order` through `points`.
inline PathCurve openBSpline(std::vector<glm::dvec3> points, int order = 4) {
  const int count = static_cast<int>(points.size());
  return PathCurve(
      spline::BSplineCurve{order, spline::standardKnots(count, order), std::move(points)});
}

// The curves of paths/*.yaml, built in code.
inline PathCurve flythroughCurve() {
  return openBSpline({{-14, -10, 3},
                      {-6, -12, 2.5},
                      {4, -9, 2},
                      {10, -2, 2.5},
                      {8, 6, 3.5},
                      {0.5, 8, 3.6},
                      {-5, -1, 3}});
}

inline PathCurve verticalLoopCurve() {
  return openBSpline({{-30, 0, 3},
                      {-15, 0, 3},
                      {0, 0, 3},
                      {10, 0, 6},
                      {12, 1, 16},
                      {0, 2, 24},
                      {-12, 3, 16},
                      {-10, 4, 6},
                      {0, 5, 3},
                      {15, 6, 3},
                      {30, 6, 3}});
}

inline PathCurve bezierArcCurve() {
  return PathCurve(spline::BezierCurve{{{-12, -8, 1.5}, {-4, 10, 3}, {6, -10, 5}, {12, 6, 2}}});
}

// paths/orbit.yaml: radius 12 about (0, 0, 4), counter-clockwise from (12, 0, 4).
inline PathCurve orbitCurve() {
  return circle({0, 0, 4}, 12.0, {1, 0, 0}, {0, 1, 0});
}

// A random open B-spline of order 2 ... 5 over order ... order+5 points in [-10, 10]^3.
inline PathCurve randomOpenBSpline(std::mt19937& rng) {
  const int order = std::uniform_int_distribution<int>(2, 5)(rng);
  const int count = order + std::uniform_int_distribution<int>(0, 5)(rng);
  std::uniform_real_distribution<double> coordinate(-10.0, 10.0);
  std::vector<glm::dvec3> points;
  for (int j = 0; j < count; ++j)
    points.emplace_back(coordinate(rng), coordinate(rng), coordinate(rng));
  return openBSpline(std::move(points), order);
}

// --- Paths -----------------------------------------------------------------------------------

inline CameraPath makePath(PathCurve curve, int frameCount, double fps = 24.0,
                           Timing timing = Timing::ArcLength, Easing easing = Easing::None) {
  CameraPath path{std::move(curve), fps, frameCount, timing, easing, {}, {}, {}};
  path.source.file = SourceLoc{"x.yaml", 0, 0};
  path.source.curve = SourceLoc{"x.yaml", 7, 11};
  path.source.lookAt = SourceLoc{"x.yaml", 12, 13};
  return path;
}

}  // namespace flypath::path::testing
