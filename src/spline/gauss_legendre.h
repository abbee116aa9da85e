#pragma once

#include <array>

namespace flypath::spline {

// The 16-point Gauss-Legendre rule on [-1, 1]: exact for polynomials up to degree 31.
struct GaussLegendre16 {
  std::array<double, 16> nodes;
  std::array<double, 16> weights;
};

// Nodes and weights computed once, by Newton's method on the Legendre polynomial P_16, to
// full double precision.
const GaussLegendre16& gaussLegendre16();

// The integral of f over [a, b] by the 16-point rule.
template <class F>
double integrateGauss16(const F& f, double a, double b) {
  const GaussLegendre16& rule = gaussLegendre16();
  const double half = 0.5 * (b - a);
  const double mid = 0.5 * (a + b);
  double sum = 0.0;
  for (int i = 0; i < 16; ++i) sum += rule.weights[i] * f(mid + half * rule.nodes[i]);
  return half * sum;
}

}  // namespace flypath::spline
