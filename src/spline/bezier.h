#pragma once

// Bezier curves in Bernstein form over t in [0, 1] (the seed, "Designing Polynomial Bezier
// Curves"): P(t) = sum_k B_k^L(t) P_k for L+1 control points, any degree L >= 0.

#include <vector>

#include <glm/vec3.hpp>

#include "spline/curve_derivatives.h"

namespace flypath::spline {

struct BezierCurve {
  std::vector<glm::dvec3> points;  // P_0 ... P_L; degree L = points.size() - 1

  int degree() const { return static_cast<int>(points.size()) - 1; }
};

// The Bernstein polynomial B_k^L(t) = C(L,k) (1-t)^(L-k) t^k; zero for k outside 0 ... L.
double bernstein(int degree, int k, double t);

// All L+1 Bernstein polynomials of degree L at t, by the triangular recurrence
// B_k^L = (1-t) B_k^(L-1) + t B_(k-1)^(L-1) (no factorials, stable for high degree).
std::vector<double> bernsteinAll(int degree, double t);

// P(t) by de Casteljau's algorithm: repeated linear interpolation of the control polygon,
// the seed's construction A(t), B(t) -> P(t). t is not clamped: outside [0, 1] it extrapolates.
glm::dvec3 evaluate(const BezierCurve& curve, double t);

// P(t), P'(t) and P''(t); derivatives from the hodographs
// P'(t) = L sum_k B_k^(L-1)(t) dP_k, dP_k = P_(k+1) - P_k, and P''(t) = L (L-1) sum B d2P.
// `derivCount` (0, 1 or 2) says how many derivatives to compute; the rest stay zero.
CurveDerivatives evaluateDerivatives(const BezierCurve& curve, double t, int derivCount = 2);

}  // namespace flypath::spline
