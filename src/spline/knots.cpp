#include "spline/knots.h"

#include <cmath>

#include "spline/number_text.h"
#include "spline/numeric_range.h"

namespace flypath::spline {

KnotVector uniformKnots(int pointCount, int order) {
  KnotVector knots(static_cast<size_t>(pointCount + order));
  for (size_t k = 0; k < knots.size(); ++k) knots[k] = static_cast<double>(k);
  return knots;
}

KnotVector standardKnots(int pointCount, int order) {
  const int L = pointCount - 1;
  const int m = order;
  KnotVector knots(static_cast<size_t>(L + m + 1));
  for (int k = 0; k <= L + m; ++k) {
    if (k < m)
      knots[k] = 0.0;
    else if (k <= L)
      knots[k] = static_cast<double>(k - m + 1);
    else
      knots[k] = static_cast<double>(L - m + 2);
  }
  return knots;
}

std::optional<std::string> orderProblem(int pointCount, int order) {
  if (order < 1 || order > kMaxOrder)
    return "order m must be between 1 and " + std::to_string(kMaxOrder) + ", got " +
           std::to_string(order);
  if (pointCount < 1) return "a B-spline needs at least one control point";
  if (order > pointCount)
    return "order " + std::to_string(order) + " needs at least " + std::to_string(order) +
           " control points, got " + std::to_string(pointCount);
  return std::nullopt;
}

std::optional<std::string> knotVectorProblem(std::span<const double> knots, int pointCount,
                                             int order) {
  if (auto problem = orderProblem(pointCount, order)) return problem;
  const int L = pointCount - 1;
  const int m = order;
  const size_t expected = static_cast<size_t>(L + m + 1);
  if (knots.size() != expected)
    return "order " + std::to_string(m) + " with " + std::to_string(pointCount) +
           " control points needs L+m+1 = " + std::to_string(expected) + " knots, got " +
           std::to_string(knots.size());
  for (size_t k = 0; k < knots.size(); ++k)
    if (!std::isfinite(knots[k]))
      return "knot " + std::to_string(k) + " is " + numberText(knots[k]) +
             "; knots must be finite numbers";
  for (size_t k = 1; k < knots.size(); ++k)
    if (knots[k] < knots[k - 1])
      return "knots must be non-decreasing, but knot " + std::to_string(k) + " (" +
             numberText(knots[k]) + ") is less than knot " + std::to_string(k - 1) + " (" +
             numberText(knots[k - 1]) + ")";
  for (size_t k = 0; k < knots.size();) {
    size_t next = k;
    while (next < knots.size() && knots[next] == knots[k]) ++next;
    if (next - k > static_cast<size_t>(m))
      return "knot value " + numberText(knots[k]) + " appears " + std::to_string(next - k) +
             " times (from knot " + std::to_string(k) +
             "); no knot may repeat more than m = " + std::to_string(m) + " times";
    k = next;
  }
  if (auto problem = knotRangeProblem(knots)) return problem;
  if (!(knots[m - 1] < knots[L + 1]))
    return "the domain [t_" + std::to_string(m - 1) + ", t_" + std::to_string(L + 1) + "] = [" +
           numberText(knots[m - 1]) + ", " + numberText(knots[L + 1]) +
           "] is empty; t_(m-1) must be less than t_(L+1)";
  return std::nullopt;
}

ParamRange bsplineDomain(std::span<const double> knots, int order) {
  const size_t L = knots.size() - static_cast<size_t>(order) - 1;
  return {knots[order - 1], knots[L + 1]};
}

std::vector<double> domainBreakpoints(std::span<const double> knots, int order) {
  const ParamRange domain = bsplineDomain(knots, order);
  std::vector<double> breaks{domain.begin};
  for (double t : knots)
    if (t > breaks.back() && t <= domain.end) breaks.push_back(t);
  return breaks;
}

}  // namespace flypath::spline
