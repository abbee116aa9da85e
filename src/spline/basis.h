#pragma once

// The B-spline basis N_{k,m}(t) of the seed, evaluated the efficient way: find the knot span
// that holds t, then build the m functions that are non-zero there with the triangular
// Cox-de Boor scheme (The NURBS Book, A2.1-A2.3), O(m^2) work instead of the exponential
// recursion.
//
// Span convention. The seed defines N_{k,1}(t) = 1 for t_k < t <= t_{k+1}: spans are
// closed on the right. The span of t is therefore the k with t_k < t <= t_{k+1}, and at
// a knot the basis takes its value from the span on the left (left limits). At the left end
// of the domain, t = t_{m-1}, no span of the domain contains t under that rule; there the
// basis takes its right limit, from the first non-empty span of the domain. Hence a curve is
// continuous on its whole closed domain [t_{m-1}, t_{L+1}], and the right end t_{L+1} needs
// no special case (unlike the left-closed convention t_k <= t < t_{k+1} of The NURBS Book
// and SciPy, which special-cases the right end instead).

#include <algorithm>
#include <cstddef>
#include <span>

#include "spline/knots.h"

namespace flypath::spline {

// The span index k, m-1 <= k <= L, with t_k < t <= t_{k+1}; t at or left of the domain gives
// the first non-empty span, t right of the domain the last one. For parameters in no
// particular order: first one probe where t would lie if the domain's knots were evenly
// spaced, which finds the span of uniformKnots and standardKnots (flypath's defaults) without
// a search; when it misses, a branchless binary search over the domain's knots.
inline int findSpan(std::span<const double> knots, int order, double t) {
  const int m = order;
  const int L = static_cast<int>(knots.size()) - m - 1;
  const double* knot = knots.data();

  // The probe. x is clamped before the conversion so that no t (huge, infinite, NaN) makes the
  // double-to-int conversion undefined; the span test below is exact, so a probe that rounding
  // or uneven knots put in the wrong span only costs the search.
  const double spanCount = L - m + 2;
  double x = (t - knot[m - 1]) * spanCount / (knot[L + 1] - knot[m - 1]);
  x = x > 0.0 ? x : 0.0;
  x = x < spanCount - 1 ? x : spanCount - 1;
  int guess = m - 1 + static_cast<int>(x);
  // At a knot x is whole and lands one span right: spans are closed on the right.
  guess -= (t <= knot[guess]) & (guess > m - 1);
  if (knot[guess] < t && t <= knot[guess + 1]) return guess;

  // Lower bound of t in knots[m-1 .. L+1]: the first knot >= t.
  const double* base = knot + (m - 1);
  size_t n = static_cast<size_t>(L + 3 - m);
  while (n > 1) {
    const size_t half = n / 2;
    base = (base[half] < t) ? base + half : base;
    n -= half;
  }
  int k = static_cast<int>(base - knot) + (*base < t) - 1;
  if (k < m - 1) {
    // t <= t_{m-1}: the right limit at the left end, from the first non-empty span.
    k = m - 1;
    while (knots[k + 1] <= knots[m - 1]) ++k;
  }
  if (k > L) {
    // t > t_{L+1}: the last non-empty span, which is not span L where t_L = t_{L+1}.
    k = L;
    while (knots[k] >= knots[L + 1]) --k;
  }
  return k;
}

// findSpan for parameters that arrive in order, as a path samples them: tries the span of
// the previous call (`hint`), or its right neighbour when t has passed the hint's right end,
// before searching. The choice between the two is arithmetic, not a branch: at a few samples
// per span, which of them holds t is too irregular to predict.
inline int findSpanNear(std::span<const double> knots, int order, double t, int hint) {
  const int L = static_cast<int>(knots.size()) - order - 1;
  if (hint >= order - 1 && hint <= L) {
    int k = hint + (knots[hint + 1] < t);
    k = k < L ? k : L;
    if (knots[k] < t && t <= knots[k + 1]) return k;
  }
  return findSpan(knots, order, t);
}

// The m basis functions non-zero on span `span`: values[i] = N_{span-m+1+i, m}(t),
// i = 0 ... m-1. (The NURBS Book, A2.2.) `kOrder` > 0 fixes the order at compile time so the
// loops unroll; 0 takes it from `order`.
template <int kOrder = 0>
inline void basisFunctions(std::span<const double> knots, int span, int order, double t,
                           double* values) {
  const int p = (kOrder > 0 ? kOrder : order) - 1;
  double left[kMaxOrder];
  double right[kMaxOrder];
  values[0] = 1.0;
  for (int j = 1; j <= p; ++j) {
    left[j] = t - knots[span + 1 - j];
    right[j] = knots[span + j] - t;
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      const double temp = values[r] / (right[r + 1] + left[j - r]);
      values[r] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    values[j] = saved;
  }
}

// basisFunctions and their first derivatives: values[i] = N_{span-m+1+i, m}(t) as there,
// derivs[i] = d/dt N_{span-m+1+i, m}(t). The derivative comes from the last step of the
// triangle, N'_{j,m} = (m-1) (N_{j,m-1} / (t_{j+m-1} - t_j) - N_{j+1,m-1} / (t_{j+m} - t_{j+1}))
// (The NURBS Book, eq. 2.9), whose quotients that step computes anyway: about half the
// divisions of basisFunctionDerivatives with derivCount = 1, and no m x m scratch table.
template <int kOrder = 0>
inline void basisFunctionsWithDerivative(std::span<const double> knots, int span, int order,
                                         double t, double* values, double* derivs) {
  const int p = (kOrder > 0 ? kOrder : order) - 1;
  constexpr int kSize = kOrder > 0 ? kOrder : kMaxOrder;
  double left[kSize];
  double right[kSize];
  values[0] = 1.0;
  derivs[0] = 0.0;
  for (int j = 1; j <= p; ++j) {
    left[j] = t - knots[span + 1 - j];
    right[j] = knots[span + j] - t;
    double saved = 0.0;
    double previousTemp = 0.0;
    for (int r = 0; r < j; ++r) {
      const double temp = values[r] / (right[r + 1] + left[j - r]);
      values[r] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
      if (j == p) {
        derivs[r] = p * (previousTemp - temp);
        previousTemp = temp;
      }
    }
    values[j] = saved;
    if (j == p) derivs[j] = p * previousTemp;
  }
}

// The m basis functions on `span` and their derivatives up to `derivCount`:
// ders[d * kMaxOrder + i] = d^d/dt^d N_{span-m+1+i, m}(t). Derivatives of order >= m are zero.
// (The NURBS Book, A2.3.)
template <int kOrder = 0>
inline void basisFunctionDerivatives(std::span<const double> knots, int span, int order, double t,
                                     int derivCount, double* ders) {
  const int p = (kOrder > 0 ? kOrder : order) - 1;
  // Scratch sized by the order when it is fixed: a 4 x 4 table, not a 24 x 24 one.
  constexpr int kSize = kOrder > 0 ? kOrder : kMaxOrder;
  // ndu[j][r]: basis functions (upper triangle incl. diagonal) and knot differences (lower).
  double ndu[kSize][kSize];
  double left[kSize];
  double right[kSize];
  ndu[0][0] = 1.0;
  for (int j = 1; j <= p; ++j) {
    left[j] = t - knots[span + 1 - j];
    right[j] = knots[span + j] - t;
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      ndu[j][r] = right[r + 1] + left[j - r];
      const double temp = ndu[r][j - 1] / ndu[j][r];
      ndu[r][j] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    ndu[j][j] = saved;
  }
  for (int j = 0; j <= p; ++j) ders[j] = ndu[j][p];
  const int n = std::min(derivCount, p);
  for (int d = p + 1; d <= derivCount; ++d)
    for (int j = 0; j <= p; ++j) ders[d * kMaxOrder + j] = 0.0;
  if (n == 0) return;

  // Rows of coefficients a_{k,j}, alternating between two buffers (zeroed only to keep the
  // compiler's uninitialized-use analysis quiet; every read follows a write).
  double a[2][kSize];
  for (int j = 0; j <= p; ++j) a[0][j] = a[1][j] = 0.0;
  for (int r = 0; r <= p; ++r) {
    int s1 = 0;
    int s2 = 1;
    a[0][0] = 1.0;
    for (int k = 1; k <= n; ++k) {
      double d = 0.0;
      const int rk = r - k;
      const int pk = p - k;
      if (r >= k) {
        a[s2][0] = a[s1][0] / ndu[pk + 1][rk];
        d = a[s2][0] * ndu[rk][pk];
      }
      const int j1 = (rk >= -1) ? 1 : -rk;
      const int j2 = (r - 1 <= pk) ? k - 1 : p - r;
      for (int j = j1; j <= j2; ++j) {
        a[s2][j] = (a[s1][j] - a[s1][j - 1]) / ndu[pk + 1][rk + j];
        d += a[s2][j] * ndu[rk + j][pk];
      }
      if (r <= pk) {
        a[s2][k] = -a[s1][k - 1] / ndu[pk + 1][r];
        d += a[s2][k] * ndu[r][pk];
      }
      ders[k * kMaxOrder + r] = d;
      std::swap(s1, s2);
    }
  }
  // Multiply by p! / (p-k)!.
  double factor = p;
  for (int k = 1; k <= n; ++k) {
    for (int j = 0; j <= p; ++j) ders[k * kMaxOrder + j] *= factor;
    factor *= (p - k);
  }
}

// One basis function N_{k,m}(t), 0 <= k <= L, for any t in [t_0, t_{L+m}] (not only the
// domain): the seed's recursion with N_{j,1} = 1 on t_j < t <= t_{j+1}, except at the left
// end of the domain, t = t_{m-1}, where it is the right limit as above. Zero outside the
// support [t_k, t_{k+m}]. (The NURBS Book, A2.4.) For plots and tests; curves use the span
// kernels.
double basisFunction(std::span<const double> knots, int k, int order, double t);

// d/dt N_{k,m}(t) = (m-1) (N_{k,m-1}/(t_{k+m-1}-t_k) - N_{k+1,m-1}/(t_{k+m}-t_{k+1})), with
// a term dropped where its knot difference is zero; same conventions as basisFunction.
double basisFunctionDerivative(std::span<const double> knots, int k, int order, double t);

}  // namespace flypath::spline
