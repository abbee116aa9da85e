#pragma once

// Knot vectors of B-splines of order m over L+1 control points (the seed's notation: L+m+1
// knots t_0 ... t_{L+m}, parameter domain [t_{m-1}, t_{L+1}]).

#include <optional>
#include <span>
#include <string>
#include <vector>

namespace flypath::spline {

using KnotVector = std::vector<double>;

// The largest order the B-spline kernels accept. Degree 23 is far beyond any camera path or
// surface patch; the bound lets the kernels keep their scratch arrays on the stack.
inline constexpr int kMaxOrder = 24;

// A closed parameter interval [begin, end].
struct ParamRange {
  double begin = 0;
  double end = 1;
  double length() const { return end - begin; }
};

// Uniform knots t_k = k, k = 0 ... L+m; the domain is [m-1, L+1].
KnotVector uniformKnots(int pointCount, int order);

// The seed's standard (open, clamped) knot vector: m zeros, then 1 ... L-m+1, then m copies
// of L-m+2. With it the curve interpolates its first and last control points.
// Example: 8 points, m = 4 -> (0,0,0,0,1,2,3,4,5,5,5,5).
KnotVector standardKnots(int pointCount, int order);

// Why `knots` cannot define a B-spline of `order` over `pointCount` control points, or
// nothing when it can. Checks, in order: 1 <= m <= kMaxOrder, m <= L+1, exactly L+m+1
// knots, all finite, non-decreasing, no knot value repeated more than m times, and a
// non-empty domain t_{m-1} < t_{L+1}. Knot indices in messages are 0-based.
std::optional<std::string> knotVectorProblem(std::span<const double> knots, int pointCount,
                                             int order);

// Why (order, pointCount) cannot make a B-spline, or nothing: the checks of
// knotVectorProblem that do not involve the knots themselves.
std::optional<std::string> orderProblem(int pointCount, int order);

// The parameter domain [t_{m-1}, t_{L+1}] of a valid knot vector.
ParamRange bsplineDomain(std::span<const double> knots, int order);

// The distinct knot values inside the domain, both ends included: the breakpoints between
// the curve's polynomial pieces.
std::vector<double> domainBreakpoints(std::span<const double> knots, int order);

}  // namespace flypath::spline
