#include "spline/nurbs_surface.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec4.hpp>

#include "spline/basis.h"
#include "spline/number_text.h"
#include "spline/numeric_range.h"

namespace flypath::spline {

namespace {

glm::dvec3 xyz(const glm::dvec4& p) {
  return glm::dvec3(p.x, p.y, p.z);
}

// The patch point and, for kDerivCount = 1, its partials, from the m x n control points whose
// basis functions do not vanish on the spans spanU, spanV, which must hold (u, v) (in the
// domain; at a knot, either span that meets there). Separable: first along
// v for each row i, then along u. A non-rational patch needs no homogeneous coordinate (its
// basis products sum to 1), a rational one the quotient rule with one division.
template <int kOrderU, int kOrderV, int kDerivCount>
SurfaceDerivatives evaluateFixed(const NurbsSurface& surface, double u, double v, int spanU,
                                 int spanV) {
  const int m = kOrderU > 0 ? kOrderU : surface.orderU;
  const int n = kOrderV > 0 ? kOrderV : surface.orderV;
  constexpr int kSizeU = kOrderU > 0 ? kOrderU : kMaxOrder;
  constexpr int kSizeV = kOrderV > 0 ? kOrderV : kMaxOrder;
  double basisU[kSizeU], basisV[kSizeV];
  double derivU[kSizeU], derivV[kSizeV];
  if constexpr (kDerivCount == 0) {
    basisFunctions<kOrderU>(surface.knotsU, spanU, m, u, basisU);
    basisFunctions<kOrderV>(surface.knotsV, spanV, n, v, basisV);
  } else {
    basisFunctionsWithDerivative<kOrderU>(surface.knotsU, spanU, m, u, basisU, derivU);
    basisFunctionsWithDerivative<kOrderV>(surface.knotsV, spanV, n, v, basisV, derivV);
  }
  const size_t firstRow = size_t(spanU - m + 1) * surface.countV + size_t(spanV - n + 1);
  const glm::dvec3* points = surface.points.data() + firstRow;
  SurfaceDerivatives d;
  if (surface.weights.empty()) {
    glm::dvec3 s(0.0), su(0.0), sv(0.0), suv(0.0);
    for (int i = 0; i < m; ++i) {
      const glm::dvec3* p = points + size_t(i) * surface.countV;
      glm::dvec3 row(0.0), rowV(0.0);
      for (int k = 0; k < n; ++k) {
        row += basisV[k] * p[k];
        if constexpr (kDerivCount > 0) rowV += derivV[k] * p[k];
      }
      s += basisU[i] * row;
      if constexpr (kDerivCount > 0) {
        su += derivU[i] * row;
        sv += basisU[i] * rowV;
        suv += derivU[i] * rowV;
      }
    }
    d.position = s;
    if constexpr (kDerivCount > 0) {
      d.du = su;
      d.dv = sv;
      d.duv = suv;
    }
    return d;
  }
  const double* weights = surface.weights.data() + firstRow;
  glm::dvec4 s(0.0), su(0.0), sv(0.0), suv(0.0);
  for (int i = 0; i < m; ++i) {
    const glm::dvec3* p = points + size_t(i) * surface.countV;
    const double* w = weights + size_t(i) * surface.countV;
    glm::dvec4 row(0.0), rowV(0.0);
    for (int k = 0; k < n; ++k) {
      const glm::dvec4 pw(p[k].x * w[k], p[k].y * w[k], p[k].z * w[k], w[k]);
      row += basisV[k] * pw;
      if constexpr (kDerivCount > 0) rowV += derivV[k] * pw;
    }
    s += basisU[i] * row;
    if constexpr (kDerivCount > 0) {
      su += derivU[i] * row;
      sv += basisU[i] * rowV;
      suv += derivU[i] * rowV;
    }
  }
  const double inverseWeight = 1.0 / s.w;
  d.position = xyz(s) * inverseWeight;
  if constexpr (kDerivCount > 0) {
    d.du = (xyz(su) - su.w * d.position) * inverseWeight;
    d.dv = (xyz(sv) - sv.w * d.position) * inverseWeight;
    d.duv = (xyz(suv) - suv.w * d.position - su.w * d.dv - sv.w * d.du) * inverseWeight;
  }
  return d;
}

// The span of `t` on `side` of a knot (see KnotSide): findSpan's, or, where t is the knot that
// ends it inside the domain, the non-empty span that begins at t.
int spanOnSide(std::span<const double> knots, int order, double t, KnotSide side) {
  int k = findSpan(knots, order, t);
  if (side == KnotSide::before) return k;
  const int L = static_cast<int>(knots.size()) - order - 1;
  if (k >= L || t != knots[k + 1]) return k;
  int next = k + 1;
  while (next < L && knots[next + 1] <= t) ++next;
  return t < knots[next + 1] ? next : k;
}

// evaluateFixed for (u, v) already clamped to the domain.
template <int kDerivCount>
SurfaceDerivatives evaluateInDomain(const NurbsSurface& surface, double u, double v,
                                    KnotSide sideU = KnotSide::before,
                                    KnotSide sideV = KnotSide::before) {
  const int spanU = spanOnSide(surface.knotsU, surface.orderU, u, sideU);
  const int spanV = spanOnSide(surface.knotsV, surface.orderV, v, sideV);
  if (surface.orderU == 4 && surface.orderV == 4)
    return evaluateFixed<4, 4, kDerivCount>(surface, u, v, spanU, spanV);
  if (surface.orderU == 3 && surface.orderV == 3)
    return evaluateFixed<3, 3, kDerivCount>(surface, u, v, spanU, spanV);
  if (surface.orderU == 2 && surface.orderV == 2)
    return evaluateFixed<2, 2, kDerivCount>(surface, u, v, spanU, spanV);
  return evaluateFixed<0, 0, kDerivCount>(surface, u, v, spanU, spanV);
}

// |a x b| is negligible against |a| |b|, or both partials are negligible against the patch.
bool degenerate(const glm::dvec3& cross, double scale) {
  return !(glm::length(cross) > 1e-14 * scale * scale);
}

}  // namespace

std::optional<std::string> surfaceProblem(const NurbsSurface& surface) {
  if (surface.countU < 1 || surface.countV < 1)
    return "a surface needs at least one control point in each direction";
  const size_t count = size_t(surface.countU) * size_t(surface.countV);
  if (surface.points.size() != count)
    return "the control grid has " + std::to_string(surface.points.size()) + " points; " +
           std::to_string(surface.countU) + " x " + std::to_string(surface.countV) + " = " +
           std::to_string(count) + " expected";
  if (auto problem = knotVectorProblem(surface.knotsU, surface.countU, surface.orderU))
    return "along u: " + *problem;
  if (auto problem = knotVectorProblem(surface.knotsV, surface.countV, surface.orderV))
    return "along v: " + *problem;
  for (size_t j = 0; j < count; ++j) {
    const glm::dvec3& p = surface.points[j];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      return "control point [" + std::to_string(j / surface.countV) + "][" +
             std::to_string(j % surface.countV) + "] is not finite; coordinates must be numbers";
  }
  if (!surface.weights.empty()) {
    if (surface.weights.size() != count)
      return "the weight grid has " + std::to_string(surface.weights.size()) + " weights; " +
             std::to_string(count) + " expected, one per control point";
    for (size_t j = 0; j < count; ++j)
      if (!std::isfinite(surface.weights[j]) || !(surface.weights[j] > 0.0))
        return "weight [" + std::to_string(j / surface.countV) + "][" +
               std::to_string(j % surface.countV) + "] is " + numberText(surface.weights[j]) +
               "; weights must be finite and greater than 0";
    if (auto problem = weightRangeProblem(surface.weights)) return problem;
  }
  return coordinateRangeProblem(surface.points);
}

glm::dvec3 evaluate(const NurbsSurface& surface, double u, double v) {
  const ParamRange domainU = surface.domainU();
  const ParamRange domainV = surface.domainV();
  u = std::clamp(u, domainU.begin, domainU.end);
  v = std::clamp(v, domainV.begin, domainV.end);
  return evaluateInDomain<0>(surface, u, v).position;
}

SurfaceDerivatives evaluateDerivatives(const NurbsSurface& surface, double u, double v) {
  const ParamRange domainU = surface.domainU();
  const ParamRange domainV = surface.domainV();
  u = std::clamp(u, domainU.begin, domainU.end);
  v = std::clamp(v, domainV.begin, domainV.end);
  return evaluateInDomain<1>(surface, u, v);
}

SurfaceSample evaluateWithNormal(const NurbsSurface& surface, double u, double v) {
  return evaluateWithNormal(surface, u, v, KnotSide::before, KnotSide::before);
}

bool isCreaseKnot(std::span<const double> knots, int order, double t) {
  return std::count(knots.begin(), knots.end(), t) >= order - 1;
}

SurfaceSample evaluateWithNormal(const NurbsSurface& surface, double u, double v,
                                 KnotSide knotSideU, KnotSide knotSideV) {
  const ParamRange domainU = surface.domainU();
  const ParamRange domainV = surface.domainV();
  u = std::clamp(u, domainU.begin, domainU.end);
  v = std::clamp(v, domainV.begin, domainV.end);
  const SurfaceDerivatives d = evaluateInDomain<1>(surface, u, v, knotSideU, knotSideV);
  SurfaceSample sample{d.position, d.du, d.dv, glm::dvec3(0.0, 0.0, 1.0), false};
  const glm::dvec3 cross = glm::cross(d.du, d.dv);
  // One square root each for the test and the normal: sqrt is monotonic, so the larger
  // partial's length is the square root of the larger squared length.
  const double crossLength = glm::length(cross);
  const double scale =
      std::max(std::sqrt(std::max(glm::dot(d.du, d.du), glm::dot(d.dv, d.dv))), 1e-300);
  if (crossLength > 1e-14 * scale * scale) {
    sample.normal = cross * (1.0 / crossLength);
    return sample;
  }
  sample.normalFallback = true;
  // The side of each edge the patch lies on: +1 at the low end (and inside), -1 at the high.
  const double sideU = u >= domainU.end ? -1.0 : 1.0;
  const double sideV = v >= domainV.end ? -1.0 : 1.0;
  glm::dvec3 limit(0.0);
  if (glm::length(d.dv) < glm::length(d.du))
    limit = sideU * glm::cross(d.du, d.duv);  // dv vanishes along the edge u = u0
  else
    limit = sideV * glm::cross(d.duv, d.dv);  // du vanishes along the edge v = v0
  if (!degenerate(limit, std::max(scale, glm::length(d.duv)))) {
    sample.normal = glm::normalize(limit);
    return sample;
  }
  // Both partials vanish or are parallel: take the normal a little inside the patch.
  const double stepU = 1e-7 * domainU.length();
  const double stepV = 1e-7 * domainV.length();
  const SurfaceDerivatives inside =
      evaluateDerivatives(surface, u + sideU * stepU, v + sideV * stepV);
  const glm::dvec3 insideCross = glm::cross(inside.du, inside.dv);
  if (glm::length(insideCross) > 0.0) sample.normal = glm::normalize(insideCross);
  return sample;
}

}  // namespace flypath::spline
