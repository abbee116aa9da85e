#include "spline/interpolation.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include <glm/geometric.hpp>

#include "spline/banded_system.h"
#include "spline/basis.h"
#include "spline/finite.h"
#include "spline/knot_insertion.h"

namespace flypath::spline {

namespace {

// One interpolation condition: P(u) = value (derivative 0) or P'(u) = value (derivative 1).
struct Condition {
  double u = 0.0;
  int derivative = 0;
  glm::dvec3 value{0.0};
};

// The parameters u_0 ... u_n (closed: u_n is the return to Q_0) spaced by the
// parameterization and scaled to the polygon's length.
std::vector<double> pointParameters(const InterpolationInput& input) {
  const std::vector<glm::dvec3>& q = input.points;
  const size_t n = q.size();
  const size_t segments = input.closed ? n : n - 1;
  std::vector<double> u(segments + 1, 0.0);
  double chord = 0.0;
  for (size_t k = 1; k <= segments; ++k) {
    const double d = glm::length(q[k % n] - q[k - 1]);
    chord += d;
    const double step = input.parameterization == Parameterization::Uniform ? 1.0
                        : input.parameterization == Parameterization::Chord ? d
                                                                            : std::sqrt(d);
    u[k] = u[k - 1] + step;
  }
  const double scale = chord / u.back();
  for (double& value : u) value *= scale;
  u.back() = chord;
  return u;
}

std::vector<Condition> conditions(const InterpolationInput& input, const std::vector<double>& u) {
  std::vector<Condition> rows;
  size_t nextTangent = 0;
  for (size_t k = 0; k < input.points.size(); ++k) {
    rows.push_back({u[k], 0, input.points[k]});
    if (nextTangent < input.tangents.size() &&
        input.tangents[nextTangent].first == static_cast<int>(k))
      rows.push_back({u[k], 1, input.tangents[nextTangent++].second});
  }
  return rows;
}

// The non-zero entries of one collocation row: column -> value.
using SparseRow = std::map<int, double>;

SparseRow collocationRow(const KnotVector& knots, int order, const Condition& row) {
  const int span = findSpan(knots, order, row.u);
  double ders[kMaxOrder * kMaxOrder];
  basisFunctionDerivatives(knots, span, order, row.u, row.derivative, ders);
  SparseRow entries;
  for (int i = 0; i < order; ++i) {
    const double value = ders[row.derivative * kMaxOrder + i];
    if (value != 0.0) entries[span - order + 1 + i] += value;
  }
  return entries;
}

// Solves the system whose row r is rows[r] against rhs[r], with row r placed at position
// rowPosition[r] and unknown j at columnPosition[j]: a banded solve of the permuted system.
std::vector<glm::dvec3> solveRows(const std::vector<SparseRow>& rows,
                                  const std::vector<glm::dvec3>& rhs,
                                  const std::vector<int>& rowPosition,
                                  const std::vector<int>& columnPosition) {
  const int n = static_cast<int>(rows.size());
  int lower = 0;
  int upper = 0;
  for (int r = 0; r < n; ++r)
    for (const auto& [column, value] : rows[r]) {
      const int offset = columnPosition[column] - rowPosition[r];
      lower = std::max(lower, -offset);
      upper = std::max(upper, offset);
    }
  BandedMatrix matrix(n, lower, upper);
  std::vector<glm::dvec3> b(static_cast<size_t>(n));
  for (int r = 0; r < n; ++r) {
    for (const auto& [column, value] : rows[r])
      matrix.at(rowPosition[r], columnPosition[column]) += value;
    b[rowPosition[r]] = rhs[r];
  }
  if (!solveBanded(matrix, b))
    throw std::runtime_error("the interpolation system is singular to working precision");
  std::vector<glm::dvec3> x(static_cast<size_t>(n));
  for (int j = 0; j < n; ++j) x[j] = b[columnPosition[j]];
  return x;
}

std::vector<int> identity(int n) {
  std::vector<int> order(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) order[i] = i;
  return order;
}

Interpolant interpolateOpen(const InterpolationInput& input, const std::vector<double>& u) {
  const std::vector<Condition> rows = conditions(input, u);
  const int count = static_cast<int>(rows.size());  // control points
  const int p = input.order - 1;
  // Knots by averaging over the conditions' parameters (a point with a tangent counts twice).
  KnotVector knots(static_cast<size_t>(p + 1), rows.front().u);
  for (int j = 1; j <= count - 1 - p; ++j) {
    double sum = 0.0;
    for (int i = j; i <= j + p - 1; ++i) sum += rows[i].u;
    knots.push_back(sum / p);
  }
  knots.insert(knots.end(), static_cast<size_t>(p + 1), rows.back().u);

  std::vector<SparseRow> matrix;
  std::vector<glm::dvec3> rhs;
  for (const Condition& row : rows) {
    matrix.push_back(collocationRow(knots, input.order, row));
    rhs.push_back(row.value);
  }
  const std::vector<int> order = identity(count);
  Interpolant result;
  result.curve = BSplineCurve{input.order, std::move(knots), solveRows(matrix, rhs, order, order)};
  result.parameters = u;
  return result;
}

int positiveMod(int a, int n) {
  return ((a % n) + n) % n;
}

Interpolant interpolateClosed(const InterpolationInput& input, const std::vector<double>& u) {
  const std::vector<Condition> rows = conditions(input, u);
  const int count = static_cast<int>(rows.size());  // N periodic control points
  const int p = input.order - 1;
  const double period = u.back();
  // The conditions' parameters extended periodically, and the periodic averaged knots
  // tau_j = (v_j + ... + v_{j+p-1}) / p for any integer j.
  auto v = [&](int i) {
    const int wraps = (i >= 0 ? i : i - count + 1) / count;
    return rows[positiveMod(i, count)].u + wraps * period;
  };
  auto tau = [&](int j) {
    double sum = 0.0;
    for (int i = j; i <= j + p - 1; ++i) sum += v(i);
    return p > 0 ? sum / p : v(j);
  };
  // An unclamped open representation over `periods` periods: knots t_i = tau_{i-p}, control
  // point i is periodic control point (i - p) mod N, domain [tau_0, tau_0 + periods T].
  auto openKnots = [&](int periods) {
    KnotVector knots;
    for (int i = 0; i <= periods * count + 2 * p; ++i) knots.push_back(tau(i - p));
    return knots;
  };
  const KnotVector onePeriod = openKnots(1);
  const double begin = tau(0);
  auto inDomain = [&](double x) { return x < begin ? x + period : x; };

  // Collocation rows in periodic columns.
  std::vector<SparseRow> matrix;
  std::vector<glm::dvec3> rhs;
  for (const Condition& row : rows) {
    Condition shifted = row;
    shifted.u = inDomain(row.u);
    SparseRow periodic;
    for (const auto& [column, value] : collocationRow(onePeriod, input.order, shifted))
      periodic[positiveMod(column - p, count)] += value;
    matrix.push_back(std::move(periodic));
    rhs.push_back(row.value);
  }
  // Pair row r with column (c_0 + r) mod N, c_0 the middle of row 0's cyclic support, so the
  // system is cyclically banded, then interleave the positions 0, N-1, 1, N-2, ... so that
  // the wrap-around entries fall into the band as well.
  std::vector<int> interleaved(static_cast<size_t>(count));
  for (int i = 0, lo = 0, hi = count - 1; i < count; ++i) interleaved[i % 2 == 0 ? lo++ : hi--] = i;
  const SparseRow& row0 = matrix.front();
  int supportStart = row0.begin()->first;
  for (const auto& entry : row0)
    if (!row0.count(positiveMod(entry.first - 1, count))) supportStart = entry.first;
  const int middle = supportStart + static_cast<int>(row0.size()) / 2;
  std::vector<int> rowPosition(static_cast<size_t>(count));
  for (int r = 0; r < count; ++r) rowPosition[r] = interleaved[positiveMod(middle + r, count)];
  const std::vector<glm::dvec3> periodicPoints = solveRows(matrix, rhs, rowPosition, interleaved);

  // Two periods as an open B-spline, then the piece from Q_0 once round, clamped.
  BSplineCurve twoPeriods;
  twoPeriods.order = input.order;
  twoPeriods.knots = openKnots(2);
  for (int i = 0; i < 2 * count + p; ++i)
    twoPeriods.points.push_back(periodicPoints[positiveMod(i - p, count)]);
  const double start = inDomain(rows.front().u);
  BSplineCurve loop = extractSegment(twoPeriods, start, start + period);
  // Parameters from 0 at Q_0; the end knots exactly 0 and T.
  for (double& knot : loop.knots) knot -= start;
  for (int i = 0; i < input.order; ++i) {
    loop.knots[i] = 0.0;
    loop.knots[loop.knots.size() - 1 - i] = period;
  }
  Interpolant result;
  result.curve = std::move(loop);
  result.parameters = u;
  return result;
}

}  // namespace

const char* parameterizationName(Parameterization parameterization) {
  switch (parameterization) {
    case Parameterization::Uniform:
      return "uniform";
    case Parameterization::Chord:
      return "chord";
    case Parameterization::Centripetal:
      return "centripetal";
  }
  return "?";
}

std::optional<InterpolationProblem> interpolationProblem(const InterpolationInput& input) {
  using Where = InterpolationProblem::Where;
  const int n = static_cast<int>(input.points.size());
  const int minimum = input.closed ? 3 : 2;
  if (n < minimum)
    return InterpolationProblem{Where::Points, -1,
                                std::string(input.closed ? "a closed" : "an") +
                                    " interpolating curve needs at least " +
                                    std::to_string(minimum) + " points, got " + std::to_string(n)};
  for (int k = 0; k < n; ++k)
    if (!isFinite(input.points[k]))
      return InterpolationProblem{
          Where::Point, k,
          "point " + std::to_string(k) + " is not finite; coordinates must be numbers"};
  for (int k = 1; k < n; ++k)
    if (input.points[k] == input.points[k - 1])
      return InterpolationProblem{Where::Point, k,
                                  "points " + std::to_string(k - 1) + " and " + std::to_string(k) +
                                      " are equal; consecutive waypoints must differ (the curve "
                                      "would have to stop or turn back there)"};
  if (input.closed && input.points.back() == input.points.front())
    return InterpolationProblem{Where::Point, n - 1,
                                "the last point repeats the first; a closed curve returns to its "
                                "first point by itself, so leave the last one out"};
  int previous = -1;
  for (size_t i = 0; i < input.tangents.size(); ++i) {
    const auto& [index, tangent] = input.tangents[i];
    const int t = static_cast<int>(i);
    if (index < 0 || index >= n)
      return InterpolationProblem{Where::Tangent, t,
                                  "tangent index " + std::to_string(index) +
                                      " is not a point; the points are numbered 0 to " +
                                      std::to_string(n - 1)};
    if (index <= previous)
      return InterpolationProblem{Where::Tangent, t,
                                  "tangent index " + std::to_string(index) + " is given twice"};
    previous = index;
    if (!isFinite(tangent) || !(glm::length(tangent) > 0.0))
      return InterpolationProblem{
          Where::Tangent, t,
          "the tangent at point " + std::to_string(index) + " must be a finite, non-zero vector"};
  }
  const int conditions = n + static_cast<int>(input.tangents.size());
  if (input.order < 2 || input.order > kMaxOrder)
    return InterpolationProblem{Where::Order, -1,
                                "order " + std::to_string(input.order) +
                                    " is out of range; an interpolating curve has order 2 "
                                    "(polyline) to " +
                                    std::to_string(kMaxOrder) + " (4, cubic, is the default)"};
  if (input.order > conditions)
    return InterpolationProblem{
        Where::Order, -1,
        "order " + std::to_string(input.order) + " is too high for " + std::to_string(n) +
            " points" +
            (input.tangents.empty()
                 ? ""
                 : " and " + std::to_string(input.tangents.size()) + " tangents") +
            "; the order can be at most the number of points" +
            (input.tangents.empty() ? "" : " plus tangents") + ", here " +
            std::to_string(conditions)};
  if (!input.tangents.empty() && input.order < 3)
    return InterpolationProblem{Where::Order, -1,
                                "tangents need order 3 or more (a polyline, order 2, has no "
                                "tangent to set)"};
  return std::nullopt;
}

Interpolant interpolate(const InterpolationInput& input) {
  const std::vector<double> u = pointParameters(input);
  return input.closed ? interpolateClosed(input, u) : interpolateOpen(input, u);
}

}  // namespace flypath::spline
