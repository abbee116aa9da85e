#include "render/surface_textures.h"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "render/triangle_hit.h"

namespace flypath::render {

namespace {

glm::vec3 vec3At(const float* p, std::size_t i) {
  return glm::vec3(p[3 * i], p[3 * i + 1], p[3 * i + 2]);
}

glm::vec2 uvAt(const float* uvs, std::size_t i) {
  return glm::vec2(uvs[2 * i], uvs[2 * i + 1]);
}

void applyUv(const ShadingMaterial::UvMap& map, const glm::vec2& uv, float& s, float& t) {
  s = map.m[0] * uv.x + map.m[1] * uv.y + map.m[2];
  t = map.m[3] * uv.x + map.m[4] * uv.y + map.m[5];
}

float uvMapStretch(const ShadingMaterial::UvMap& map) {
  return std::sqrt(std::abs(map.m[0] * map.m[4] - map.m[1] * map.m[3]));
}

}  // namespace

ShadingMaterial::UvMap uvMap(const scene::Material::TextureTransform& transform) {
  // (s, t) = offset + R S (u, 1 - v): with S = diag(sx, sy) and R = [[c, s], [-s, c]],
  // s = c sx u + s sy (1 - v) + ox, t = -s sx u + c sy (1 - v) + oy.
  const double c = std::cos(transform.rotation), s = std::sin(transform.rotation);
  const double sx = transform.scale.x, sy = transform.scale.y;
  ShadingMaterial::UvMap map;
  map.m[0] = float(c * sx);
  map.m[1] = float(-s * sy);
  map.m[2] = float(s * sy + transform.offset.x);
  map.m[3] = float(-s * sx);
  map.m[4] = float(-c * sy);
  map.m[5] = float(c * sy + transform.offset.y);
  return map;
}

ShadingMaterial texturedMaterial(const image::TextureCache& textures,
                                 const ShadingMaterial& material, const GeometryRecord& g,
                                 std::uint32_t primID, float u, float v, float worldFootprint,
                                 const glm::vec3& ng, glm::vec3& ns,
                                 image::TextureCache::ThreadContext* thread) {
  const std::uint32_t* tri = g.indices + 3 * std::size_t(primID);
  const float w = 1.0f - u - v;
  const glm::vec2 uv0 = uvAt(g.uvs, tri[0]), uv1 = uvAt(g.uvs, tri[1]), uv2 = uvAt(g.uvs, tri[2]);
  const glm::vec2 uv = w * uv0 + u * uv1 + v * uv2;
  const glm::vec3 p0 = vec3At(g.positions, tri[0]);
  const glm::vec3 faceNormal =
      glm::cross(vec3At(g.positions, tri[1]) - p0, vec3At(g.positions, tri[2]) - p0);
  // The footprint in texture units: world width x sqrt(uv area / world area).
  const float worldArea = glm::length(faceNormal);
  const glm::vec2 e1 = uv1 - uv0, e2 = uv2 - uv0;
  const float uvArea = std::abs(e1.x * e2.y - e1.y * e2.x);
  const float footprint = worldArea > 0.0f ? worldFootprint * std::sqrt(uvArea / worldArea) : 0.0f;
  const auto lookup = [&](int texture, const ShadingMaterial::UvMap& map, float rgb[3]) {
    float s, t;
    applyUv(map, uv, s, t);
    const float width = footprint * uvMapStretch(map);
    textures.lookup(texture, s, t, width, width, rgb, nullptr, thread);
  };

  glm::vec3 color = material.color;
  float roughness = material.roughness, metallic = material.metallic;
  float rgb[3];
  if (material.colorTexture >= 0) {
    lookup(material.colorTexture, material.colorUv, rgb);
    color *= glm::clamp(glm::vec3(rgb[0], rgb[1], rgb[2]), glm::vec3(0.0f), glm::vec3(1.0f));
  }
  if (material.metallicRoughnessTexture >= 0) {
    lookup(material.metallicRoughnessTexture, material.metallicRoughnessUv, rgb);
    roughness *= std::clamp(rgb[1], 0.0f, 1.0f);
    metallic *= std::clamp(rgb[2], 0.0f, 1.0f);
  }
  // The terms derived from roughness and metallic change only with a metallic-roughness map;
  // without one, those of `material` are the ones withSurface would compute again.
  ShadingMaterial out = material.metallicRoughnessTexture >= 0
                            ? withSurface(material, color, roughness, metallic)
                            : withColor(material, color);
  if (material.emissionTexture >= 0) {
    lookup(material.emissionTexture, material.emissionUv, rgb);
    out.emission *= glm::max(glm::vec3(rgb[0], rgb[1], rgb[2]), glm::vec3(0.0f));
    out.emits = out.emission.x > 0.0f || out.emission.y > 0.0f || out.emission.z > 0.0f;
  }
  if (material.normalTexture >= 0 && g.tangents) {
    lookup(material.normalTexture, material.normalUv, rgb);
    glm::vec3 m(2.0f * rgb[0] - 1.0f, 2.0f * rgb[1] - 1.0f, 2.0f * rgb[2] - 1.0f);
    m.x *= material.normalScale;
    m.y *= material.normalScale;
    // The frame on the front of the face (its counter-clockwise side), turned with it when
    // the viewer is behind.
    const float side = glm::dot(faceNormal, ng) >= 0.0f ? 1.0f : -1.0f;
    const glm::vec3 n = side * ns;
    const auto tangentAt = [&](int k) { return g.tangents + 4 * std::size_t(tri[k]); };
    const float* t0 = tangentAt(0);
    const float* t1 = tangentAt(1);
    const float* t2 = tangentAt(2);
    const glm::vec3 tangent = w * glm::vec3(t0[0], t0[1], t0[2]) +
                              u * glm::vec3(t1[0], t1[1], t1[2]) +
                              v * glm::vec3(t2[0], t2[1], t2[2]);
    const float handedness = (w * t0[3] + u * t1[3] + v * t2[3]) < 0.0f ? -1.0f : 1.0f;
    const glm::vec3 t = tangent - glm::dot(n, tangent) * n;
    const glm::vec3 b = handedness * glm::cross(n, t);
    const glm::vec3 bent = m.x * t + m.y * b + m.z * n;
    const float length = glm::length(bent);
    if (length > 1e-12f && std::isfinite(length)) ns = side * (bent / length);
  }
  return out;
}

void filterSurfaceHits(const RTCFilterFunctionNArguments* args) {
  const auto* filter = static_cast<const SurfaceFilter*>(args->geometryUserPtr);
  const unsigned n = args->N;
  for (unsigned i = 0; i < n; ++i) {
    if (args->valid[i] != -1) continue;
    const std::uint32_t primID = RTCHitN_primID(args->hit, n, i);
    const std::uint32_t* tri = filter->indices + 3 * std::size_t(primID);
    if (filter->cullBackFaces) {
      const glm::vec3 p0 = vec3At(filter->positions, tri[0]);
      const glm::vec3 normal = glm::cross(vec3At(filter->positions, tri[1]) - p0,
                                          vec3At(filter->positions, tri[2]) - p0);
      const glm::vec3 direction(RTCRayN_dir_x(args->ray, n, i), RTCRayN_dir_y(args->ray, n, i),
                                RTCRayN_dir_z(args->ray, n, i));
      if (glm::dot(normal, direction) > 0.0f) {
        args->valid[i] = 0;
        continue;
      }
    }
    if (filter->alphaMask) {
      float alpha = filter->opacity;
      if (filter->alphaTexture >= 0 && filter->uvs && filter->textures) {
        // The barycentrics recomputed from the triangle (render/triangle_hit.h), as the
        // shading does, so the cut-out does not depend on which Embree kernel ran.
        TriangleHit hit;
        hit.u = RTCHitN_u(args->hit, n, i);
        hit.v = RTCHitN_v(args->hit, n, i);
        const glm::vec3 origin(RTCRayN_org_x(args->ray, n, i), RTCRayN_org_y(args->ray, n, i),
                               RTCRayN_org_z(args->ray, n, i));
        const glm::vec3 direction(RTCRayN_dir_x(args->ray, n, i), RTCRayN_dir_y(args->ray, n, i),
                                  RTCRayN_dir_z(args->ray, n, i));
        intersectTriangle(filter->positions, filter->indices, primID, origin, direction, hit);
        const float u = hit.u, v = hit.v;
        const glm::vec2 uv = (1.0f - u - v) * uvAt(filter->uvs, tri[0]) +
                             u * uvAt(filter->uvs, tri[1]) + v * uvAt(filter->uvs, tri[2]);
        float s, t, rgb[3], texel = 1.0f;
        applyUv(filter->alphaUv, uv, s, t);
        filter->textures->lookup(filter->alphaTexture, s, t, 0.0f, 0.0f, rgb, &texel);
        alpha *= texel;
      }
      if (alpha < filter->alphaCutoff) args->valid[i] = 0;
    }
  }
}

}  // namespace flypath::render
