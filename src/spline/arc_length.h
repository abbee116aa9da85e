#pragma once

// Arc length s(t) = integral of |dP/dt| from the start of the domain, and its inverse t(s),
// for constant-speed motion along a curve.

#include <functional>
#include <vector>

#include "spline/bezier.h"
#include "spline/bspline_curve.h"

namespace flypath::spline {

// s(t) and t(s) of one curve. Built once: the domain is cut at its breakpoints (knots, where
// the speed may lose smoothness), each piece is split adaptively until the 16-point
// Gauss-Legendre rule agrees with its two halves to ~1e-13 of the whole curve's length (its
// share by parameter width; at most 2^15 cuts, reached only where the speed is rounding noise,
// as on a span where the curve stands still), and the table keeps s at every cut. s(t) then
// integrates from the nearest cut with the same rule; t(s) is Newton's method on s(t) - s
// safeguarded by bisection inside the bracketing cut interval. Both are accurate to better
// than 1e-9 relative to the curve's length (1e-12 in practice); no polyline is involved.
class ArcLengthTable {
 public:
  using SpeedFunction = std::function<double(double)>;  // t -> |dP/dt|

  // `breakpoints`: increasing parameter values, the first and last the ends of the domain.
  ArcLengthTable(SpeedFunction speed, std::vector<double> breakpoints);

  double length() const { return cutS_.back(); }
  double begin() const { return cutT_.front(); }
  double end() const { return cutT_.back(); }

  // s(t), t clamped to the domain.
  double arcLengthAt(double t) const;
  // The parameter t in the domain with s(t) = s, s clamped to [0, length()]. Where the curve
  // stands still over an interval (s constant), the first such t.
  double parameterAt(double s) const;

  // How many pieces the adaptive integration made (for tests and benchmarks).
  size_t pieceCount() const { return cutT_.size() - 1; }

 private:
  void addPiece(double a, double b, double whole, double tolerancePerUnit, int depth);

  SpeedFunction speed_;
  std::vector<double> cutT_;  // increasing parameters
  std::vector<double> cutS_;  // s at each cut; cutS_[0] = 0
};

// Tables for the curve types; the table keeps a copy of the curve.
ArcLengthTable arcLengthTable(const BezierCurve& curve);
ArcLengthTable arcLengthTable(const BSplineCurve& curve);
ArcLengthTable arcLengthTable(const NurbsCurve& curve);

}  // namespace flypath::spline
