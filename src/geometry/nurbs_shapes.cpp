#include "geometry/nurbs_shapes.h"

#include <cmath>
#include <numbers>
#include <string>

#include <glm/geometric.hpp>

#include "core/error.h"
#include "spline/finite.h"
#include "spline/knots.h"

namespace flypath::geometry {

namespace {

// The 9 control points of the unit circle as (cos, sin) multiples and their weights: the
// corners of the circumscribed square carry weight cos(45 deg).
constexpr double kCorner = std::numbers::sqrt2 / 2.0;
constexpr double kCircleX[9] = {1, 1, 0, -1, -1, -1, 0, 1, 1};
constexpr double kCircleY[9] = {0, 1, 1, 1, 0, -1, -1, -1, 0};
constexpr double kCircleW[9] = {1, kCorner, 1, kCorner, 1, kCorner, 1, kCorner, 1};

spline::KnotVector circleKnots() {
  return {0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4};
}

std::string number(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.9g", x);
  return buffer;
}

}  // namespace

spline::NurbsCurve nurbsCircle(const glm::dvec3& center, double radius, const glm::dvec3& xAxis,
                               const glm::dvec3& yAxis) {
  spline::NurbsCurve circle;
  circle.order = 3;
  circle.knots = circleKnots();
  for (int i = 0; i < 9; ++i) {
    circle.points.push_back(center + radius * (kCircleX[i] * xAxis + kCircleY[i] * yAxis));
    circle.weights.push_back(kCircleW[i]);
  }
  return circle;
}

spline::NurbsSurface revolve(const spline::NurbsCurve& profile, const glm::dvec3& axisOrigin,
                             const glm::dvec3& axisDirection, const SourceLoc& where) {
  if (auto problem = spline::curveProblem(profile))
    throw Error(where, "the profile curve is not valid: " + *problem);
  const double axisLength = glm::length(axisDirection);
  if (!spline::isFinite(axisOrigin) || !spline::isFinite(axisDirection) || !(axisLength > 0.0))
    throw Error(where, "the axis of revolution must be finite with a non-zero direction");
  const glm::dvec3 axis = axisDirection / axisLength;

  // The profile's plane: the axis and the direction to the profile point farthest from it.
  double scale = 0.0;
  glm::dvec3 xAxis(0.0);
  double farthest = 0.0;
  for (const glm::dvec3& q : profile.points) {
    const glm::dvec3 d = q - axisOrigin;
    const glm::dvec3 radial = d - glm::dot(d, axis) * axis;
    scale = std::max(scale, glm::length(d));
    if (glm::length(radial) > farthest) {
      farthest = glm::length(radial);
      xAxis = radial / farthest;
    }
  }
  if (!(farthest > 1e-12 * scale))
    throw Error(where, "the profile lies on the axis of revolution; it must reach off the axis");
  const glm::dvec3 yAxis = glm::cross(axis, xAxis);

  const int count = int(profile.points.size());
  spline::NurbsSurface s;
  s.orderU = 3;
  s.orderV = profile.order;
  s.knotsU = circleKnots();
  s.knotsV = profile.knots;
  s.countU = 9;
  s.countV = count;
  s.points.resize(std::size_t(9) * count);
  s.weights.resize(std::size_t(9) * count);
  for (int k = 0; k < count; ++k) {
    const glm::dvec3 d = profile.points[k] - axisOrigin;
    const double along = glm::dot(d, axis);
    const double x = glm::dot(d, xAxis);
    const double y = glm::dot(d, yAxis);
    if (std::abs(y) > 1e-9 * scale)
      throw Error(where, "profile point " + std::to_string(k) +
                             " is off the plane of the axis and the rest of the profile; a "
                             "profile must lie in one plane with the axis");
    if (x < -1e-9 * scale)
      throw Error(where, "profile point " + std::to_string(k) +
                             " lies across the axis from the rest; a profile must stay on one "
                             "side of the axis");
    const double radius = std::max(x, 0.0);
    const glm::dvec3 onAxis = axisOrigin + along * axis;
    for (int i = 0; i < 9; ++i) {
      const std::size_t at = std::size_t(i) * count + k;
      // On the axis every ring point is the axis point itself (a pole), exactly.
      s.points[at] =
          radius == 0.0 ? onAxis : onAxis + radius * (kCircleX[i] * xAxis + kCircleY[i] * yAxis);
      s.weights[at] = kCircleW[i] * profile.weights[k];
    }
  }
  return s;
}

spline::NurbsSurface nurbsSphere(const glm::dvec3& center, double radius, const SourceLoc& where) {
  if (!spline::isFinite(center) || !std::isfinite(radius) || !(radius > 0.0))
    throw Error(where, "the sphere's radius is " + number(radius) +
                           "; it must be finite and > 0 (and the centre finite)");
  spline::NurbsCurve semicircle;
  semicircle.order = 3;
  semicircle.knots = {0, 0, 0, 1, 1, 2, 2, 2};
  semicircle.points = {glm::dvec3(0, 0, -radius), glm::dvec3(radius, 0, -radius),
                       glm::dvec3(radius, 0, 0), glm::dvec3(radius, 0, radius),
                       glm::dvec3(0, 0, radius)};
  for (glm::dvec3& p : semicircle.points) p += center;
  semicircle.weights = {1, kCorner, 1, kCorner, 1};
  return revolve(semicircle, center, glm::dvec3(0, 0, 1), where);
}

spline::NurbsSurface nurbsTorus(const glm::dvec3& center, double majorRadius, double minorRadius,
                                const SourceLoc& where) {
  if (!spline::isFinite(center) || !std::isfinite(majorRadius) || !std::isfinite(minorRadius) ||
      !(minorRadius > 0.0) || !(majorRadius > minorRadius))
    throw Error(where, "the torus radii are " + number(majorRadius) + " and " +
                           number(minorRadius) + "; they must be finite with major > minor > 0");
  // The tube's circle in the xz-plane, starting at its outer point and running up (+z) there.
  const spline::NurbsCurve tube = nurbsCircle(center + glm::dvec3(majorRadius, 0, 0), minorRadius,
                                              glm::dvec3(1, 0, 0), glm::dvec3(0, 0, 1));
  return revolve(tube, center, glm::dvec3(0, 0, 1), where);
}

spline::NurbsCurve vaseProfile(double height, double radius, const SourceLoc& where) {
  if (!std::isfinite(height) || !std::isfinite(radius) || !(height > 0.0) || !(radius > 0.0))
    throw Error(where, "the vase's height and radius are " + number(height) + " and " +
                           number(radius) + "; both must be finite and > 0");
  spline::NurbsCurve profile;
  profile.order = 4;
  const double xz[][2] = {{0.0, 0.0},   {0.45, 0.0},  {0.8, 0.0}, {1.0, 0.25},
                          {0.95, 0.55}, {0.45, 0.75}, {0.4, 0.9}, {0.6, 1.0}};
  for (const auto& p : xz) profile.points.push_back(glm::dvec3(radius * p[0], 0.0, height * p[1]));
  profile.weights.assign(profile.points.size(), 1.0);
  profile.knots = spline::standardKnots(int(profile.points.size()), profile.order);
  return profile;
}

spline::NurbsSurface bicubicTerrain(const std::vector<double>& heights, int countX, int countY,
                                    const glm::dvec3& origin, const glm::dvec2& size,
                                    const SourceLoc& where) {
  if (countX < 2 || countY < 2)
    throw Error(where, "the height grid is " + std::to_string(countX) + " x " +
                           std::to_string(countY) + "; it needs at least 2 x 2 heights");
  if (heights.size() != std::size_t(countX) * std::size_t(countY))
    throw Error(where, "the height grid has " + std::to_string(heights.size()) + " heights; " +
                           std::to_string(countX) + " x " + std::to_string(countY) + " expected");
  if (!spline::isFinite(origin) || !std::isfinite(size.x) || !std::isfinite(size.y) ||
      !(size.x > 0.0) || !(size.y > 0.0))
    throw Error(where, "the terrain's size must be finite and > 0 in x and y");
  for (std::size_t k = 0; k < heights.size(); ++k)
    if (!std::isfinite(heights[k]))
      throw Error(where, "height [" + std::to_string(k / countY) + "][" +
                             std::to_string(k % countY) + "] is not finite");

  spline::NurbsSurface s;
  s.orderU = std::min(4, countX);
  s.orderV = std::min(4, countY);
  s.countU = countX;
  s.countV = countY;
  s.knotsU = spline::standardKnots(countX, s.orderU);
  s.knotsV = spline::standardKnots(countY, s.orderV);
  // Greville abscissae: the mean of the order-1 knots after each point's first, in [0, 1].
  auto greville = [](const spline::KnotVector& knots, int order, int i) {
    double sum = 0.0;
    for (int k = 1; k < order; ++k) sum += knots[i + k];
    const spline::ParamRange d = spline::bsplineDomain(knots, order);
    return (sum / (order - 1) - d.begin) / d.length();
  };
  s.points.resize(heights.size());
  for (int i = 0; i < countX; ++i)
    for (int k = 0; k < countY; ++k)
      s.points[std::size_t(i) * countY + k] =
          origin + glm::dvec3(size.x * greville(s.knotsU, s.orderU, i),
                              size.y * greville(s.knotsV, s.orderV, k),
                              heights[std::size_t(i) * countY + k]);
  return s;
}

}  // namespace flypath::geometry
