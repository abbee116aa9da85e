#pragma once

// Curves through given points: global B-spline interpolation (The NURBS Book, sect. 9.2.1,
// A9.1), with optional derivatives at some of the points (sect. 9.2.2-9.2.4) and a periodic
// form for closed curves.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>

#include "spline/bspline_curve.h"

namespace flypath::spline {

// How the parameters at the points are spaced: equally (uniform), by the distance between
// points (chord length), or by its square root (centripetal, Lee 1989): the default, which
// avoids the loops and cusps uniform spacing makes where the points are unevenly spaced.
enum class Parameterization { Uniform, Chord, Centripetal };
const char* parameterizationName(Parameterization parameterization);

struct InterpolationInput {
  std::vector<glm::dvec3> points;  // Q_0 ... Q_n
  int order = 4;                   // m; degree m-1
  Parameterization parameterization = Parameterization::Centripetal;
  // Closed: a periodic curve through the points and back to Q_0, C^(m-2) everywhere including
  // the seam; Q_0 is not repeated at the end.
  bool closed = false;
  // dP/dt at some of the points: (point index, derivative), indices increasing.
  std::vector<std::pair<int, glm::dvec3>> tangents;
};

struct Interpolant {
  BSplineCurve curve;
  // The parameter t at which the curve passes each point, increasing; for a closed curve one
  // more, the end of the domain, where the curve is back at Q_0.
  std::vector<double> parameters;
};

struct InterpolationProblem {
  enum class Where { Points, Point, Order, Tangent };
  Where where = Where::Points;
  int index = -1;  // the point (Where::Point) or tangent (Where::Tangent) concerned
  std::string message;
};

// Why `input` cannot be interpolated, or nothing: at least 2 points (3 closed), no two
// consecutive points equal (nor, closed, the last and the first), finite points and
// tangents, tangent indices in range and increasing, tangents only with order >= 3, and
// 2 <= m <= the number of conditions (points plus tangents).
std::optional<InterpolationProblem> interpolationProblem(const InterpolationInput& input);

// The interpolating curve. Parameters: u_k spaced by the parameterization and scaled so the
// domain is [0, total chord length] (the length of the polygon through the points, closed:
// back to Q_0), so that t runs at about the curve's arc length and a tangent of length 1 is
// about its natural speed. Knots by averaging (The NURBS Book eq. 9.8) over the parameters,
// where a point with a tangent counts twice (eq. 9.22); closed curves average periodically
// (for odd degrees the knots then sit near the parameters, for even ones between them). The
// collocation system is solved banded (solveBanded); the periodic one after interleaving its
// unknowns (0, N-1, 1, N-2, ...) so the wrap-around entries fall into the band too. A closed
// curve is then cut open at Q_0 by knot insertion, so the result is an ordinary clamped
// B-spline over [0, T] that starts and ends at Q_0 and whose two ends join C^(m-2).
// Precondition: interpolationProblem(input) is empty. Throws std::runtime_error if the system
// is singular to working precision (not seen for inputs that pass the checks).
Interpolant interpolate(const InterpolationInput& input);

}  // namespace flypath::spline
