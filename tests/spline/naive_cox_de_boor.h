#pragma once

// The B-spline basis straight from the seed's recursive definition (Cox-de Boor), with no
// span search and no reuse of intermediate values: an independent check of the span kernels
// in spline/basis.h, and the baseline of tests/spline/spline_benchmark.cpp. Its cost grows as
// 2^m, so it is for tests and benchmarks only.

#include <span>

namespace flypath::spline::testing {

// N_{k,m}(t) of the seed:
//   N_{k,1}(t) = 1 if t_k < t <= t_{k+1}, else 0;
//   N_{k,m}(t) = (t - t_k) / (t_{k+m-1} - t_k) N_{k,m-1}(t)
//              + (t_{k+m} - t) / (t_{k+m} - t_{k+1}) N_{k+1,m-1}(t),
// a term with a zero knot difference taken as 0 (0/0 := 0). Needs k + order < knots.size().
// Unlike spline::basisFunction there is no special rule at the left end of the domain: there
// this gives the left limit (all zero for a clamped knot vector).
inline double naiveBasis(std::span<const double> knots, int k, int order, double t) {
  if (order == 1) return (knots[k] < t && t <= knots[k + 1]) ? 1.0 : 0.0;
  double value = 0.0;
  const double leftWidth = knots[k + order - 1] - knots[k];
  if (leftWidth != 0.0) value += (t - knots[k]) / leftWidth * naiveBasis(knots, k, order - 1, t);
  const double rightWidth = knots[k + order] - knots[k + 1];
  if (rightWidth != 0.0)
    value += (knots[k + order] - t) / rightWidth * naiveBasis(knots, k + 1, order - 1, t);
  return value;
}

// The same recursion with the mirrored convention N_{k,1}(t) = 1 for t_k <= t < t_{k+1}
// (The NURBS Book, SciPy): the right limit of naiveBasis at every knot. The tests use it for
// the value flypath takes at the left end of the domain.
inline double naiveBasisRightLimit(std::span<const double> knots, int k, int order, double t) {
  if (order == 1) return (knots[k] <= t && t < knots[k + 1]) ? 1.0 : 0.0;
  double value = 0.0;
  const double leftWidth = knots[k + order - 1] - knots[k];
  if (leftWidth != 0.0)
    value += (t - knots[k]) / leftWidth * naiveBasisRightLimit(knots, k, order - 1, t);
  const double rightWidth = knots[k + order] - knots[k + 1];
  if (rightWidth != 0.0)
    value += (knots[k + order] - t) / rightWidth * naiveBasisRightLimit(knots, k + 1, order - 1, t);
  return value;
}

}  // namespace flypath::spline::testing
