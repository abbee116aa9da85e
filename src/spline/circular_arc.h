#pragma once

// Circles and circular arcs as exact rational curves, and helices approximated by them.

#include <glm/vec3.hpp>

#include "spline/bspline_curve.h"

namespace flypath::spline {

struct ArcFrame {
  glm::dvec3 center{0.0};
  glm::dvec3 xAxis{1.0, 0.0, 0.0};  // unit; angle 0
  glm::dvec3 yAxis{0.0, 1.0, 0.0};  // unit, orthogonal to xAxis; angle 90 degrees
};

// The arc center + r (cos a xAxis + sin a yAxis) for a from startRadians to endRadians (either
// direction, several turns allowed) as a quadratic NURBS curve (order 3) of ceil(|end - start|
// / maxArcRadians) pieces, each a rational Bezier arc of equal angle with middle weight
// cos(half angle) (The NURBS Book, A7.1); knots 0, 1/n, ... 1, doubled inside. Every point is
// exactly at distance r from the center (to rounding). `rise`, when not 0, adds rise (a - start)
// / (end - start) along zAxis = xAxis x yAxis at the piece ends (and their mean in the middle
// control point): a helix approximation whose distance from the axis stays exact and whose
// height deviates from the true helix's by a small fraction of the rise per piece (measured in
// tests/spline/circular_arc_test.cpp and stated in the README).
NurbsCurve circularArc(const ArcFrame& frame, double radius, double startRadians, double endRadians,
                       double maxArcRadians, double rise = 0.0);

}  // namespace flypath::spline
