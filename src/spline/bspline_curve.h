#pragma once

// B-spline curves P(t) = sum_k P_k N_{k,m}(t) (the seed, "Definition of B-Spline Functions")
// and their rational form, NURBS, P(t) = sum_k w_k P_k N_{k,m}(t) / sum_j w_j N_{j,m}(t)
// (the seed, "Rational Splines").

#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "spline/curve_derivatives.h"
#include "spline/knots.h"

namespace flypath::spline {

struct BSplineCurve {
  int order = 4;                   // m; degree m-1
  KnotVector knots;                // L+m+1 knots
  std::vector<glm::dvec3> points;  // P_0 ... P_L

  ParamRange domain() const { return bsplineDomain(knots, order); }
};

struct NurbsCurve {
  int order = 4;
  KnotVector knots;
  std::vector<glm::dvec3> points;
  std::vector<double> weights;  // w_0 ... w_L, all > 0

  ParamRange domain() const { return bsplineDomain(knots, order); }
};

// Why the curve is not valid, or nothing: the knot checks of knotVectorProblem, finite control
// points, and for NURBS one finite weight > 0 per control point.
std::optional<std::string> curveProblem(const BSplineCurve& curve);
std::optional<std::string> curveProblem(const NurbsCurve& curve);

// Evaluation. t is clamped to the domain [t_{m-1}, t_{L+1}]; see spline/basis.h for the value
// at knots. `spanHint`, when given, holds the span of the previous call and receives this
// call's: sequential parameters then skip the span search. `derivCount` (0, 1 or 2) says
// how many derivatives to compute; the rest stay zero. Rational derivatives come from the
// quotient rule on homogeneous coordinates (The NURBS Book, A4.2).
glm::dvec3 evaluate(const BSplineCurve& curve, double t);
glm::dvec3 evaluate(const NurbsCurve& curve, double t);
CurveDerivatives evaluateDerivatives(const BSplineCurve& curve, double t, int derivCount = 2,
                                     int* spanHint = nullptr);
CurveDerivatives evaluateDerivatives(const NurbsCurve& curve, double t, int derivCount = 2,
                                     int* spanHint = nullptr);

// All derivatives d^j P/dt^j, j = 0 ... count (any count; those of order >= m of a
// non-rational curve are zero). Slower than evaluateDerivatives; for the rare places that
// need a higher derivative, such as the tangent where the velocity vanishes.
std::vector<glm::dvec3> derivativesUpTo(const BSplineCurve& curve, double t, int count);
std::vector<glm::dvec3> derivativesUpTo(const NurbsCurve& curve, double t, int count);

// A NURBS curve with all weights 1, the same curve as `curve`.
NurbsCurve toNurbs(const BSplineCurve& curve);

}  // namespace flypath::spline
