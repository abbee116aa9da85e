#include "spline/arc_length.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include <glm/geometric.hpp>

#include "spline/gauss_legendre.h"

namespace flypath::spline {

namespace {
constexpr double kRelativeTolerance = 1e-13;
constexpr int kMaxDepth = 40;
// A bound on the work of one table: refinement stops once this many cuts exist. Only a speed
// that no tolerance can resolve gets near it (rounding noise, where the curve stands still).
constexpr size_t kMaxCuts = size_t(1) << 15;
}  // namespace

ArcLengthTable::ArcLengthTable(SpeedFunction speed, std::vector<double> breakpoints)
    : speed_(std::move(speed)) {
  cutT_.push_back(breakpoints.front());
  cutS_.push_back(0.0);
  // A first estimate of each piece and of the whole length: the tolerance is relative to the
  // whole curve's length, not to each piece's. Relative to a piece, a span where the curve
  // stands still (its speed rounding noise, never smooth) could not converge, and its
  // refinement would not end.
  std::vector<double> wholes(breakpoints.size(), 0.0);
  double total = 0.0;
  for (size_t j = 0; j + 1 < breakpoints.size(); ++j) {
    if (!(breakpoints[j + 1] > breakpoints[j])) continue;
    wholes[j] = integrateGauss16(speed_, breakpoints[j], breakpoints[j + 1]);
    total += std::abs(wholes[j]);
  }
  const double range = breakpoints.back() - breakpoints.front();
  // The error allowed on a sub-piece is proportional to its share of the parameter range,
  // so that the pieces' errors add up to at most kRelativeTolerance of the whole.
  const double tolerancePerUnit = range > 0 ? kRelativeTolerance * total / range : 0.0;
  for (size_t j = 0; j + 1 < breakpoints.size(); ++j) {
    const double a = breakpoints[j];
    const double b = breakpoints[j + 1];
    if (!(b > a)) continue;
    addPiece(a, b, wholes[j], tolerancePerUnit, 0);
  }
}

void ArcLengthTable::addPiece(double a, double b, double whole, double tolerancePerUnit,
                              int depth) {
  const double mid = 0.5 * (a + b);
  const double left = integrateGauss16(speed_, a, mid);
  const double right = integrateGauss16(speed_, mid, b);
  const double error = std::abs(left + right - whole);
  const bool converged =
      error <= tolerancePerUnit * (b - a) || error <= kRelativeTolerance * std::abs(left + right);
  if (converged || depth >= kMaxDepth || cutT_.size() >= kMaxCuts || !(mid > a && mid < b)) {
    cutT_.push_back(mid);
    cutS_.push_back(cutS_.back() + left);
    cutT_.push_back(b);
    cutS_.push_back(cutS_.back() + right);
    return;
  }
  addPiece(a, mid, left, tolerancePerUnit, depth + 1);
  addPiece(mid, b, right, tolerancePerUnit, depth + 1);
}

double ArcLengthTable::arcLengthAt(double t) const {
  t = std::clamp(t, begin(), end());
  // The last cut at or before t.
  const size_t j =
      static_cast<size_t>(std::upper_bound(cutT_.begin(), cutT_.end(), t) - cutT_.begin()) - 1;
  if (j + 1 >= cutT_.size() || t == cutT_[j]) return cutS_[std::min(j, cutS_.size() - 1)];
  return cutS_[j] + integrateGauss16(speed_, cutT_[j], t);
}

double ArcLengthTable::parameterAt(double s) const {
  s = std::clamp(s, 0.0, length());
  // The first cut interval [t_j, t_j+1] with s_j <= s <= s_j+1.
  const size_t upper =
      static_cast<size_t>(std::lower_bound(cutS_.begin(), cutS_.end(), s) - cutS_.begin());
  if (upper == 0) return cutT_.front();
  const size_t j = upper - 1;
  double lo = cutT_[j];
  double hi = cutT_[j + 1];
  const double sLo = cutS_[j];
  const double sHi = cutS_[j + 1];
  if (s >= sHi) return hi;
  // Start from linear interpolation within the piece; each step keeps [lo, hi] bracketing.
  double t = lo + (hi - lo) * (s - sLo) / (sHi - sLo);
  const double tolerance = 1e-15 * std::max(length(), 1e-300);
  for (int iteration = 0; iteration < 100; ++iteration) {
    const double f = sLo + integrateGauss16(speed_, cutT_[j], t) - s;
    if (std::abs(f) <= tolerance) return t;
    if (f > 0)
      hi = t;
    else
      lo = t;
    const double derivative = speed_(t);
    double next = derivative > 0 ? t - f / derivative : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (next == t || hi - lo <= 4 * std::numeric_limits<double>::epsilon() * std::abs(t))
      return next;
    t = next;
  }
  return t;
}

namespace {
template <class Curve>
ArcLengthTable tableFor(const Curve& curve, std::vector<double> breakpoints) {
  auto shared = std::make_shared<const Curve>(curve);
  return ArcLengthTable(
      [shared](double t) { return glm::length(evaluateDerivatives(*shared, t, 1).first); },
      std::move(breakpoints));
}
}  // namespace

ArcLengthTable arcLengthTable(const BezierCurve& curve) {
  return tableFor(curve, {0.0, 1.0});
}

ArcLengthTable arcLengthTable(const BSplineCurve& curve) {
  return tableFor(curve, domainBreakpoints(curve.knots, curve.order));
}

ArcLengthTable arcLengthTable(const NurbsCurve& curve) {
  return tableFor(curve, domainBreakpoints(curve.knots, curve.order));
}

}  // namespace flypath::spline
