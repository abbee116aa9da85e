#pragma once

// Shared pieces of the spline tests: fixed-seed random knot vectors, curves and surfaces,
// parameter sets that include the knots, finite differences, a convex-hull check, and
// printing for failure messages.

#include <algorithm>
#include <cmath>
#include <random>
#include <span>
#include <sstream>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "spline/bspline_curve.h"
#include "spline/knots.h"
#include "spline/nurbs_surface.h"
#include "support/value_text.h"

namespace flypath::spline::testing {

// One seed for all random cases, so that every failure can be reproduced.
using flypath::testing::kSeed;

inline double uniform(std::mt19937& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

inline int uniformInt(std::mt19937& rng, int lo, int hi) {
  return std::uniform_int_distribution<int>(lo, hi)(rng);
}

// --- Printing for failure messages ---------------------------------------------------------

using flypath::testing::text;  // numbers and point lists (support/value_text.h)

inline std::string text(const BSplineCurve& curve) {
  return "order=" + std::to_string(curve.order) + " knots=" + text(curve.knots) +
         " points=" + text(curve.points);
}

inline std::string text(const NurbsCurve& curve) {
  return "order=" + std::to_string(curve.order) + " knots=" + text(curve.knots) +
         " points=" + text(curve.points) + " weights=" + text(curve.weights);
}

inline std::string text(const NurbsSurface& surface) {
  return "orderU=" + std::to_string(surface.orderU) + " orderV=" + std::to_string(surface.orderV) +
         " knotsU=" + text(surface.knotsU) + " knotsV=" + text(surface.knotsV) + " grid " +
         std::to_string(surface.countU) + "x" + std::to_string(surface.countV) +
         " points=" + text(surface.points) + " weights=" + text(surface.weights);
}

// --- Random knot vectors, curves, surfaces -------------------------------------------------

struct KnotOptions {
  bool clamped = false;     // m equal knots at each end (the standard knot vector's shape)
  int maxMultiplicity = 1;  // of knots between the end groups; at most the order
  double repeatChance = 0.3;
};

// A valid knot vector of L+m+1 = pointCount+order knots: knot gaps uniform in [0.1, 1.5],
// each knot repeated with `repeatChance` up to `maxMultiplicity` times, starting anywhere in
// [-3, 3].
inline KnotVector randomKnots(std::mt19937& rng, int pointCount, int order,
                              const KnotOptions& options) {
  const int m = order;
  const size_t count = static_cast<size_t>(pointCount + order);
  for (;;) {
    KnotVector knots;
    double value = uniform(rng, -3.0, 3.0);
    int multiplicity = 0;
    auto push = [&](double t) {
      multiplicity = (!knots.empty() && knots.back() == t) ? multiplicity + 1 : 1;
      knots.push_back(t);
    };
    const size_t endCount = options.clamped ? static_cast<size_t>(m) : 0;
    for (size_t j = 0; j < endCount; ++j) push(value);
    const size_t interiorEnd = count - endCount;
    while (knots.size() < interiorEnd) {
      const bool repeat = !knots.empty() && multiplicity < options.maxMultiplicity &&
                          (!options.clamped || knots.size() > endCount) &&
                          uniform(rng, 0.0, 1.0) < options.repeatChance;
      if (!repeat) value += uniform(rng, 0.1, 1.5);
      push(value);
    }
    value += uniform(rng, 0.1, 1.5);
    for (size_t j = 0; j < endCount; ++j) push(value);
    if (!knotVectorProblem(knots, pointCount, order)) return knots;
  }
}

inline std::vector<glm::dvec3> randomPoints(std::mt19937& rng, int count, double scale = 10.0) {
  std::vector<glm::dvec3> points(static_cast<size_t>(count));
  for (glm::dvec3& p : points)
    p = glm::dvec3(uniform(rng, -scale, scale), uniform(rng, -scale, scale),
                   uniform(rng, -scale, scale));
  return points;
}

// A random affine map p -> linear p + offset, the linear part's entries uniform in [-2, 2]:
// for the seed's affine invariance.
struct Affine {
  glm::dmat3 linear{0.0};
  glm::dvec3 offset{0.0};
  glm::dvec3 operator()(const glm::dvec3& p) const { return linear * p + offset; }
};

inline Affine randomAffine(std::mt19937& rng) {
  Affine map;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) map.linear[c][r] = uniform(rng, -2.0, 2.0);
  map.offset = randomPoints(rng, 1)[0];
  return map;
}

inline std::vector<double> randomWeights(std::mt19937& rng, int count) {
  std::vector<double> weights(static_cast<size_t>(count));
  for (double& w : weights) w = std::exp(uniform(rng, std::log(0.25), std::log(4.0)));
  return weights;
}

// A random valid B-spline curve: order in [minOrder, maxOrder], order ... order+6 points.
inline BSplineCurve randomCurve(std::mt19937& rng, int minOrder, int maxOrder,
                                KnotOptions options) {
  BSplineCurve curve;
  curve.order = uniformInt(rng, minOrder, maxOrder);
  const int pointCount = curve.order + uniformInt(rng, 0, 6);
  options.maxMultiplicity = std::min(options.maxMultiplicity, curve.order);
  curve.knots = randomKnots(rng, pointCount, curve.order, options);
  curve.points = randomPoints(rng, pointCount);
  return curve;
}

inline NurbsCurve randomNurbsCurve(std::mt19937& rng, int minOrder, int maxOrder,
                                   KnotOptions options) {
  const BSplineCurve curve = randomCurve(rng, minOrder, maxOrder, options);
  return {curve.order, curve.knots, curve.points,
          randomWeights(rng, static_cast<int>(curve.points.size()))};
}

// A random valid surface; `rational` adds random weights.
inline NurbsSurface randomSurface(std::mt19937& rng, int minOrder, int maxOrder, bool rational,
                                  KnotOptions options) {
  NurbsSurface surface;
  surface.orderU = uniformInt(rng, minOrder, maxOrder);
  surface.orderV = uniformInt(rng, minOrder, maxOrder);
  surface.countU = surface.orderU + uniformInt(rng, 0, 4);
  surface.countV = surface.orderV + uniformInt(rng, 0, 4);
  KnotOptions optionsU = options;
  KnotOptions optionsV = options;
  optionsU.maxMultiplicity = std::min(options.maxMultiplicity, surface.orderU);
  optionsV.maxMultiplicity = std::min(options.maxMultiplicity, surface.orderV);
  surface.knotsU = randomKnots(rng, surface.countU, surface.orderU, optionsU);
  surface.knotsV = randomKnots(rng, surface.countV, surface.orderV, optionsV);
  surface.points = randomPoints(rng, surface.countU * surface.countV);
  if (rational) surface.weights = randomWeights(rng, surface.countU * surface.countV);
  return surface;
}

// --- Exact conics ----------------------------------------------------------------------------

// The rational quadratic quarter of the unit circle in the xy-plane, from (1,0,0) to (0,1,0):
// points (1,0,0), (1,1,0), (0,1,0), weights 1, sqrt(2)/2, 1, knots 0,0,0,1,1,1.
inline NurbsCurve quarterCircle() {
  return {3, {0, 0, 0, 1, 1, 1}, {{1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, {1.0, std::sqrt(0.5), 1.0}};
}

// The full circle of `radius` about `center` in the plane z = center.z, counter-clockwise from
// center + (radius, 0, 0): nine points on the square around it, weights 1 at the corners'
// midpoints and sqrt(2)/2 at the corners, knots offset + scale * (0,0,0,1,1,2,2,3,3,4,4,4).
inline NurbsCurve fullCircle(const glm::dvec3& center, double radius, double knotScale,
                             double knotOffset) {
  const double square[9][2] = {{1, 0},   {1, 1},  {0, 1},  {-1, 1}, {-1, 0},
                               {-1, -1}, {0, -1}, {1, -1}, {1, 0}};
  NurbsCurve circle;
  circle.order = 3;
  for (double k : {0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4})
    circle.knots.push_back(knotOffset + knotScale * k);
  for (int j = 0; j < 9; ++j) {
    circle.points.push_back(center + radius * glm::dvec3(square[j][0], square[j][1], 0.0));
    circle.weights.push_back(j % 2 == 0 ? 1.0 : std::sqrt(0.5));
  }
  return circle;
}

// --- Parameters ----------------------------------------------------------------------------

// The span k (order-1 <= k <= L) holding t in the seed's sense t_k < t <= t_{k+1}, found by
// a plain linear scan; the first non-empty span for t at the left end of the domain.
inline int spanByScan(std::span<const double> knots, int order, double t) {
  const int L = static_cast<int>(knots.size()) - order - 1;
  for (int k = order - 1; k <= L; ++k)
    if (knots[k] < t && t <= knots[k + 1]) return k;
  for (int k = order - 1; k <= L; ++k)
    if (knots[k] < knots[k + 1]) return k;  // left end (or left of the domain)
  return L;
}

// The non-empty spans k of the domain, t_k < t_{k+1}.
inline std::vector<int> nonEmptySpans(std::span<const double> knots, int order) {
  const int L = static_cast<int>(knots.size()) - order - 1;
  std::vector<int> spans;
  for (int k = order - 1; k <= L; ++k)
    if (knots[k] < knots[k + 1]) spans.push_back(k);
  return spans;
}

// Parameters in the domain that exercise the edge cases: both ends, every knot value in the
// domain, the doubles next to every knot, and `randomCount` uniform random parameters.
inline std::vector<double> testParameters(std::mt19937& rng, std::span<const double> knots,
                                          int order, int randomCount) {
  const ParamRange domain = bsplineDomain(knots, order);
  std::vector<double> ts{domain.begin, domain.end};
  for (double knot : knots) {
    if (knot < domain.begin || knot > domain.end) continue;
    ts.push_back(knot);
    if (knot > domain.begin) ts.push_back(std::nextafter(knot, domain.begin));
    if (knot < domain.end) ts.push_back(std::nextafter(knot, domain.end));
  }
  for (int j = 0; j < randomCount; ++j) ts.push_back(uniform(rng, domain.begin, domain.end));
  std::sort(ts.begin(), ts.end());
  ts.erase(std::unique(ts.begin(), ts.end()), ts.end());
  return ts;
}

// A random parameter inside span k, at least `margin` (a fraction of the span's width) from
// both of its knots.
inline double randomInSpan(std::mt19937& rng, std::span<const double> knots, int span,
                           double margin) {
  const double a = knots[span];
  const double b = knots[span + 1];
  return uniform(rng, a + margin * (b - a), b - margin * (b - a));
}

// --- Finite differences ----------------------------------------------------------------------

// Fourth-order central differences of f at t with step h: error O(h^4).
template <class F>
auto centralFirst(const F& f, double t, double h) {
  return (f(t - 2 * h) - 8.0 * f(t - h) + 8.0 * f(t + h) - f(t + 2 * h)) / (12.0 * h);
}

template <class F>
auto centralSecond(const F& f, double t, double h) {
  return (-f(t - 2 * h) + 16.0 * f(t - h) - 30.0 * f(t) + 16.0 * f(t + h) - f(t + 2 * h)) /
         (12.0 * h * h);
}

// --- Geometry --------------------------------------------------------------------------------

inline double maxNorm(std::span<const glm::dvec3> points) {
  double scale = 0.0;
  for (const glm::dvec3& p : points) scale = std::max(scale, glm::length(p));
  return scale;
}

// The distance from `x` to the convex hull of `points` (zero inside), exactly up to rounding,
// for the handful of points of a control polygon. The nearest point of the hull lies in the
// relative interior of a simplex of at most 4 of the points (Caratheodory), where it is the
// projection of x onto their affine hull with non-negative barycentric coordinates; so the
// distance is the least over all subsets of up to 4 affinely independent points whose
// projection has such coordinates.
inline double distanceToHull(const glm::dvec3& x, std::span<const glm::dvec3> points) {
  const size_t n = points.size();
  double scale = 0.0;
  for (const glm::dvec3& p : points) scale = std::max(scale, glm::length(p - points[0]));
  double best = 1e300;
  // One subset: base point points[i[0]] and edge vectors to the others.
  auto trySubset = [&](const size_t* index, int count) {
    const glm::dvec3 base = points[index[0]];
    glm::dvec3 e[3];
    for (int j = 1; j < count; ++j) e[j - 1] = points[index[j]] - base;
    const int k = count - 1;
    // Normal equations G mu = r, G = E^T E (k x k, k <= 3), by Gaussian elimination.
    double g[3][4];
    for (int a = 0; a < k; ++a) {
      for (int b = 0; b < k; ++b) g[a][b] = glm::dot(e[a], e[b]);
      g[a][k] = glm::dot(e[a], x - base);
    }
    for (int col = 0; col < k; ++col) {
      int pivot = col;
      for (int row = col + 1; row < k; ++row)
        if (std::abs(g[row][col]) > std::abs(g[pivot][col])) pivot = row;
      for (int c = 0; c <= k; ++c) std::swap(g[col][c], g[pivot][c]);
      // Affinely dependent (or nearly): a smaller subset covers this face.
      if (!(std::abs(g[col][col]) > 1e-10 * scale * scale)) return;
      for (int row = col + 1; row < k; ++row) {
        const double f = g[row][col] / g[col][col];
        for (int c = col; c <= k; ++c) g[row][c] -= f * g[col][c];
      }
    }
    double mu[3] = {0, 0, 0};
    for (int row = k - 1; row >= 0; --row) {
      double sum = g[row][k];
      for (int c = row + 1; c < k; ++c) sum -= g[row][c] * mu[c];
      mu[row] = sum / g[row][row];
    }
    double lambda0 = 1.0;
    for (int j = 0; j < k; ++j) {
      if (mu[j] < -1e-12) return;
      lambda0 -= mu[j];
    }
    if (lambda0 < -1e-12) return;
    glm::dvec3 nearest = base;
    for (int j = 0; j < k; ++j) nearest += mu[j] * e[j];
    best = std::min(best, glm::length(nearest - x));
  };
  size_t index[4];
  for (index[0] = 0; index[0] < n; ++index[0]) {
    trySubset(index, 1);
    for (index[1] = index[0] + 1; index[1] < n; ++index[1]) {
      trySubset(index, 2);
      for (index[2] = index[1] + 1; index[2] < n; ++index[2]) {
        trySubset(index, 3);
        for (index[3] = index[2] + 1; index[3] < n; ++index[3]) trySubset(index, 4);
      }
    }
  }
  return best;
}

}  // namespace flypath::spline::testing
