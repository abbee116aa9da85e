#include "spline/circular_arc.h"

#include <cmath>

#include <glm/geometric.hpp>

namespace flypath::spline {

NurbsCurve circularArc(const ArcFrame& frame, double radius, double startRadians, double endRadians,
                       double maxArcRadians, double rise) {
  const double sweep = endRadians - startRadians;
  const int pieces =
      std::max(1, static_cast<int>(std::ceil(std::abs(sweep) / maxArcRadians - 1e-12)));
  const double step = sweep / pieces;
  const double middleWeight = std::cos(0.5 * step);
  const glm::dvec3 zAxis = glm::cross(frame.xAxis, frame.yAxis);
  auto at = [&](double angle, double distance) {
    return frame.center +
           distance * (std::cos(angle) * frame.xAxis + std::sin(angle) * frame.yAxis);
  };
  NurbsCurve curve;
  curve.order = 3;
  curve.knots = {0.0, 0.0, 0.0};
  for (int i = 0; i <= pieces; ++i) {
    const double angle = startRadians + i * step;
    const double height = rise * i / pieces;
    if (i > 0) {
      // The middle control point: where the end tangents meet, at distance r / cos(half step).
      const double middle = angle - 0.5 * step;
      curve.points.push_back(at(middle, radius / middleWeight) +
                             zAxis * (rise * (i - 0.5) / pieces));
      curve.weights.push_back(middleWeight);
      const double knot = static_cast<double>(i) / pieces;
      curve.knots.push_back(knot);
      curve.knots.push_back(knot);
    }
    curve.points.push_back(at(angle, radius) + zAxis * height);
    curve.weights.push_back(1.0);
  }
  // The last pair pushed is the end: clamp it to multiplicity 3.
  curve.knots.push_back(1.0);
  return curve;
}

}  // namespace flypath::spline
