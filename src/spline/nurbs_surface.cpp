#include "spline/nurbs_surface.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec4.hpp>

#include "spline/basis.h"
#include "spline/number_text.h"

namespace flypath::spline {

namespace {

// Homogeneous sums S = sum w P N N (xyz) and sum w N N (w), and their partials.
struct HomogeneousDerivatives {
  glm::dvec4 s{0.0}, su{0.0}, sv{0.0}, suv{0.0};
};

template <int kOrderU, int kOrderV>
HomogeneousDerivatives homogeneousDerivatives(const NurbsSurface& surface, double u, double v,
                                              int derivCount) {
  const int m = kOrderU > 0 ? kOrderU : surface.orderU;
  const int n = kOrderV > 0 ? kOrderV : surface.orderV;
  const int spanU = findSpan(surface.knotsU, m, u);
  const int spanV = findSpan(surface.knotsV, n, v);
  double basisU[2 * kMaxOrder] = {};
  double basisV[2 * kMaxOrder] = {};
  basisFunctionDerivatives<kOrderU>(surface.knotsU, spanU, m, u, derivCount, basisU);
  basisFunctionDerivatives<kOrderV>(surface.knotsV, spanV, n, v, derivCount, basisV);
  const int firstU = spanU - m + 1;
  const int firstV = spanV - n + 1;
  const bool rational = !surface.weights.empty();
  HomogeneousDerivatives h;
  // Separable: first along v for each row i, then along u.
  for (int i = 0; i < m; ++i) {
    glm::dvec4 row(0.0), rowV(0.0);
    const size_t base = size_t(firstU + i) * surface.countV + firstV;
    for (int k = 0; k < n; ++k) {
      const glm::dvec3& p = surface.points[base + k];
      const double w = rational ? surface.weights[base + k] : 1.0;
      const glm::dvec4 pw(p.x * w, p.y * w, p.z * w, w);
      row += basisV[k] * pw;
      if (derivCount > 0) rowV += basisV[kMaxOrder + k] * pw;
    }
    h.s += basisU[i] * row;
    if (derivCount > 0) {
      h.su += basisU[kMaxOrder + i] * row;
      h.sv += basisU[i] * rowV;
      h.suv += basisU[kMaxOrder + i] * rowV;
    }
  }
  return h;
}

HomogeneousDerivatives homogeneous(const NurbsSurface& surface, double u, double v,
                                   int derivCount) {
  const ParamRange du = surface.domainU();
  const ParamRange dv = surface.domainV();
  u = std::clamp(u, du.begin, du.end);
  v = std::clamp(v, dv.begin, dv.end);
  if (surface.orderU == 4 && surface.orderV == 4)
    return homogeneousDerivatives<4, 4>(surface, u, v, derivCount);
  if (surface.orderU == 3 && surface.orderV == 3)
    return homogeneousDerivatives<3, 3>(surface, u, v, derivCount);
  if (surface.orderU == 2 && surface.orderV == 2)
    return homogeneousDerivatives<2, 2>(surface, u, v, derivCount);
  return homogeneousDerivatives<0, 0>(surface, u, v, derivCount);
}

glm::dvec3 xyz(const glm::dvec4& p) {
  return glm::dvec3(p.x, p.y, p.z);
}

SurfaceDerivatives project(const HomogeneousDerivatives& h) {
  SurfaceDerivatives d;
  const double w = h.s.w;
  d.position = xyz(h.s) / w;
  d.du = (xyz(h.su) - h.su.w * d.position) / w;
  d.dv = (xyz(h.sv) - h.sv.w * d.position) / w;
  d.duv = (xyz(h.suv) - h.suv.w * d.position - h.su.w * d.dv - h.sv.w * d.du) / w;
  return d;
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
             std::to_string(j % surface.countV) + "] is not finite";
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
  }
  return std::nullopt;
}

glm::dvec3 evaluate(const NurbsSurface& surface, double u, double v) {
  const HomogeneousDerivatives h = homogeneous(surface, u, v, 0);
  return xyz(h.s) / h.s.w;
}

SurfaceDerivatives evaluateDerivatives(const NurbsSurface& surface, double u, double v) {
  return project(homogeneous(surface, u, v, 1));
}

SurfaceSample evaluateWithNormal(const NurbsSurface& surface, double u, double v) {
  const ParamRange domainU = surface.domainU();
  const ParamRange domainV = surface.domainV();
  u = std::clamp(u, domainU.begin, domainU.end);
  v = std::clamp(v, domainV.begin, domainV.end);
  const SurfaceDerivatives d = evaluateDerivatives(surface, u, v);
  SurfaceSample sample{d.position, d.du, d.dv, glm::dvec3(0.0, 0.0, 1.0), false};
  const glm::dvec3 cross = glm::cross(d.du, d.dv);
  const double scale = std::max({glm::length(d.du), glm::length(d.dv), 1e-300});
  if (!degenerate(cross, scale)) {
    sample.normal = cross / glm::length(cross);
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
