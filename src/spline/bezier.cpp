#include "spline/bezier.h"

#include <cmath>

namespace flypath::spline {

namespace {

// de Casteljau on points[0 .. count-1], in place.
glm::dvec3 deCasteljau(std::vector<glm::dvec3>& work, size_t count, double t) {
  for (size_t level = count; level > 1; --level)
    for (size_t k = 0; k + 1 < level; ++k) work[k] = (1.0 - t) * work[k] + t * work[k + 1];
  return work[0];
}

}  // namespace

double bernstein(int degree, int k, double t) {
  if (k < 0 || k > degree) return 0.0;
  return bernsteinAll(degree, t)[static_cast<size_t>(k)];
}

std::vector<double> bernsteinAll(int degree, double t) {
  std::vector<double> b(static_cast<size_t>(degree + 1), 0.0);
  b[0] = 1.0;
  const double s = 1.0 - t;
  for (int level = 1; level <= degree; ++level) {
    for (int k = level; k >= 1; --k) b[k] = s * b[k] + t * b[k - 1];
    b[0] *= s;
  }
  return b;
}

glm::dvec3 evaluate(const BezierCurve& curve, double t) {
  std::vector<glm::dvec3> work = curve.points;
  return deCasteljau(work, work.size(), t);
}

CurveDerivatives evaluateDerivatives(const BezierCurve& curve, double t, int derivCount) {
  CurveDerivatives result;
  const size_t n = curve.points.size();
  std::vector<glm::dvec3> work = curve.points;
  result.position = deCasteljau(work, n, t);
  const double L = static_cast<double>(n) - 1.0;
  if (derivCount >= 1 && n >= 2) {
    // Forward differences dP_k, then the hodograph of degree L-1.
    for (size_t k = 0; k + 1 < n; ++k) work[k] = curve.points[k + 1] - curve.points[k];
    std::vector<glm::dvec3> differences(work.begin(), work.begin() + (n - 1));
    result.first = L * deCasteljau(work, n - 1, t);
    if (derivCount >= 2 && n >= 3) {
      for (size_t k = 0; k + 1 < n - 1; ++k) work[k] = differences[k + 1] - differences[k];
      result.second = L * (L - 1.0) * deCasteljau(work, n - 2, t);
    }
  }
  return result;
}

}  // namespace flypath::spline
