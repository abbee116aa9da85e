#include "spline/monotone_cubic.h"

#include <algorithm>
#include <cmath>

namespace flypath::spline {

namespace {

double sign(double x) {
  return (x > 0.0) - (x < 0.0);
}

// The slope between secants m0 (over h0, on the left) and m1 (over h1, on the right).
double interiorSlope(double h0, double m0, double h1, double m1) {
  if (sign(m0) != sign(m1) || m0 == 0.0 || m1 == 0.0) return 0.0;
  const double w1 = 2.0 * h1 + h0;
  const double w2 = h1 + 2.0 * h0;
  return (w1 + w2) / (w1 / m0 + w2 / m1);
}

// The end slope from the end interval (h0, m0) and its neighbour (h1, m1).
double edgeSlope(double h0, double m0, double h1, double m1) {
  double d = ((2.0 * h0 + h1) * m0 - h0 * m1) / (h0 + h1);
  if (sign(d) != sign(m0)) return 0.0;
  if (sign(m0) != sign(m1) && std::abs(d) > 3.0 * std::abs(m0)) d = 3.0 * m0;
  return d;
}

}  // namespace

MonotoneCubic::MonotoneCubic(std::vector<double> x, std::vector<double> y, bool periodic)
    : x_(std::move(x)), y_(std::move(y)), d_(x_.size(), 0.0) {
  const size_t n = x_.size();
  std::vector<double> h(n - 1);
  std::vector<double> m(n - 1);
  for (size_t k = 0; k + 1 < n; ++k) {
    h[k] = x_[k + 1] - x_[k];
    m[k] = (y_[k + 1] - y_[k]) / h[k];
  }
  if (n == 2) {
    d_[0] = d_[1] = m[0];
    return;
  }
  for (size_t k = 1; k + 1 < n; ++k) d_[k] = interiorSlope(h[k - 1], m[k - 1], h[k], m[k]);
  if (periodic) {
    d_[0] = d_[n - 1] = interiorSlope(h[n - 2], m[n - 2], h[0], m[0]);
  } else {
    d_[0] = edgeSlope(h[0], m[0], h[1], m[1]);
    d_[n - 1] = edgeSlope(h[n - 2], m[n - 2], h[n - 3], m[n - 3]);
  }
}

size_t MonotoneCubic::interval(double x) const {
  const auto upper = std::upper_bound(x_.begin() + 1, x_.end() - 1, x);
  return static_cast<size_t>(upper - x_.begin()) - 1;
}

double MonotoneCubic::value(double x) const {
  if (x <= x_.front()) return y_.front();
  if (x >= x_.back()) return y_.back();
  const size_t k = interval(x);
  const double h = x_[k + 1] - x_[k];
  const double s = (x - x_[k]) / h;
  // Cubic Hermite basis.
  const double h00 = (1.0 + 2.0 * s) * (1.0 - s) * (1.0 - s);
  const double h10 = s * (1.0 - s) * (1.0 - s);
  const double h01 = s * s * (3.0 - 2.0 * s);
  const double h11 = s * s * (s - 1.0);
  return h00 * y_[k] + h10 * h * d_[k] + h01 * y_[k + 1] + h11 * h * d_[k + 1];
}

double MonotoneCubic::slope(double x) const {
  if (x < x_.front() || x > x_.back()) return 0.0;
  const size_t k = interval(std::min(x, x_.back()));
  const double h = x_[k + 1] - x_[k];
  const double s = (x - x_[k]) / h;
  const double dh00 = 6.0 * s * (s - 1.0) / h;
  const double dh10 = (1.0 - s) * (1.0 - 3.0 * s);
  const double dh01 = -dh00;
  const double dh11 = s * (3.0 * s - 2.0);
  return dh00 * y_[k] + dh10 * d_[k] + dh01 * y_[k + 1] + dh11 * d_[k + 1];
}

}  // namespace flypath::spline
