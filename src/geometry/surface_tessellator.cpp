#include "geometry/surface_tessellator.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <span>
#include <thread>
#include <tuple>
#include <unordered_map>
#include <utility>
#include <vector>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec4.hpp>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/error.h"
#include "geometry/mesh_welding.h"
#include "spline/basis.h"
#include "spline/bspline_curve.h"

namespace flypath::geometry {

namespace {

using spline::NurbsCurve;
using spline::NurbsSurface;

constexpr double kSideShare = 0.1;      // sides are split to this fraction of the tolerance
constexpr double kInteriorShare = 1.0;  // interior layouts aim at this fraction
constexpr double kSafety = 1.15;        // on sampled second derivatives
constexpr int kSideSamples = 12;        // intervals sampled along a side
constexpr int kCellSamples = 6;         // intervals sampled along each direction of a cell
constexpr int kMaxRefinements = 8;      // of one side or one cell before giving up
constexpr int kProjectionSteps = 8;     // Gauss-Newton steps onto the surface (distanceToSurface)
constexpr int kProjectionHalvings = 4;  // of a projection step that comes no closer
// Two normals of one crease vertex farther apart than this get a vertex each (the welding's
// normal tolerance, so the weld would not merge them either).
constexpr double kCreaseNormalGap = 1e-9;

std::string text(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", x);
  return buffer;
}

// The largest absolute coordinate and the bounding-box diagonal of the control points: the
// scale against which rounding noise is judged.
double controlScale(const NurbsSurface& s) {
  glm::dvec3 lo = s.points.front();
  glm::dvec3 hi = lo;
  double largest = 0.0;
  for (const glm::dvec3& p : s.points) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
    largest = std::max({largest, std::abs(p.x), std::abs(p.y), std::abs(p.z)});
  }
  return std::max(largest, glm::length(hi - lo));
}

bool clampedAtBegin(const spline::KnotVector& knots, int order) {
  for (int k = 1; k < order; ++k)
    if (knots[k] != knots[0]) return false;
  return true;
}

bool clampedAtEnd(const spline::KnotVector& knots, int order) {
  const std::size_t n = knots.size();
  for (int k = 1; k < order; ++k)
    if (knots[n - 1 - k] != knots[n - 1]) return false;
  return true;
}

// The boundary curve of `s` where the other parameter is fixed at `fixed` (its domain begin
// or end): along u (v fixed) or along v (u fixed). At a clamped end it is the first or last
// control row, copied exactly; otherwise the rows blended by the basis at `fixed`.
NurbsCurve boundaryCurve(const NurbsSurface& s, bool alongU, bool atEnd) {
  const spline::KnotVector& fixedKnots = alongU ? s.knotsV : s.knotsU;
  const int fixedOrder = alongU ? s.orderV : s.orderU;
  const int fixedCount = alongU ? s.countV : s.countU;
  const int count = alongU ? s.countU : s.countV;
  auto pointAt = [&](int c, int r) { return alongU ? s.point(c, r) : s.point(r, c); };
  auto weightAt = [&](int c, int r) { return alongU ? s.weight(c, r) : s.weight(r, c); };

  NurbsCurve curve;
  curve.order = alongU ? s.orderU : s.orderV;
  curve.knots = alongU ? s.knotsU : s.knotsV;
  curve.points.resize(count);
  curve.weights.resize(count);
  const bool clamped =
      atEnd ? clampedAtEnd(fixedKnots, fixedOrder) : clampedAtBegin(fixedKnots, fixedOrder);
  if (clamped) {
    const int row = atEnd ? fixedCount - 1 : 0;
    for (int c = 0; c < count; ++c) {
      curve.points[c] = pointAt(c, row);
      curve.weights[c] = weightAt(c, row);
    }
    return curve;
  }
  const spline::ParamRange domain = spline::bsplineDomain(fixedKnots, fixedOrder);
  const double t = atEnd ? domain.end : domain.begin;
  const int span = spline::findSpan(fixedKnots, fixedOrder, t);
  double basis[spline::kMaxOrder];
  spline::basisFunctions(fixedKnots, span, fixedOrder, t, basis);
  for (int c = 0; c < count; ++c) {
    glm::dvec4 sum(0.0);
    for (int r = 0; r < fixedOrder; ++r) {
      const int row = span - fixedOrder + 1 + r;
      const double w = weightAt(c, row);
      sum += basis[r] * glm::dvec4(w * pointAt(c, row), w);
    }
    curve.points[c] = glm::dvec3(sum) / sum.w;
    curve.weights[c] = sum.w;
  }
  return curve;
}

// A boundary curve in canonical form: knots mapped onto [0, 1], and of the two directions
// the one whose (points, weights, knots) is lexicographically smaller. Two patches that share
// the curve get the same canonical curve, whichever way each runs along it.
struct CanonicalCurve {
  NurbsCurve curve;
  bool reversed = false;  // canonical s = 0 is the patch's end of the boundary
};

bool lexicographicallyLess(const NurbsCurve& a, const NurbsCurve& b) {
  for (std::size_t k = 0; k < a.points.size(); ++k)
    for (int c = 0; c < 3; ++c)
      if (a.points[k][c] != b.points[k][c]) return a.points[k][c] < b.points[k][c];
  if (a.weights != b.weights) return a.weights < b.weights;
  return a.knots < b.knots;
}

CanonicalCurve canonicalize(const NurbsCurve& raw) {
  const spline::ParamRange d = raw.domain();
  NurbsCurve forward = raw;
  NurbsCurve backward = raw;
  const std::size_t n = raw.knots.size();
  for (std::size_t k = 0; k < n; ++k) {
    forward.knots[k] = (raw.knots[k] - d.begin) / d.length();
    backward.knots[k] = (d.end - raw.knots[n - 1 - k]) / d.length();
  }
  // The domain maps exactly onto [0, 1]: (a - a) / L = 0 and L / L = 1 in floating point.
  std::reverse(backward.points.begin(), backward.points.end());
  std::reverse(backward.weights.begin(), backward.weights.end());
  if (lexicographicallyLess(backward, forward)) return {std::move(backward), true};
  return {std::move(forward), false};
}

// Breakpoints: the distinct knot values of the domain.
std::vector<double> breakpoints(const spline::KnotVector& knots, int order) {
  return spline::domainBreakpoints(knots, order);
}

// For each breakpoint: 1 where it is an interior knot line the patch is only C0 across.
std::vector<char> creases(const spline::KnotVector& knots, int order,
                          const std::vector<double>& breaks) {
  std::vector<char> crease(breaks.size(), 0);
  for (std::size_t k = 1; k + 1 < breaks.size(); ++k)
    crease[k] = spline::isCreaseKnot(knots, order, breaks[k]) ? 1 : 0;
  return crease;
}

// Segments per knot span for a fixed resolution: `total` shared out by span length, at least
// one each.
std::vector<int> shareResolution(int total, const std::vector<double>& breaks) {
  const double length = breaks.back() - breaks.front();
  std::vector<int> counts;
  for (std::size_t k = 0; k + 1 < breaks.size(); ++k)
    counts.push_back(
        std::max(1, int(std::lround(double(total) * (breaks[k + 1] - breaks[k]) / length))));
  return counts;
}

// The distance from `p` to the segment [a, b].
double distanceToSegment(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b) {
  const glm::dvec3 ab = b - a;
  const double length2 = glm::dot(ab, ab);
  const double f = length2 > 0.0 ? std::clamp(glm::dot(p - a, ab) / length2, 0.0, 1.0) : 0.0;
  return glm::length(p - (a + f * ab));
}

// A density sampled at kSideSamples + 1 equally spaced parameters of [a, b] (segments per
// unit parameter); `count` segments placed so that each holds the same share of its
// integral (equidistribution), returned as the parameters inside (a, b), ascending. Two
// percent of the mean density is added everywhere, so that no segment spans a whole region
// that happens to sample as flat; a density that is zero throughout gives equal segments.
std::vector<double> equidistribute(std::span<const double> density, double a, double b, int count) {
  const int samples = int(density.size()) - 1;
  std::vector<double> cumulative(density.size(), 0.0);
  double mean = 0.0;
  for (double d : density) mean += d / double(density.size());
  const double floor = 0.02 * mean;
  for (int k = 0; k < samples; ++k)
    cumulative[k + 1] = cumulative[k] + 0.5 * (density[k] + density[k + 1]) + 2.0 * floor;
  std::vector<double> inside;
  const double total = cumulative.back();
  for (int i = 1; i < count; ++i) {
    const double f = double(i) / count;
    if (!(total > 0.0) || !std::isfinite(total)) {
      inside.push_back(a + (b - a) * f);
      continue;
    }
    const double target = f * total;
    int k =
        int(std::upper_bound(cumulative.begin(), cumulative.end(), target) - cumulative.begin()) -
        1;
    k = std::clamp(k, 0, samples - 1);
    const double width = cumulative[k + 1] - cumulative[k];
    const double local = width > 0.0 ? (target - cumulative[k]) / width : 0.0;
    inside.push_back(a + (b - a) * ((k + std::clamp(local, 0.0, 1.0)) / samples));
  }
  return inside;
}

// The geometric segment density of `curve` over [a, b] for chords within `tolerance`: from
// the sampled second differences, their part across the curve's direction only (a chord
// of parameter length h deviates by about h^2 |C''_perp| / 8; the part along the curve is
// the parameterization's uneven speed, which moves points along the curve, not off it),
// times kSafety.
template <class Curve>
std::vector<double> chordDensity(const Curve& curve, double a, double b, double tolerance) {
  const double h = (b - a) / kSideSamples;
  glm::dvec3 p[kSideSamples + 1];
  for (int k = 0; k <= kSideSamples; ++k) p[k] = curve(a + (b - a) * k / kSideSamples);
  std::vector<double> density(kSideSamples + 1, 0.0);
  for (int k = 1; k < kSideSamples; ++k) {
    const glm::dvec3 second = p[k + 1] - 2.0 * p[k] + p[k - 1];
    const glm::dvec3 chord = p[k + 1] - p[k - 1];
    const double length2 = glm::dot(chord, chord);
    const glm::dvec3 across =
        length2 > 0.0 ? second - (glm::dot(second, chord) / length2) * chord : second;
    density[k] = std::sqrt(kSafety * glm::length(across) / (h * h) / (8.0 * tolerance));
  }
  density[0] = density[1];
  density[kSideSamples] = density[kSideSamples - 1];
  return density;
}

double integral(std::span<const double> density, double a, double b) {
  double sum = 0.0;
  for (std::size_t k = 0; k + 1 < density.size(); ++k) sum += 0.5 * (density[k] + density[k + 1]);
  return sum * (b - a) / double(density.size() - 1);
}

// Splits [a, b] of `curve` into segments whose chords stay within `tolerance` of the curve,
// placed where its curvature needs them (or into `fixedCount` equal segments); returns the
// parameters inside (a, b), ascending. Each chord is checked at the curve points a quarter,
// half and three quarters along its parameter interval: their distance to the chord.
//
// `demand` takes the largest segment count checked against `cap` (see PatchTessellator::
// demand()).
template <class Curve>
std::vector<double> splitSpan(const Curve& curve, double a, double b, double tolerance,
                              double noise, int fixedCount, std::size_t cap, double& demand,
                              const std::string& name) {
  auto uniform = [&](int n) {
    std::vector<double> t;
    for (int k = 1; k < n; ++k) t.push_back(a + (b - a) * (double(k) / n));
    return t;
  };
  if (fixedCount > 0) return uniform(fixedCount);

  const std::vector<double> density = chordDensity(curve, a, b, tolerance);
  double estimate = std::ceil(integral(density, a, b));
  for (int attempt = 0;; ++attempt) {
    demand = std::max(demand, std::isnan(estimate) ? HUGE_VAL : estimate);
    if (!(estimate <= double(cap)))
      throw Error(SourceLoc{name, 0, 0},
                  "tessellating to the tolerance " + text(tolerance / kSideShare) +
                      " needs more than the limit of " + std::to_string(cap) +
                      " triangles; raise the tolerance");
    const int n = std::max(1, int(estimate));
    const std::vector<double> inside = equidistribute(density, a, b, n);
    double worst = 0.0;
    double t0 = a;
    glm::dvec3 start = curve(a);
    for (int k = 0; k < n; ++k) {
      const double t1 = k + 1 == n ? b : inside[k];
      const glm::dvec3 end = curve(t1);
      for (double f : {0.25, 0.5, 0.75})
        worst = std::max(worst, distanceToSegment(curve(t0 + f * (t1 - t0)), start, end));
      start = end;
      t0 = t1;
    }
    if (worst <= std::max(tolerance, noise) || attempt == kMaxRefinements) return inside;
    estimate = std::ceil(n * std::clamp(1.1 * std::sqrt(worst / tolerance), 1.25, 4.0));
  }
}

// The vertices along one cell side, ascending in the side's parameter, corners included.
struct Side {
  std::vector<unsigned> vertices;
  bool collapsed = false;  // all vertices at one point (a pole)
  int segments() const { return int(vertices.size()) - 1; }
};

// Which side of a cell a strip joins: where the strip's outer vertices lie in (u, v).
enum class SideKind { kBottom, kTop, kLeft, kRight };

class PatchTessellator {
 public:
  PatchTessellator(const NurbsSurface& surface, const TessellationOptions& options,
                   std::size_t budget, const std::string& name)
      : s_(surface), options_(options), budget_(budget), name_(name) {}

  // The mesh of the patch; `boundary` receives the indices of the vertices on the patch
  // boundary (those that welding must consider). The mesh depends on the surface and the
  // options alone: the budget only decides whether it throws (see demand()).
  TriangleMesh run(double& maxDeviation, std::vector<unsigned>& boundary) {
    setUp();
    buildCorners();
    buildSides();
    for (int j = 0; j + 1 < int(vBreaks_.size()); ++j)
      for (int i = 0; i + 1 < int(uBreaks_.size()); ++i) buildCell(i, j);
    maxDeviation = maxDeviation_;
    const double u0 = uBreaks_.front(), u1 = uBreaks_.back();
    const double v0 = vBreaks_.front(), v1 = vBreaks_.back();
    for (unsigned i = 0; i < params_.size(); ++i) {
      const glm::dvec2 p = params_[i];
      if (p.x == u0 || p.x == u1 || p.y == v0 || p.y == v1) boundary.push_back(i);
    }
    return toMesh();
  }

  // The largest number run() compared with the budget (NaN counted as infinite). A run that
  // did not throw for budget B would not have thrown for any budget >= demand() either, and
  // gives the same mesh; a run with a budget below demand() throws at the first check that
  // exceeds it. So patches can be tessellated in parallel with the whole budget each, and
  // a patch whose demand exceeds what the patches before it left is run again with that
  // budget for the very error the serial loop gave.
  double demand() const { return demand_; }

 private:
  void noteDemand(double need) { demand_ = std::max(demand_, std::isnan(need) ? HUGE_VAL : need); }

  // Vertex table -------------------------------------------------------------------------

  unsigned addVertex(const glm::dvec2& param, const glm::dvec3& position) {
    const spline::SurfaceSample sample = spline::evaluateWithNormal(s_, param.x, param.y);
    positions_.push_back(position);
    normals_.push_back(sample.normal);
    params_.push_back(param);
    return unsigned(positions_.size() - 1);
  }

  unsigned addSurfaceVertex(const glm::dvec2& param) {
    const spline::SurfaceSample sample = spline::evaluateWithNormal(s_, param.x, param.y);
    positions_.push_back(sample.position);
    normals_.push_back(sample.normal);
    params_.push_back(param);
    return unsigned(positions_.size() - 1);
  }

  // Set-up -------------------------------------------------------------------------------

  void setUp() {
    if (auto problem = spline::surfaceProblem(s_))
      throw Error(SourceLoc{name_, 0, 0}, "the surface is not valid: " + *problem);
    if (s_.orderU < 2 || s_.orderV < 2)
      throw Error(SourceLoc{name_, 0, 0},
                  "a surface of order 1 is not continuous and cannot be tessellated; orders "
                  "must be at least 2");
    uBreaks_ = breakpoints(s_.knotsU, s_.orderU);
    vBreaks_ = breakpoints(s_.knotsV, s_.orderV);
    uCrease_ = creases(s_.knotsU, s_.orderU, uBreaks_);
    vCrease_ = creases(s_.knotsV, s_.orderV, vBreaks_);
    const double scale = controlScale(s_);
    noise_ = 1e-13 * scale;
    fixed_ = options_.resolution > 0;
    if (!fixed_ && options_.tolerance < 1e-12 * scale)
      throw Error(SourceLoc{name_, 0, 0},
                  "the tolerance " + text(options_.tolerance) +
                      " is below what double precision resolves on a surface of size " +
                      text(scale) + "; the tolerance must be at least " + text(1e-12 * scale));
    if (fixed_) {
      uCounts_ = shareResolution(options_.resolution, uBreaks_);
      vCounts_ = shareResolution(options_.resolution, vBreaks_);
      double nu = 0.0, nv = 0.0;
      for (int n : uCounts_) nu += n;
      for (int n : vCounts_) nv += n;
      noteDemand(2.0 * nu * nv);
      if (2.0 * nu * nv > double(budget_))
        throw Error(SourceLoc{name_, 0, 0},
                    "the resolution " + std::to_string(options_.resolution) + " gives " +
                        text(2.0 * nu * nv) + " triangles, more than the limit of " +
                        std::to_string(budget_) + "; lower the resolution");
    }
  }

  // The grid of knot-line crossings. Corners of the patch come from its control points where
  // the knots are clamped (so every patch meeting there agrees exactly); points on the
  // boundary between corners come from the canonical boundary curves (buildSides).
  void buildCorners() {
    const int nu = int(uBreaks_.size());
    const int nv = int(vBreaks_.size());
    corners_.assign(std::size_t(nu) * nv, 0);
    for (int j = 0; j < nv; ++j)
      for (int i = 0; i < nu; ++i) {
        const bool boundaryU = i == 0 || i == nu - 1;
        const bool boundaryV = j == 0 || j == nv - 1;
        if (boundaryU || boundaryV) continue;  // set from the boundary curves
        corner(i, j) = addSurfaceVertex(glm::dvec2(uBreaks_[i], vBreaks_[j]));
      }
    // The four patch corners.
    const bool uBegin = clampedAtBegin(s_.knotsU, s_.orderU);
    const bool uEnd = clampedAtEnd(s_.knotsU, s_.orderU);
    const bool vBegin = clampedAtBegin(s_.knotsV, s_.orderV);
    const bool vEnd = clampedAtEnd(s_.knotsV, s_.orderV);
    for (int ci : {0, nu - 1})
      for (int cj : {0, nv - 1}) {
        const glm::dvec2 param(uBreaks_[ci], vBreaks_[cj]);
        const bool clamped = (ci == 0 ? uBegin : uEnd) && (cj == 0 ? vBegin : vEnd);
        if (clamped)
          corner(ci, cj) =
              addVertex(param, s_.point(ci == 0 ? 0 : s_.countU - 1, cj == 0 ? 0 : s_.countV - 1));
        else
          corner(ci, cj) = addSurfaceVertex(param);
      }
  }

  unsigned& corner(int i, int j) { return corners_[std::size_t(j) * uBreaks_.size() + i]; }

  // All cell sides: on the four boundary curves and along the inner knot lines.
  void buildSides() {
    const int nu = int(uBreaks_.size());
    const int nv = int(vBreaks_.size());
    hSides_.assign(std::size_t(nv) * (nu - 1), Side{});
    vSides_.assign(std::size_t(nu) * (nv - 1), Side{});
    buildBoundary(true, false);   // v = v0
    buildBoundary(true, true);    // v = v1
    buildBoundary(false, false);  // u = u0
    buildBoundary(false, true);   // u = u1
    const double tolerance = kSideShare * options_.tolerance;
    // Inner knot lines v = const, one side per u span.
    for (int j = 1; j + 1 < nv; ++j)
      for (int i = 0; i + 1 < nu; ++i) {
        const double v = vBreaks_[j];
        auto curve = [&](double u) { return spline::evaluate(s_, u, v); };
        const std::vector<double> inside =
            splitSpan(curve, uBreaks_[i], uBreaks_[i + 1], tolerance, noise_,
                      fixed_ ? uCounts_[i] : 0, budget_, demand_, name_);
        Side& side = hSide(i, j);
        side.vertices.push_back(corner(i, j));
        for (double u : inside) side.vertices.push_back(addSurfaceVertex(glm::dvec2(u, v)));
        side.vertices.push_back(corner(i + 1, j));
      }
    // Inner knot lines u = const, one side per v span.
    for (int i = 1; i + 1 < nu; ++i)
      for (int j = 0; j + 1 < nv; ++j) {
        const double u = uBreaks_[i];
        auto curve = [&](double v) { return spline::evaluate(s_, u, v); };
        const std::vector<double> inside =
            splitSpan(curve, vBreaks_[j], vBreaks_[j + 1], tolerance, noise_,
                      fixed_ ? vCounts_[j] : 0, budget_, demand_, name_);
        Side& side = vSide(i, j);
        side.vertices.push_back(corner(i, j));
        for (double v : inside) side.vertices.push_back(addSurfaceVertex(glm::dvec2(u, v)));
        side.vertices.push_back(corner(i, j + 1));
      }
    for (std::vector<Side>* sides : {&hSides_, &vSides_})
      for (Side& side : *sides) {
        side.collapsed = true;
        const glm::dvec3& first = positions_[side.vertices.front()];
        for (unsigned v : side.vertices)
          side.collapsed = side.collapsed && glm::length(positions_[v] - first) <= noise_;
      }
  }

  Side& hSide(int i, int j) { return hSides_[std::size_t(j) * (uBreaks_.size() - 1) + i]; }
  Side& vSide(int i, int j) { return vSides_[std::size_t(i) * (vBreaks_.size() - 1) + j]; }

  // One boundary curve, split from its canonical form alone.
  void buildBoundary(bool alongU, bool atEnd) {
    const CanonicalCurve canonical = canonicalize(boundaryCurve(s_, alongU, atEnd));
    const NurbsCurve& curve = canonical.curve;
    const std::vector<double>& patchBreaks = alongU ? uBreaks_ : vBreaks_;
    const std::vector<double> breaks = breakpoints(curve.knots, curve.order);
    if (breaks.size() != patchBreaks.size())
      throw Error(SourceLoc{name_, 0, 0},
                  "the knots of the surface are too close together to tessellate; distinct "
                  "knots must differ by more than rounding");
    const int spans = int(breaks.size()) - 1;
    const std::vector<int> counts =
        fixed_ ? shareResolution(options_.resolution, breaks) : std::vector<int>(spans, 0);
    const double fixedValue = alongU ? (atEnd ? vBreaks_.back() : vBreaks_.front())
                                     : (atEnd ? uBreaks_.back() : uBreaks_.front());
    const int fixedIndex = atEnd ? int((alongU ? vBreaks_ : uBreaks_).size()) - 1 : 0;
    const double a = patchBreaks.front();
    const double b = patchBreaks.back();
    auto evaluateCurve = [&](double t) { return spline::evaluate(curve, t); };

    // Points on the boundary at inner knots (the ends are the patch corners).
    std::vector<unsigned> breakVertex(breaks.size());
    for (int k = 0; k <= spans; ++k) {
      const int patchIndex = canonical.reversed ? spans - k : k;
      if (k == 0 || k == spans) {
        breakVertex[k] = alongU ? corner(patchIndex, fixedIndex) : corner(fixedIndex, patchIndex);
        continue;
      }
      const double t = patchBreaks[patchIndex];
      const glm::dvec2 param = alongU ? glm::dvec2(t, fixedValue) : glm::dvec2(fixedValue, t);
      breakVertex[k] = addVertex(param, evaluateCurve(breaks[k]));
      (alongU ? corner(patchIndex, fixedIndex) : corner(fixedIndex, patchIndex)) = breakVertex[k];
    }
    for (int k = 0; k < spans; ++k) {
      const std::vector<double> inside =
          splitSpan(evaluateCurve, breaks[k], breaks[k + 1], kSideShare * options_.tolerance,
                    noise_, counts[k], budget_, demand_, name_);
      std::vector<unsigned> vertices{breakVertex[k]};
      for (double sParam : inside) {
        const double t = canonical.reversed ? b - sParam * (b - a) : a + sParam * (b - a);
        const glm::dvec2 param = alongU ? glm::dvec2(t, fixedValue) : glm::dvec2(fixedValue, t);
        vertices.push_back(addVertex(param, evaluateCurve(sParam)));
      }
      vertices.push_back(breakVertex[k + 1]);
      const int patchSpan = canonical.reversed ? spans - 1 - k : k;
      if (canonical.reversed) std::reverse(vertices.begin(), vertices.end());
      Side& side = alongU ? hSide(patchSpan, fixedIndex) : vSide(fixedIndex, patchSpan);
      side.vertices = std::move(vertices);
    }
  }

  // Cells ---------------------------------------------------------------------------------

  // Segment densities over a cell (segments per unit parameter), sampled on a
  // (kCellSamples + 1)^2 grid, [i][j] at u index i and v index j. A triangle edge e = (du, dv)
  // in the parameters deviates from the surface by about |II(e, e)| / 8 (II the second
  // fundamental form: the normal parts of the second derivatives L, M, N), at most
  // ((|L| + |M|) du^2 + (|N| + |M|) dv^2) / 8; each term gets half the cell's share of the
  // tolerance. Only the parts along the normal count: the tangential parts of the second
  // derivatives are the parameterization's uneven speed (a rational patch's), which slides
  // points along the surface, not off it.
  struct CellDensity {
    double u[kCellSamples + 1][kCellSamples + 1];
    double v[kCellSamples + 1][kCellSamples + 1];
  };

  CellDensity cellDensity(double ua, double ub, double va, double vb) const {
    constexpr int n = kCellSamples;
    glm::dvec3 p[n + 1][n + 1];
    glm::dvec3 normal[n + 1][n + 1];
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j <= n; ++j) {
        const spline::SurfaceSample sample =
            spline::evaluateWithNormal(s_, ua + (ub - ua) * i / n, va + (vb - va) * j / n);
        p[i][j] = sample.position;
        normal[i][j] = sample.normal;
      }
    const double hu = (ub - ua) / n;
    const double hv = (vb - va) / n;
    const double share = 4.0 * kInteriorShare * options_.tolerance;  // 8 x half the share
    CellDensity d;
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j <= n; ++j) {
        const glm::dvec3& m = normal[i][j];
        const int ic = std::clamp(i, 1, n - 1), jc = std::clamp(j, 1, n - 1);
        const int i0 = std::min(i, n - 1), j0 = std::min(j, n - 1);
        const double l =
            std::abs(glm::dot(m, p[ic + 1][j] - 2.0 * p[ic][j] + p[ic - 1][j])) / (hu * hu);
        const double nn =
            std::abs(glm::dot(m, p[i][jc + 1] - 2.0 * p[i][jc] + p[i][jc - 1])) / (hv * hv);
        const double twist =
            std::abs(glm::dot(m, p[i0 + 1][j0 + 1] - p[i0 + 1][j0] - p[i0][j0 + 1] + p[i0][j0])) /
            (hu * hv);
        d.u[i][j] = std::sqrt(kSafety * (l + twist) / share);
        d.v[i][j] = std::sqrt(kSafety * (nn + twist) / share);
      }
    return d;
  }

  // How a cell's interior is laid out: inner rows at `across` parameters, each split along
  // the other parameter where the surface needs it (`along`, the parameters inside the cell),
  // so a row that needs few triangles (near a pole, on a flatter stretch) gets few. Rows run
  // along u (v constant) or along v, whichever the densities say needs fewer triangles.
  struct CellPlan {
    bool alongU = true;
    std::vector<double> across;
    std::vector<std::vector<double>> along;
    int widest = 0;  // the most segments of any row
    // What the densities ask for before the layout's minimum of 2 rows of 2 segments: the
    // number of row spacings and the most segments of a row.
    int neededRows = 1;
    int neededWidest = 1;
  };

  CellPlan planCell(double ua, double ub, double va, double vb, const CellDensity& d,
                    double scale) const {
    constexpr int n = kCellSamples;
    // density(alongU, i, k): the density along the rows at along-sample i, across-sample k;
    // acrossDensity: across the rows.
    auto alongDensity = [&](bool alongU, int i, int k) { return alongU ? d.u[i][k] : d.v[k][i]; };
    auto acrossDensity = [&](bool alongU, int i, int k) { return alongU ? d.v[i][k] : d.u[k][i]; };
    auto cost = [&](bool alongU) {
      const double alongLength = alongU ? ub - ua : vb - va;
      double total = 0.0;
      for (int k = 0; k <= n; ++k) {
        double rows = 0.0, segments = 0.0;
        for (int i = 0; i <= n; ++i) {
          rows = std::max(rows, acrossDensity(alongU, i, k));
          segments += (i == 0 || i == n ? 0.5 : 1.0) * alongDensity(alongU, i, k);
        }
        total += (k == 0 || k == n ? 0.5 : 1.0) * rows * segments * alongLength / n;
      }
      return total;
    };
    CellPlan plan;
    plan.alongU = !(cost(false) < cost(true));
    const bool alongU = plan.alongU;
    const double a0 = alongU ? ua : va, a1 = alongU ? ub : vb;
    const double c0 = alongU ? va : ua, c1 = alongU ? vb : ub;
    std::vector<double> across(n + 1);
    for (int k = 0; k <= n; ++k) {
      across[k] = 0.0;
      for (int i = 0; i <= n; ++i) across[k] = std::max(across[k], acrossDensity(alongU, i, k));
    }
    const double rowsNeeded = std::ceil(scale * integral(across, c0, c1));
    plan.neededRows = int(std::clamp(rowsNeeded, 1.0, 1e9));
    const int rows = int(std::max(2.0, rowsNeeded));
    plan.across = equidistribute(across, c0, c1, rows);
    std::vector<double> along(n + 1);
    for (double c : plan.across) {
      const int k = std::clamp(int((c - c0) / (c1 - c0) * n), 0, n - 1);
      for (int i = 0; i <= n; ++i)
        along[i] = std::max(alongDensity(alongU, i, k), alongDensity(alongU, i, k + 1));
      const double segmentsNeeded = std::ceil(scale * integral(along, a0, a1));
      plan.neededWidest = std::max(plan.neededWidest, int(std::clamp(segmentsNeeded, 1.0, 1e9)));
      const int segments = int(std::max(2.0, segmentsNeeded));
      plan.widest = std::max(plan.widest, segments);
      plan.along.push_back(equidistribute(along, a0, a1, segments));
    }
    return plan;
  }

  void buildCell(int i, int j) {
    const double ua = uBreaks_[i], ub = uBreaks_[i + 1];
    const double va = vBreaks_[j], vb = vBreaks_[j + 1];
    const Side& bottom = hSide(i, j);
    const Side& top = hSide(i, j + 1);
    const Side& left = vSide(i, j);
    const Side& right = vSide(i + 1, j);
    const std::size_t vertexMark = positions_.size();
    const std::size_t triangleMark = triangles_.size();
    auto checkBudget = [&](double need) {
      noteDemand(need);
      if (!(need <= double(budget_)))
        throw Error(SourceLoc{name_, 0, 0},
                    fixed_ ? "the resolution " + std::to_string(options_.resolution) +
                                 " needs more than the limit of " + std::to_string(budget_) +
                                 " triangles; lower the resolution"
                           : "tessellating to the tolerance " + text(options_.tolerance) +
                                 " needs more than the limit of " + std::to_string(budget_) +
                                 " triangles; raise the tolerance");
    };
    if (fixed_) {
      const int nu = uCounts_[i];
      const int nv = vCounts_[j];
      checkBudget(2.0 * (nu + 1) * (nv + 1) + double(triangles_.size()));
      if (nu == bottom.segments() && nu == top.segments() && nv == left.segments() &&
          nv == right.segments())
        plainGrid(ua, ub, va, vb, nu, nv, bottom, top, left, right);
      else
        stitchedGrid(ua, ub, va, vb, std::max(nu, 2), std::max(nv, 2), bottom, top, left, right);
      // Only the largest deviation counts: a triangle is measured exactly only where it could
      // raise it (see distanceToSurface's `enough`), so the figure is the exact one.
      double worst = 0.0;
      for (std::size_t t = triangleMark; t < triangles_.size(); ++t)
        worst = std::max(worst, deviation(triangles_[t], std::max(maxDeviation_, worst)));
      maxDeviation_ = std::max(maxDeviation_, worst);
      splitCreaseVertices(i, j, triangleMark);
      return;
    }

    const CellDensity density = cellDensity(ua, ub, va, vb);
    // Where both pairs of opposite sides agree and the plan is not finer, the cell is a plain
    // grid through the side vertices.
    bool plainAllowed = bottom.segments() == top.segments() && left.segments() == right.segments();
    double scale = 1.0;
    double bestExcess = HUGE_VAL;
    int bestAttempt = 0;
    const double accept = std::max(options_.tolerance, noise_);
    for (int attempt = 0;; ++attempt) {
      const CellPlan plan = planCell(ua, ub, va, vb, density, scale);
      checkBudget(2.0 * (double(plan.across.size()) + 2.0) * (plan.widest + 1) +
                  double(triangles_.size()));
      const int alongSides = plan.alongU ? bottom.segments() : left.segments();
      const int acrossSides = plan.alongU ? left.segments() : bottom.segments();
      const bool plain =
          plainAllowed && plan.neededWidest <= alongSides && plan.neededRows <= acrossSides;
      if (plain)
        plainGrid(ua, ub, va, vb, bottom.segments(), left.segments(), bottom, top, left, right);
      else
        rowsCell(plan, bottom, top, left, right);

      // Measured exactly only where a triangle could change the outcome: exceed the
      // tolerance (then its exact deviation sizes the next layout) or raise the largest
      // deviation so far. Below min(largest, tolerance) a triangle's search stops as soon as
      // it is there (distanceToSurface's `enough`), which changes neither the decision nor
      // maxDeviation: both are those of the exact measure, bit for bit.
      double worst = 0.0;
      for (std::size_t t = triangleMark; t < triangles_.size(); ++t)
        worst = std::max(
            worst, deviation(triangles_[t], std::min(std::max(maxDeviation_, worst), accept)));
      // Done when within the tolerance; given up when refining stopped helping (two finer
      // layouts in a row that did not bring the best excess over the tolerance down by 5%: a
      // deviation that is not interpolation error) or after kMaxRefinements. A finer layout
      // can come out a little worse than the one before (its rows and strips are placed
      // anew), so one such step is not the end.
      const double excess = worst - options_.tolerance;
      if (!plain && excess < 0.95 * bestExcess) {
        bestExcess = excess;
        bestAttempt = attempt;
      }
      if (worst <= accept || attempt == kMaxRefinements || (!plain && attempt - bestAttempt >= 2)) {
        maxDeviation_ = std::max(maxDeviation_, worst);
        splitCreaseVertices(i, j, triangleMark);
        return;
      }
      if (!plain)
        scale *=
            std::clamp(1.05 * std::sqrt(worst / (kInteriorShare * options_.tolerance)), 1.25, 4.0);
      plainAllowed = false;
      // Too coarse: throw this cell's interior away and try a finer layout.
      positions_.resize(vertexMark);
      normals_.resize(vertexMark);
      params_.resize(vertexMark);
      triangles_.resize(triangleMark);
    }
  }

  // Creases. The vertices a cell shares with the cell before it in u (or v) were made with the
  // partials of the span before their knot line (findSpan's convention). Where that line is a
  // crease (isCreaseKnot: the patch is only C0 there) the normal on this cell's side differs:
  // the cell's triangles take a copy of such a vertex, at the same position and parameters,
  // with the normal from the span after the line (KnotSide::after), shared by every cell on
  // that side; where the two normals agree (a crease knot on a smooth surface, such as the
  // double knots of a rational circle) the vertex stays one.
  void splitCreaseVertices(int i, int j, std::size_t triangleMark) {
    const bool creaseU = uCrease_[i] != 0, creaseV = vCrease_[j] != 0;
    if (!creaseU && !creaseV) return;
    const double ua = uBreaks_[i], va = vBreaks_[j];
    for (std::size_t t = triangleMark; t < triangles_.size(); ++t)
      for (int c = 0; c < 3; ++c) {
        unsigned& vertex = triangles_[t][c];
        const bool afterU = creaseU && params_[vertex].x == ua;
        const bool afterV = creaseV && params_[vertex].y == va;
        if (afterU || afterV) vertex = creaseCopy(vertex, afterU, afterV);
      }
  }

  unsigned creaseCopy(unsigned vertex, bool afterU, bool afterV) {
    const std::uint64_t key = std::uint64_t(vertex) << 2 | (afterU ? 1u : 0u) | (afterV ? 2u : 0u);
    const auto [entry, added] = creaseCopies_.try_emplace(key, vertex);
    if (!added) return entry->second;
    using spline::KnotSide;
    const glm::dvec2 p = params_[vertex];
    const glm::dvec3 normal =
        spline::evaluateWithNormal(s_, p.x, p.y, afterU ? KnotSide::after : KnotSide::before,
                                   afterV ? KnotSide::after : KnotSide::before)
            .normal;
    if (glm::length(normal - normals_[vertex]) > kCreaseNormalGap) {
      positions_.push_back(positions_[vertex]);
      normals_.push_back(normal);
      params_.push_back(p);
      entry->second = unsigned(positions_.size() - 1);
    }
    return entry->second;
  }

  // A cell laid out by `plan`: the inner rows, joined to each other and, by strips, to the
  // cell's sides. Neighbouring rows of equal length are joined quad by quad, others by a strip.
  void rowsCell(const CellPlan& plan, const Side& bottom, const Side& top, const Side& left,
                const Side& right) {
    const bool alongU = plan.alongU;
    std::vector<std::vector<unsigned>> rows(plan.across.size());
    for (std::size_t r = 0; r < rows.size(); ++r)
      for (double a : plan.along[r])
        rows[r].push_back(addSurfaceVertex(alongU ? glm::dvec2(a, plan.across[r])
                                                  : glm::dvec2(plan.across[r], a)));
    for (std::size_t r = 0; r + 1 < rows.size(); ++r) {
      const std::vector<unsigned>& low = rows[r];
      const std::vector<unsigned>& high = rows[r + 1];
      if (low.size() == high.size()) {
        for (std::size_t k = 0; k + 1 < low.size(); ++k)
          if (alongU)
            addQuad(low[k], low[k + 1], high[k + 1], high[k]);
          else
            addQuad(low[k], high[k], high[k + 1], low[k + 1]);
      } else {
        Side row;
        row.vertices = low;
        stitch(row, high, alongU ? SideKind::kBottom : SideKind::kLeft, 0.0);
      }
    }
    std::vector<unsigned> firsts, lasts;
    for (const std::vector<unsigned>& row : rows) {
      firsts.push_back(row.front());
      lasts.push_back(row.back());
    }
    const double ua = params_[bottom.vertices.front()].x;
    const double ub = params_[bottom.vertices.back()].x;
    const double va = params_[left.vertices.front()].y;
    const double vb = params_[left.vertices.back()].y;
    if (alongU) {
      stitch(bottom, rows.front(), SideKind::kBottom, va);
      stitch(top, rows.back(), SideKind::kTop, vb);
      stitch(left, firsts, SideKind::kLeft, ua);
      stitch(right, lasts, SideKind::kRight, ub);
    } else {
      stitch(bottom, firsts, SideKind::kBottom, va);
      stitch(top, lasts, SideKind::kTop, vb);
      stitch(left, rows.front(), SideKind::kLeft, ua);
      stitch(right, rows.back(), SideKind::kRight, ub);
    }
  }

  // Counter-clockwise in (u, v), so du x dv is the normal's side; of the two diagonals of a
  // quad the shorter one.
  void addQuad(unsigned v00, unsigned v10, unsigned v11, unsigned v01) {
    const double d0 = glm::length(positions_[v11] - positions_[v00]);
    const double d1 = glm::length(positions_[v01] - positions_[v10]);
    if (d0 <= d1) {
      triangles_.push_back(glm::uvec3(v00, v10, v11));
      triangles_.push_back(glm::uvec3(v00, v11, v01));
    } else {
      triangles_.push_back(glm::uvec3(v00, v10, v01));
      triangles_.push_back(glm::uvec3(v10, v11, v01));
    }
  }

  // A cell whose grid has exactly the side vertices on its boundary.
  void plainGrid(double ua, double ub, double va, double vb, int nu, int nv, const Side& bottom,
                 const Side& top, const Side& left, const Side& right) {
    std::vector<unsigned> grid(std::size_t(nu + 1) * (nv + 1));
    auto at = [&](int i, int j) -> unsigned& { return grid[std::size_t(j) * (nu + 1) + i]; };
    for (int i = 0; i <= nu; ++i) {
      at(i, 0) = bottom.vertices[i];
      at(i, nv) = top.vertices[i];
    }
    for (int j = 0; j <= nv; ++j) {
      at(0, j) = left.vertices[j];
      at(nu, j) = right.vertices[j];
    }
    // Inside, each grid line runs between the matching vertices of opposite sides (their
    // parameters blended; the same where the sides are split alike, as fixed grids are).
    auto blend = [](double a, double b, double f) { return a == b ? a : a + (b - a) * f; };
    for (int j = 1; j < nv; ++j)
      for (int i = 1; i < nu; ++i) {
        const double fu = double(i) / nu, fv = double(j) / nv;
        const double u = fixed_
                             ? ua + (ub - ua) * fu
                             : blend(params_[bottom.vertices[i]].x, params_[top.vertices[i]].x, fv);
        const double v = fixed_
                             ? va + (vb - va) * fv
                             : blend(params_[left.vertices[j]].y, params_[right.vertices[j]].y, fu);
        at(i, j) = addSurfaceVertex(glm::dvec2(u, v));
      }
    for (int j = 0; j < nv; ++j)
      for (int i = 0; i < nu; ++i) addQuad(at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
  }

  // A cell with an inner grid of (nu - 1) x (nv - 1) vertices, joined to the sides by strips.
  void stitchedGrid(double ua, double ub, double va, double vb, int nu, int nv, const Side& bottom,
                    const Side& top, const Side& left, const Side& right) {
    const int cu = nu - 1;  // inner vertices along u
    const int cv = nv - 1;
    std::vector<unsigned> inner(std::size_t(cu) * cv);
    auto at = [&](int i, int j) -> unsigned& { return inner[std::size_t(j) * cu + i]; };
    for (int j = 0; j < cv; ++j)
      for (int i = 0; i < cu; ++i)
        at(i, j) = addSurfaceVertex(glm::dvec2(ua + (ub - ua) * (double(i + 1) / nu),
                                               va + (vb - va) * (double(j + 1) / nv)));
    for (int j = 0; j + 1 < cv; ++j)
      for (int i = 0; i + 1 < cu; ++i)
        addQuad(at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));

    std::vector<unsigned> row;
    auto innerRow = [&](int j) {
      row.clear();
      for (int i = 0; i < cu; ++i) row.push_back(at(i, j));
      return row;
    };
    auto innerColumn = [&](int i) {
      row.clear();
      for (int j = 0; j < cv; ++j) row.push_back(at(i, j));
      return row;
    };
    stitch(bottom, innerRow(0), SideKind::kBottom, va);
    stitch(top, innerRow(cv - 1), SideKind::kTop, vb);
    stitch(left, innerColumn(0), SideKind::kLeft, ua);
    stitch(right, innerColumn(cu - 1), SideKind::kRight, ub);
  }

  // Triangulates the strip between an outer (side) and an inner vertex sequence, both
  // ascending along the strip, using every vertex of both; each step closes the diagonal
  // shorter in the parameters. Top and left strips wind the other way (the inside lies the other
  // way). A collapsed side (a pole) becomes a fan whose every triangle has its own copy of the
  // pole, placed in (u, v) under the middle of the triangle's inner edge: at a pole every u (or v)
  // is the same point, and this choice keeps the triangle's parameters, hence its measured
  // deviation and its texture coordinates, close to the surface it stands for.
  void stitch(const Side& side, const std::vector<unsigned>& inner, SideKind kind, double fixed) {
    const std::vector<unsigned>& outer = side.vertices;
    const bool flip = kind == SideKind::kTop || kind == SideKind::kLeft;
    auto emit = [&](unsigned a, unsigned b, unsigned c) {
      triangles_.push_back(flip ? glm::uvec3(a, c, b) : glm::uvec3(a, b, c));
    };
    if (side.collapsed) {
      const glm::dvec3 pole = positions_[outer.front()];
      for (std::size_t j = 0; j + 1 < inner.size(); ++j) {
        const glm::dvec2 mid = 0.5 * (params_[inner[j]] + params_[inner[j + 1]]);
        const bool alongU = kind == SideKind::kBottom || kind == SideKind::kTop;
        const unsigned apex =
            addVertex(alongU ? glm::dvec2(mid.x, fixed) : glm::dvec2(fixed, mid.y), pole);
        emit(apex, inner[j + 1], inner[j]);
      }
      // The triangles with two corners on the side would have no area: there are none.
      return;
    }
    // The parameter along the strip: both diagonals cross it alike, so the shorter diagonal
    // in (u, v) is the one that keeps the triangles local in the parameters, whatever the
    // stretch of the surface.
    const bool alongU = kind == SideKind::kBottom || kind == SideKind::kTop;
    auto along = [&](unsigned vertex) { return alongU ? params_[vertex].x : params_[vertex].y; };
    std::size_t i = 0, j = 0;
    const std::size_t lastOuter = outer.size() - 1;
    const std::size_t lastInner = inner.size() - 1;
    while (i < lastOuter || j < lastInner) {
      bool advanceOuter;
      if (i == lastOuter)
        advanceOuter = false;
      else if (j == lastInner)
        advanceOuter = true;
      else
        advanceOuter = std::abs(along(outer[i + 1]) - along(inner[j])) <=
                       std::abs(along(outer[i]) - along(inner[j + 1]));
      if (advanceOuter) {
        emit(outer[i], outer[i + 1], inner[j]);
        ++i;
      } else {
        emit(outer[i], inner[j + 1], inner[j]);
        ++j;
      }
    }
  }

  double deviation(const glm::uvec3& t, double enough) const {
    const glm::dvec3 p[3] = {positions_[t.x], positions_[t.y], positions_[t.z]};
    const glm::dvec2 q[3] = {params_[t.x], params_[t.y], params_[t.z]};
    return triangleDeviation(s_, p, q, enough);
  }

  TriangleMesh toMesh() {
    TriangleMesh mesh;
    mesh.name = name_;
    const double u0 = uBreaks_.front(), u1 = uBreaks_.back();
    const double v0 = vBreaks_.front(), v1 = vBreaks_.back();
    mesh.uvs.reserve(params_.size());
    for (const glm::dvec2& p : params_)
      mesh.uvs.push_back(glm::dvec2(std::clamp((p.x - u0) / (u1 - u0), 0.0, 1.0),
                                    std::clamp((p.y - v0) / (v1 - v0), 0.0, 1.0)));
    mesh.positions = std::move(positions_);
    mesh.normals = std::move(normals_);
    mesh.triangles = std::move(triangles_);
    return mesh;
  }

  const NurbsSurface& s_;
  const TessellationOptions& options_;
  std::size_t budget_;
  std::string name_;
  bool fixed_ = false;
  double noise_ = 0.0;
  std::vector<double> uBreaks_, vBreaks_;
  std::vector<int> uCounts_, vCounts_;
  std::vector<char> uCrease_, vCrease_;  // per breakpoint: an interior crease (isCreaseKnot)
  std::unordered_map<std::uint64_t, unsigned> creaseCopies_;  // (vertex, sides) -> its copy
  std::vector<unsigned> corners_;
  std::vector<Side> hSides_, vSides_;
  std::vector<glm::dvec3> positions_, normals_;
  std::vector<glm::dvec2> params_;
  std::vector<glm::uvec3> triangles_;
  double maxDeviation_ = 0.0;
  double demand_ = 0.0;
};

// One patch tessellated on its own, or the error it threw.
struct PatchResult {
  TriangleMesh mesh;
  double deviation = 0.0;
  std::vector<unsigned> boundary;
  double demand = 0.0;
  std::exception_ptr error;
};

std::string patchName(const std::string& name, std::size_t count, std::size_t k) {
  return count == 1 ? name : name + " (patch " + std::to_string(k) + ")";
}

}  // namespace

std::optional<std::string> optionsProblem(const TessellationOptions& options) {
  const bool adaptive = options.tolerance != 0.0;
  const bool fixed = options.resolution != 0;
  if (adaptive == fixed)
    return "give either a tolerance (adaptive) or a resolution (fixed grid), not " +
           std::string(adaptive ? "both" : "neither");
  if (adaptive && !(std::isfinite(options.tolerance) && options.tolerance > 0.0))
    return "the tolerance is " + text(options.tolerance) + "; it must be finite and > 0";
  if (fixed && options.resolution < 1)
    return "the resolution is " + std::to_string(options.resolution) + "; it must be >= 1";
  if (options.maxTriangles < 1) return "the triangle limit must be at least 1";
  return std::nullopt;
}

double distanceToSurface(const NurbsSurface& surface, const glm::dvec3& point, glm::dvec2 param,
                         glm::dvec2 reach, double enough) {
  const spline::ParamRange du = surface.domainU(), dv = surface.domainV();
  const glm::dvec2 lo = glm::max(glm::dvec2(du.begin, dv.begin), param - reach);
  const glm::dvec2 hi = glm::min(glm::dvec2(du.end, dv.end), param + reach);
  spline::SurfaceDerivatives d = spline::evaluateDerivatives(surface, param.x, param.y);
  double best = glm::length(d.position - point);
  for (int step = 0; step < kProjectionSteps && best > enough; ++step) {
    // Gauss-Newton on |S(u, v) - point|^2: J^T J delta = -J^T r, J = [S_u S_v], a
    // vanishing fraction of the diagonal added where J loses rank (a pole).
    const glm::dvec3 r = d.position - point;
    const double a11 = glm::dot(d.du, d.du), a12 = glm::dot(d.du, d.dv);
    const double a22 = glm::dot(d.dv, d.dv);
    const double g1 = glm::dot(d.du, r), g2 = glm::dot(d.dv, r);
    const double damping = 1e-12 * (a11 + a22);
    const double b11 = a11 + damping, b22 = a22 + damping;
    const double det = b11 * b22 - a12 * a12;
    if (!(det > 0.0)) break;
    const glm::dvec2 delta(-(b22 * g1 - a12 * g2) / det, -(b11 * g2 - a12 * g1) / det);
    // The step, halved until it comes closer (at most kProjectionHalvings times).
    bool closer = false;
    const double previous = best;
    for (int halving = 0; halving <= kProjectionHalvings && !closer; ++halving) {
      const glm::dvec2 next = glm::clamp(param + std::ldexp(1.0, -halving) * delta, lo, hi);
      if (next == param) break;
      const spline::SurfaceDerivatives e = spline::evaluateDerivatives(surface, next.x, next.y);
      const double distance = glm::length(e.position - point);
      if (distance < best) {
        closer = true;
        best = distance;
        param = next;
        d = e;
      }
    }
    // Converged: the step changed the distance by less than a part in 10^9.
    if (!closer || previous - best <= 1e-9 * previous) break;
  }
  return best;
}

double triangleDeviation(const NurbsSurface& surface, const glm::dvec3 (&positions)[3],
                         const glm::dvec2 (&params)[3], double enough) {
  static constexpr double kWeights[4][3] = {
      {0.5, 0.5, 0.0}, {0.0, 0.5, 0.5}, {0.5, 0.0, 0.5}, {1.0 / 3, 1.0 / 3, 1.0 / 3}};
  // The search stays near the triangle: within twice its extent in the parameters.
  const spline::ParamRange du = surface.domainU(), dv = surface.domainV();
  const glm::dvec2 lo = glm::min(params[0], glm::min(params[1], params[2]));
  const glm::dvec2 hi = glm::max(params[0], glm::max(params[1], params[2]));
  const glm::dvec2 reach = glm::max(2.0 * (hi - lo), 1e-6 * glm::dvec2(du.length(), dv.length()));
  double worst = 0.0;
  for (const auto& w : kWeights) {
    const glm::dvec3 p = w[0] * positions[0] + w[1] * positions[1] + w[2] * positions[2];
    const glm::dvec2 q = w[0] * params[0] + w[1] * params[1] + w[2] * params[2];
    worst = std::max(worst, distanceToSurface(surface, p, q, reach, enough));
  }
  return worst;
}

Tessellation tessellate(const spline::NurbsSurface& surface, const TessellationOptions& options,
                        const std::string& name) {
  return tessellate(std::span<const spline::NurbsSurface>(&surface, 1), options, name);
}

Tessellation tessellate(std::span<const spline::NurbsSurface> patches,
                        const TessellationOptions& options, const std::string& name) {
  if (auto problem = optionsProblem(options)) throw Error(SourceLoc{name, 0, 0}, *problem);
  // The patches in parallel (TBB, over the threads of the calling arena: tbb::global_control
  // or a task_arena limits them), each with the whole triangle budget; every patch's mesh
  // depends on that patch alone, so the result is the serial loop's, bit for bit, whatever
  // the threads.
  std::vector<PatchResult> parts(patches.size());
  std::vector<std::thread::id> ranOn(patches.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, patches.size(), 1),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      for (std::size_t k = range.begin(); k != range.end(); ++k) {
                        PatchResult& part = parts[k];
                        ranOn[k] = std::this_thread::get_id();
                        try {
                          PatchTessellator tessellator(patches[k], options, options.maxTriangles,
                                                       patchName(name, patches.size(), k));
                          part.mesh = tessellator.run(part.deviation, part.boundary);
                          part.demand = tessellator.demand();
                        } catch (...) {
                          part.error = std::current_exception();
                        }
                      }
                    });
  // Joined in patch order, as the serial loop did: each patch's budget is what those before
  // it left. A patch that failed, or would have failed with that budget, runs again with it,
  // alone, for the serial loop's error (PatchTessellator::demand()).
  Tessellation result;
  result.mesh.name = name;
  std::sort(ranOn.begin(), ranOn.end());
  result.threads = int(std::unique(ranOn.begin(), ranOn.end()) - ranOn.begin());
  std::vector<unsigned> boundary;
  for (std::size_t k = 0; k < patches.size(); ++k) {
    PatchResult& part = parts[k];
    const std::size_t budget = options.maxTriangles - result.mesh.triangles.size();
    if (part.error || part.demand > double(budget)) {
      part = PatchResult{};
      part.mesh = PatchTessellator(patches[k], options, budget, patchName(name, patches.size(), k))
                      .run(part.deviation, part.boundary);
    }
    result.maxDeviation = std::max(result.maxDeviation, part.deviation);
    const unsigned offset = unsigned(result.mesh.positions.size());
    for (unsigned i : part.boundary) boundary.push_back(offset + i);
    appendMesh(result.mesh, part.mesh);
    part.mesh = TriangleMesh();  // freed as it is joined
  }
  result.mesh.name = name;
  // Shared boundaries to shared positions, then drop what collapsed (the poles).
  weldVertices(result.mesh, defaultWeldEpsilon(result.mesh), boundary);
  removeDegenerateTriangles(result.mesh);
  if (auto problem = meshProblem(result.mesh))
    throw Error(SourceLoc{name, 0, 0},
                "internal error: the tessellation is not valid: " + *problem);
  return result;
}

}  // namespace flypath::geometry
