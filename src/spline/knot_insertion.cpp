#include "spline/knot_insertion.h"

#include <algorithm>

namespace flypath::spline {

namespace {

// The index k of the last knot <= u, and u's multiplicity s among the knots.
std::pair<int, int> spanAndMultiplicity(const KnotVector& knots, double u) {
  const auto upper = std::upper_bound(knots.begin(), knots.end(), u);
  const int k = static_cast<int>(upper - knots.begin()) - 1;
  int s = 0;
  for (int i = k; i >= 0 && knots[i] == u; --i) ++s;
  return {k, s};
}

}  // namespace

BSplineCurve insertKnot(const BSplineCurve& curve, double u, int times) {
  const int p = curve.order - 1;
  const auto [k, s] = spanAndMultiplicity(curve.knots, u);
  const int r = std::min(times, p - s);
  if (r <= 0) return curve;
  const int np = static_cast<int>(curve.points.size()) - 1;
  const KnotVector& up = curve.knots;
  const std::vector<glm::dvec3>& pw = curve.points;

  BSplineCurve result;
  result.order = curve.order;
  result.knots.reserve(up.size() + static_cast<size_t>(r));
  result.knots.insert(result.knots.end(), up.begin(), up.begin() + k + 1);
  result.knots.insert(result.knots.end(), static_cast<size_t>(r), u);
  result.knots.insert(result.knots.end(), up.begin() + k + 1, up.end());

  std::vector<glm::dvec3> qw(static_cast<size_t>(np + r + 1));
  for (int i = 0; i <= k - p; ++i) qw[i] = pw[i];
  for (int i = k - s; i <= np; ++i) qw[i + r] = pw[i];
  std::vector<glm::dvec3> rw(static_cast<size_t>(p - s + 1));
  for (int i = 0; i <= p - s; ++i) rw[i] = pw[k - p + i];
  int l = 0;
  for (int j = 1; j <= r; ++j) {
    l = k - p + j;
    for (int i = 0; i <= p - j - s; ++i) {
      const double alpha = (u - up[l + i]) / (up[i + k + 1] - up[l + i]);
      rw[i] = alpha * rw[i + 1] + (1.0 - alpha) * rw[i];
    }
    qw[l] = rw[0];
    qw[k + r - j - s] = rw[p - j - s];
  }
  for (int i = l + 1; i < k - s; ++i) qw[i] = rw[i - l];
  result.points = std::move(qw);
  return result;
}

BSplineCurve extractSegment(const BSplineCurve& curve, double a, double b) {
  const int p = curve.order - 1;
  BSplineCurve refined = insertKnot(insertKnot(curve, a, p), b, p);
  const KnotVector& knots = refined.knots;
  // a and b are now runs of at least p knots; the control point just before the last p knots
  // of a's run is the curve's point at a, the one before the first p of b's run its point at b.
  const int first =
      static_cast<int>(std::upper_bound(knots.begin(), knots.end(), a) - knots.begin()) - p;
  const int last =
      static_cast<int>(std::lower_bound(knots.begin(), knots.end(), b) - knots.begin());
  BSplineCurve piece;
  piece.order = curve.order;
  piece.points.assign(refined.points.begin() + (first - 1), refined.points.begin() + last);
  piece.knots.push_back(a);
  for (int i = first; i < last + p; ++i) piece.knots.push_back(knots[i]);
  piece.knots.push_back(b);
  return piece;
}

}  // namespace flypath::spline
