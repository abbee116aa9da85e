#include "spline/basis.h"

namespace flypath::spline {

namespace {

// N_{k,m}(t) by the triangular scheme over the knots t_k ... t_{k+m} alone. `rightLimit`
// selects the spans t_j <= t < t_{j+1} instead of the seed's t_j < t <= t_{j+1}.
double oneBasisFunction(std::span<const double> knots, int k, int order, double t,
                        bool rightLimit) {
  auto inSpan = [&](int j) {
    return rightLimit ? (knots[j] <= t && t < knots[j + 1]) : (knots[j] < t && t <= knots[j + 1]);
  };
  double n[kMaxOrder + 1];
  for (int j = 0; j < order; ++j) n[j] = inSpan(k + j) ? 1.0 : 0.0;
  for (int raised = 1; raised < order; ++raised) {
    // n[j] holds N_{k+j, raised}; build N_{k+j, raised+1} in place.
    double saved = 0.0;
    if (n[0] != 0.0) saved = (t - knots[k]) * n[0] / (knots[k + raised] - knots[k]);
    for (int j = 0; j < order - raised; ++j) {
      const double leftKnot = knots[k + j + 1];
      const double rightKnot = knots[k + j + raised + 1];
      if (n[j + 1] == 0.0) {
        n[j] = saved;
        saved = 0.0;
      } else {
        const double temp = n[j + 1] / (rightKnot - leftKnot);
        n[j] = saved + (rightKnot - t) * temp;
        saved = (t - leftKnot) * temp;
      }
    }
  }
  return n[0];
}

bool atLeftEnd(std::span<const double> knots, int order, double t) {
  return t == knots[order - 1];
}

}  // namespace

double basisFunction(std::span<const double> knots, int k, int order, double t) {
  return oneBasisFunction(knots, k, order, t, atLeftEnd(knots, order, t));
}

double basisFunctionDerivative(std::span<const double> knots, int k, int order, double t) {
  if (order == 1) return 0.0;
  const bool rightLimit = atLeftEnd(knots, order, t);
  double derivative = 0.0;
  const double leftWidth = knots[k + order - 1] - knots[k];
  const double rightWidth = knots[k + order] - knots[k + 1];
  if (leftWidth > 0) derivative += oneBasisFunction(knots, k, order - 1, t, rightLimit) / leftWidth;
  if (rightWidth > 0)
    derivative -= oneBasisFunction(knots, k + 1, order - 1, t, rightLimit) / rightWidth;
  return (order - 1) * derivative;
}

}  // namespace flypath::spline
