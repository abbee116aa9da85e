#include "spline/gauss_legendre.h"

#include <cmath>
#include <numbers>

namespace flypath::spline {

namespace {
GaussLegendre16 computeRule() {
  constexpr int n = 16;
  GaussLegendre16 rule{};
  for (int i = 0; i < n; ++i) {
    // Tricomi's initial guess for the i-th root, then Newton on P_n.
    double x = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
    double derivative = 0.0;
    for (int iteration = 0; iteration < 100; ++iteration) {
      double p0 = 1.0, p1 = x;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      derivative = n * (x * p1 - p0) / (x * x - 1.0);
      const double step = p1 / derivative;
      x -= step;
      if (std::abs(step) < 1e-17) break;
    }
    rule.nodes[i] = x;
    rule.weights[i] = 2.0 / ((1.0 - x * x) * derivative * derivative);
  }
  return rule;
}
}  // namespace

const GaussLegendre16& gaussLegendre16() {
  static const GaussLegendre16 rule = computeRule();
  return rule;
}

}  // namespace flypath::spline
