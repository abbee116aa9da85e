#include "render/tangent_frames.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "render/sampling_warps.h"

namespace flypath::render {

namespace {

glm::vec3 attributeAt(const float* p, std::size_t i) {
  return glm::vec3(p[3 * i], p[3 * i + 1], p[3 * i + 2]);
}

// `v` without its component along the unit `n`, normalized; zero when nothing is left.
glm::vec3 projectedUnit(const glm::vec3& v, const glm::vec3& n) {
  const glm::vec3 w = v - glm::dot(n, v) * n;
  const float length = glm::length(w);
  return length > 1e-20f ? w / length : glm::vec3(0.0f);
}

}  // namespace

std::vector<float> vertexTangents(const float* positions, const float* normals, const float* uvs,
                                  std::size_t vertexCount, const std::uint32_t* indices,
                                  std::size_t triangleCount) {
  std::vector<glm::vec3> tangentSum(vertexCount, glm::vec3(0.0f));
  std::vector<glm::vec3> bitangentSum(vertexCount, glm::vec3(0.0f));
  for (std::size_t t = 0; t < triangleCount; ++t) {
    const std::uint32_t* tri = indices + 3 * t;
    glm::vec3 p[3];
    glm::vec2 uv[3];
    for (int k = 0; k < 3; ++k) {
      p[k] = attributeAt(positions, tri[k]);
      uv[k] = glm::vec2(uvs[2 * tri[k]], uvs[2 * tri[k] + 1]);
    }
    // dp/du and dp/dv of the triangle's affine map from texture coordinates to positions.
    const glm::vec3 e1 = p[1] - p[0], e2 = p[2] - p[0];
    const glm::vec2 d1 = uv[1] - uv[0], d2 = uv[2] - uv[0];
    const float det = d1.x * d2.y - d2.x * d1.y;
    if (!(std::abs(det) > 0.0f)) continue;
    const glm::vec3 dpdu = (e1 * d2.y - e2 * d1.y) / det;
    const glm::vec3 dpdv = (e2 * d1.x - e1 * d2.x) / det;
    for (int k = 0; k < 3; ++k) {
      const glm::vec3 a = p[(k + 1) % 3] - p[k], b = p[(k + 2) % 3] - p[k];
      const float la = glm::length(a), lb = glm::length(b);
      if (!(la > 0.0f && lb > 0.0f)) continue;
      const float angle = std::acos(std::clamp(glm::dot(a, b) / (la * lb), -1.0f, 1.0f));
      const glm::vec3 n =
          normals ? attributeAt(normals, tri[k]) : glm::normalize(glm::cross(e1, e2));
      tangentSum[tri[k]] += angle * projectedUnit(dpdu, n);
      bitangentSum[tri[k]] += angle * projectedUnit(dpdv, n);
    }
  }
  std::vector<float> out(4 * vertexCount);
  for (std::size_t v = 0; v < vertexCount; ++v) {
    glm::vec3 n = normals ? attributeAt(normals, v) : glm::vec3(0.0f, 0.0f, 1.0f);
    if (!(glm::length(n) > 0.0f)) n = glm::vec3(0.0f, 0.0f, 1.0f);
    glm::vec3 t = projectedUnit(tangentSum[v], n);
    float sign = 1.0f;
    if (t == glm::vec3(0.0f)) {
      glm::vec3 b;
      orthonormalBasis(n, t, b);
    } else {
      sign = glm::dot(glm::cross(n, t), bitangentSum[v]) < 0.0f ? -1.0f : 1.0f;
    }
    out[4 * v + 0] = t.x;
    out[4 * v + 1] = t.y;
    out[4 * v + 2] = t.z;
    out[4 * v + 3] = sign;
  }
  return out;
}

}  // namespace flypath::render
