#include "spline/bspline_curve.h"

#include <algorithm>
#include <cmath>

#include "spline/basis.h"
#include "spline/finite.h"
#include "spline/number_text.h"
#include "spline/numeric_range.h"

namespace flypath::spline {

namespace {

std::optional<std::string> pointsProblem(const std::vector<glm::dvec3>& points) {
  for (size_t k = 0; k < points.size(); ++k)
    if (!isFinite(points[k]))
      return "control point " + std::to_string(k) + " is not finite; coordinates must be numbers";
  return coordinateRangeProblem(points);
}

int spanFor(const KnotVector& knots, int order, double t, int* spanHint) {
  if (!spanHint) return findSpan(knots, order, t);
  *spanHint = findSpanNear(knots, order, t, *spanHint);
  return *spanHint;
}

// Homogeneous derivatives of the curve: a[j] = d^j/dt^j sum w_k P_k N_k, w[j] = d^j/dt^j sum
// w_k N_k, for j = 0 ... n (n < m). Non-rational curves pass weights = nullptr.
template <int kOrder>
void homogeneousDerivatives(const KnotVector& knots, int order,
                            const std::vector<glm::dvec3>& points, const double* weights, double t,
                            int n, int span, glm::dvec3* a, double* w) {
  const int m = kOrder > 0 ? kOrder : order;
  double ders[kMaxOrder * kMaxOrder];
  basisFunctionDerivatives<kOrder>(knots, span, m, t, n, ders);
  const int first = span - m + 1;
  for (int j = 0; j <= n; ++j) {
    glm::dvec3 sum(0.0);
    double weightSum = 0.0;
    const double* row = ders + j * kMaxOrder;
    for (int i = 0; i < m; ++i) {
      const double wi = weights ? weights[first + i] * row[i] : row[i];
      sum += wi * points[first + i];
      weightSum += wi;
    }
    a[j] = sum;
    w[j] = weightSum;
  }
}

// Position and, for kDerivCount = 1, velocity from the value-and-first-derivative kernel,
// the case a camera path evaluates per frame. Rational curves apply the quotient rule.
template <int kOrder, int kDerivCount>
CurveDerivatives evaluateFirst(const KnotVector& knots, int order,
                               const std::vector<glm::dvec3>& points, const double* weights,
                               double t, int span) {
  const int m = kOrder > 0 ? kOrder : order;
  constexpr int kSize = kOrder > 0 ? kOrder : kMaxOrder;
  double values[kSize];
  double derivs[kSize];
  if constexpr (kDerivCount == 0)
    basisFunctions<kOrder>(knots, span, m, t, values);
  else
    basisFunctionsWithDerivative<kOrder>(knots, span, m, t, values, derivs);
  const int first = span - m + 1;
  const glm::dvec3* point = points.data() + first;
  CurveDerivatives result;
  if (!weights) {
    // sum N_k = 1 exactly in exact arithmetic; no division for the polynomial curve.
    glm::dvec3 position(0.0);
    glm::dvec3 velocity(0.0);
    for (int i = 0; i < m; ++i) {
      position += values[i] * point[i];
      if constexpr (kDerivCount > 0) velocity += derivs[i] * point[i];
    }
    result.position = position;
    if constexpr (kDerivCount > 0) result.first = velocity;
    return result;
  }
  const double* weight = weights + first;
  glm::dvec3 a0(0.0);
  glm::dvec3 a1(0.0);
  double w0 = 0.0;
  double w1 = 0.0;
  for (int i = 0; i < m; ++i) {
    const double wi = weight[i] * values[i];
    a0 += wi * point[i];
    w0 += wi;
    if constexpr (kDerivCount > 0) {
      const double wd = weight[i] * derivs[i];
      a1 += wd * point[i];
      w1 += wd;
    }
  }
  const double inverseWeight = 1.0 / w0;
  result.position = a0 * inverseWeight;
  if constexpr (kDerivCount > 0) result.first = (a1 - w1 * result.position) * inverseWeight;
  return result;
}

// Up to the second derivative, from the general derivative kernel.
template <int kOrder>
CurveDerivatives evaluateSecond(const KnotVector& knots, int order,
                                const std::vector<glm::dvec3>& points, const double* weights,
                                double t, int span) {
  const int n = std::min(2, (kOrder > 0 ? kOrder : order) - 1);
  glm::dvec3 a[3];
  double w[3];
  homogeneousDerivatives<kOrder>(knots, order, points, weights, t, n, span, a, w);
  CurveDerivatives result;
  if (!weights) {
    result.position = a[0];
    if (n >= 1) result.first = a[1];
    if (n >= 2) result.second = a[2];
    return result;
  }
  // Beyond the degree the homogeneous derivatives vanish but the rational ones do not (a
  // rational curve of order 2 bends): the quotient rule runs to the second derivative always.
  for (int j = n + 1; j <= 2; ++j) {
    a[j] = glm::dvec3(0.0);
    w[j] = 0.0;
  }
  const double inverseWeight = 1.0 / w[0];
  result.position = a[0] * inverseWeight;
  result.first = (a[1] - w[1] * result.position) * inverseWeight;
  result.second = (a[2] - 2.0 * w[1] * result.first - w[2] * result.position) * inverseWeight;
  return result;
}

template <int kOrder>
CurveDerivatives evaluateFixed(const KnotVector& knots, int order,
                               const std::vector<glm::dvec3>& points, const double* weights,
                               double t, int derivCount, int span) {
  switch (derivCount) {
    case 0:
      return evaluateFirst<kOrder, 0>(knots, order, points, weights, t, span);
    case 1:
      return evaluateFirst<kOrder, 1>(knots, order, points, weights, t, span);
    default:
      return evaluateSecond<kOrder>(knots, order, points, weights, t, span);
  }
}

CurveDerivatives evaluateAny(const KnotVector& knots, int order,
                             const std::vector<glm::dvec3>& points, const double* weights, double t,
                             int derivCount, int* spanHint) {
  // The domain [t_{m-1}, t_{L+1}] read in place: no call, no ParamRange per evaluation.
  t = std::clamp(t, knots[order - 1], knots[knots.size() - order]);
  derivCount = std::clamp(derivCount, 0, 2);
  const int span = spanFor(knots, order, t, spanHint);
  // Fixed orders unroll; cubic (m = 4) paths and bicubic patches are by far the most common.
  switch (order) {
    case 2:
      return evaluateFixed<2>(knots, order, points, weights, t, derivCount, span);
    case 3:
      return evaluateFixed<3>(knots, order, points, weights, t, derivCount, span);
    case 4:
      return evaluateFixed<4>(knots, order, points, weights, t, derivCount, span);
    case 5:
      return evaluateFixed<5>(knots, order, points, weights, t, derivCount, span);
    default:
      return evaluateFixed<0>(knots, order, points, weights, t, derivCount, span);
  }
}

std::vector<glm::dvec3> derivativesAny(const KnotVector& knots, int order,
                                       const std::vector<glm::dvec3>& points, const double* weights,
                                       double t, int count) {
  const ParamRange domain = bsplineDomain(knots, order);
  t = std::clamp(t, domain.begin, domain.end);
  const int span = findSpan(knots, order, t);
  const int n = std::min(count, order - 1);
  std::vector<glm::dvec3> a(static_cast<size_t>(n + 1));
  std::vector<double> w(static_cast<size_t>(n + 1));
  homogeneousDerivatives<0>(knots, order, points, weights, t, n, span, a.data(), w.data());
  std::vector<glm::dvec3> result(static_cast<size_t>(count + 1), glm::dvec3(0.0));
  if (!weights) {
    std::copy(a.begin(), a.end(), result.begin());
    return result;
  }
  // C^(k) = (A^(k) - sum_{i=1..k} binom(k,i) w^(i) C^(k-i)) / w   (The NURBS Book, A4.2);
  // A and w vanish beyond n, C does not.
  for (int k = 0; k <= count; ++k) {
    glm::dvec3 value = k <= n ? a[k] : glm::dvec3(0.0);
    double binomial = 1.0;
    for (int i = 1; i <= std::min(k, n); ++i) {
      binomial = binomial * (k - i + 1) / i;
      value -= binomial * w[i] * result[k - i];
    }
    result[k] = value / w[0];
  }
  return result;
}

std::optional<std::string> weightsProblem(const std::vector<double>& weights, size_t count) {
  if (weights.size() != count)
    return "a NURBS curve needs one weight per control point: " + std::to_string(count) +
           " points, " + std::to_string(weights.size()) + " weights";
  for (size_t k = 0; k < weights.size(); ++k)
    if (!std::isfinite(weights[k]) || !(weights[k] > 0.0))
      return "weight " + std::to_string(k) + " is " + numberText(weights[k]) +
             "; weights must be finite and greater than 0";
  return weightRangeProblem(weights);
}

}  // namespace

std::optional<std::string> curveProblem(const BSplineCurve& curve) {
  if (auto problem =
          knotVectorProblem(curve.knots, static_cast<int>(curve.points.size()), curve.order))
    return problem;
  return pointsProblem(curve.points);
}

std::optional<std::string> curveProblem(const NurbsCurve& curve) {
  if (auto problem =
          knotVectorProblem(curve.knots, static_cast<int>(curve.points.size()), curve.order))
    return problem;
  if (auto problem = pointsProblem(curve.points)) return problem;
  return weightsProblem(curve.weights, curve.points.size());
}

glm::dvec3 evaluate(const BSplineCurve& curve, double t) {
  return evaluateAny(curve.knots, curve.order, curve.points, nullptr, t, 0, nullptr).position;
}

glm::dvec3 evaluate(const NurbsCurve& curve, double t) {
  return evaluateAny(curve.knots, curve.order, curve.points, curve.weights.data(), t, 0, nullptr)
      .position;
}

CurveDerivatives evaluateDerivatives(const BSplineCurve& curve, double t, int derivCount,
                                     int* spanHint) {
  return evaluateAny(curve.knots, curve.order, curve.points, nullptr, t, derivCount, spanHint);
}

CurveDerivatives evaluateDerivatives(const NurbsCurve& curve, double t, int derivCount,
                                     int* spanHint) {
  return evaluateAny(curve.knots, curve.order, curve.points, curve.weights.data(), t, derivCount,
                     spanHint);
}

std::vector<glm::dvec3> derivativesUpTo(const BSplineCurve& curve, double t, int count) {
  return derivativesAny(curve.knots, curve.order, curve.points, nullptr, t, count);
}

std::vector<glm::dvec3> derivativesUpTo(const NurbsCurve& curve, double t, int count) {
  return derivativesAny(curve.knots, curve.order, curve.points, curve.weights.data(), t, count);
}

NurbsCurve toNurbs(const BSplineCurve& curve) {
  return {curve.order, curve.knots, curve.points, std::vector<double>(curve.points.size(), 1.0)};
}

}  // namespace flypath::spline
