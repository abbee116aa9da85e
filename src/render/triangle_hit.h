#pragma once

// A triangle hit recomputed by flypath from the triangle Embree reports, so that the hit
// point, barycentrics and geometric normal do not depend on which Embree kernels ran.
//
// Embree's SSE4.2, AVX2 and AVX-512 kernels compute t, u, v and Ng with different
// instructions (FMA in the AVX ones) and so differ in their last bits; through a few bounces
// those bits change pixels. Given the same primitive, this recomputation is the same
// arithmetic on every machine (flypath is built without -march=native and without FMA
// contraction by default), so frames are byte-identical across kernels wherever the kernels
// agree on which triangle a ray hits, i.e. everywhere but rays through an edge or a vertex
// shared by two triangles, where either is a correct answer.

#include <cstddef>
#include <cstdint>

#include <glm/glm.hpp>

namespace flypath::render {

struct TriangleHit {
  float t = 0.0f;  // distance along the unit direction
  float u = 0.0f;  // barycentrics: p = (1 - u - v) p0 + u p1 + v p2 (Embree's convention)
  float v = 0.0f;
  glm::vec3 ng{0.0f};  // (p0 - p1) x (p2 - p0), unnormalized (Embree's convention)
};

// Möller and Trumbore's ray-triangle intersection (1997) in double precision for triangle
// `primID` of `positions` (3 floats per vertex) and `indices` (3 per triangle), with u and v
// clamped to the triangle (the reported triangle was hit, up to rounding). Returns false,
// leaving `hit` alone, when the ray is parallel to the triangle's plane (a degenerate hit
// Embree's value is kept for).
inline bool intersectTriangle(const float* positions, const std::uint32_t* indices, unsigned primID,
                              const glm::vec3& origin, const glm::vec3& direction,
                              TriangleHit& hit) {
  const std::uint32_t* tri = indices + 3 * std::size_t(primID);
  const auto vertex = [&](std::uint32_t k) {
    const float* p = positions + 3 * std::size_t(k);
    return glm::dvec3(p[0], p[1], p[2]);
  };
  const glm::dvec3 p0 = vertex(tri[0]), p1 = vertex(tri[1]), p2 = vertex(tri[2]);
  const glm::dvec3 o(origin), d(direction);
  const glm::dvec3 e1 = p1 - p0, e2 = p2 - p0;
  const glm::dvec3 pv = glm::cross(d, e2);
  const double det = glm::dot(e1, pv);
  if (!(det != 0.0)) return false;
  const glm::dvec3 tv = o - p0;
  const glm::dvec3 qv = glm::cross(tv, e1);
  double u = glm::dot(tv, pv) / det;
  double v = glm::dot(d, qv) / det;
  const double t = glm::dot(e2, qv) / det;
  if (!(t > 0.0)) return false;
  u = glm::clamp(u, 0.0, 1.0);
  v = glm::clamp(v, 0.0, 1.0 - u);
  hit.t = float(t);
  hit.u = float(u);
  hit.v = float(v);
  hit.ng = glm::vec3(glm::cross(p0 - p1, p2 - p0));
  return true;
}

}  // namespace flypath::render
