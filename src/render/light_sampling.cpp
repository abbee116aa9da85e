#include "render/light_sampling.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include <glm/geometric.hpp>

#include "core/error.h"
#include "render/sampling_warps.h"
#include "spline/finite.h"

namespace flypath::render {

namespace {

constexpr float kPi = std::numbers::pi_v<float>;

glm::vec3 vertex(const GeometryRecord& g, std::uint32_t index) {
  const float* p = g.positions + 3 * std::size_t(index);
  return glm::vec3(p[0], p[1], p[2]);
}

}  // namespace

LightSampler::LightSampler(const scene::Scene& scene, EmbreeScene& embreeScene,
                           const std::vector<ShadingMaterial>& materials) {
  for (std::size_t i = 0; i < scene.lights.size(); ++i) {
    const scene::Light& light = scene.lights[i];
    const auto fail = [&](const std::string& what) {
      throw Error(SourceLoc{scene.file, 0, 0}, "light " + std::to_string(i) + ": " + what);
    };
    if (!(std::isfinite(light.intensity) && light.intensity >= 0.0))
      fail("the intensity is " + std::to_string(light.intensity) + "; it must be finite and >= 0");
    if (!spline::isFinite(light.color) || light.color.x < 0.0 || light.color.y < 0.0 ||
        light.color.z < 0.0)
      fail("the colour has a negative or non-finite component; it must be finite and >= 0");
    const glm::vec3 power = glm::vec3(light.color * light.intensity);
    if (light.type == scene::LightType::Sun) {
      const double length = glm::length(light.direction);
      if (!(spline::isFinite(light.direction) && length > 1e-12))
        fail("the sun's direction is zero or not finite; it must be a non-zero vector");
      if (!(light.angleDegrees >= 0.0 && light.angleDegrees <= 90.0))
        fail("the sun's angle is " + std::to_string(light.angleDegrees) +
             " degrees; it must lie in [0, 90]");
      Sun sun;
      sun.towardSun = glm::vec3(-light.direction / length);
      orthonormalBasis(sun.towardSun, sun.tangent, sun.bitangent);
      sun.irradiance = power;
      if (light.angleDegrees > 0.0) {
        const double halfAngle = 0.5 * light.angleDegrees * std::numbers::pi / 180.0;
        const double sinHalf = std::sin(halfAngle);
        const double oneMinusCos = 2.0 * std::sin(0.5 * halfAngle) * std::sin(0.5 * halfAngle);
        sun.cosMax = float(std::cos(halfAngle));
        sun.oneMinusCosMax = float(oneMinusCos);
        sun.radiance =
            glm::vec3(light.color * (light.intensity / (std::numbers::pi * sinHalf * sinHalf)));
        sun.pdf = float(1.0 / (2.0 * std::numbers::pi * oneMinusCos));
        // L / pdf = E 2 (1 - cos) / sin^2, which tends to E for a small disc.
        sun.radianceOverPdf =
            glm::vec3(light.color * (light.intensity * 2.0 * oneMinusCos / (sinHalf * sinHalf)));
      }
      suns_.push_back(sun);
    } else {
      if (!spline::isFinite(light.position)) fail("the position is not finite; it must be");
      points_.push_back(Point{glm::vec3(light.position), power});
    }
  }

  // Emitters, in geomID and primID order (deterministic), weighted by power.
  double total = 0.0;
  for (unsigned id = 0; id < embreeScene.geometryCount(); ++id) {
    GeometryRecord& g = embreeScene.geometry(id);
    const ShadingMaterial& material = materials[g.material];
    // Emitters whose emission varies over the surface (a texture) or that may be cut out are
    // found by BSDF sampling alone: their light samples would need the texture.
    if (!material.emits || material.emissionTexture >= 0 || material.alphaMask) continue;
    g.emitterOffset = int(emitters_.size());
    for (std::uint32_t prim = 0; prim < g.primitiveCount; ++prim) {
      float area;
      if (g.kind == GeometryKind::Sphere) {
        area = 4.0f * kPi * g.radius * g.radius;
      } else {
        const std::uint32_t* tri = g.indices + 3 * std::size_t(prim);
        const glm::vec3 p0 = vertex(g, tri[0]);
        area = 0.5f * glm::length(glm::cross(vertex(g, tri[1]) - p0, vertex(g, tri[2]) - p0));
      }
      const double power = double(area) * luminance(material.emission);
      emitters_.push_back(Emitter{&g, prim, material.emission, area, 0.0f});
      total += power;
      cdf_.push_back(total);
    }
  }
  if (!(total > 0.0)) {
    // Nothing emits measurably (zero-area or zero-luminance emitters): no emitter sampling.
    emitters_.clear();
    cdf_.clear();
    for (unsigned id = 0; id < embreeScene.geometryCount(); ++id)
      embreeScene.geometry(id).emitterOffset = -1;
    return;
  }
  double previous = 0.0;
  for (std::size_t i = 0; i < emitters_.size(); ++i) {
    emitters_[i].probability = float((cdf_[i] - previous) / total);
    previous = cdf_[i];
    cdf_[i] /= total;
  }
  cdf_.back() = 1.0;
}

bool LightSampler::sampleAnalytic(int light, const glm::vec3& point, float u, float v,
                                  LightSample& out) const {
  if (light < int(suns_.size())) {
    const Sun& sun = suns_[light];
    out.distance = std::numeric_limits<float>::infinity();
    if (sun.pdf == 0.0f) {
      out.wi = sun.towardSun;
      out.radianceOverPdf = sun.irradiance;
      out.pdf = 0.0f;
    } else {
      out.wi = sampleCone(sun.towardSun, sun.tangent, sun.bitangent, sun.oneMinusCosMax, u, v);
      out.radianceOverPdf = sun.radianceOverPdf;
      out.pdf = sun.pdf;
    }
    return true;
  }
  const Point& p = points_[light - suns_.size()];
  const glm::vec3 d = p.position - point;
  const float distance2 = glm::dot(d, d);
  if (!(distance2 > 0.0f)) return false;  // at the light itself: no defined direction
  const float distance = std::sqrt(distance2);
  out.wi = d / distance;
  out.distance = distance;
  out.radianceOverPdf = p.intensity / distance2;
  out.pdf = 0.0f;
  return true;
}

bool LightSampler::sampleEmitter(const glm::vec3& point, float uChoice, float u, float v,
                                 LightSample& out) const {
  const auto it = std::upper_bound(cdf_.begin(), cdf_.end(), double(uChoice));
  const std::size_t index = std::min(std::size_t(it - cdf_.begin()), emitters_.size() - 1);
  const Emitter& e = emitters_[index];
  if (!(e.probability > 0.0f)) return false;
  const GeometryRecord& g = *e.geometry;

  glm::vec3 target, normal;
  if (g.kind == GeometryKind::Sphere) {
    const glm::vec3 toCenter = g.center - point;
    const float distance2 = glm::dot(toCenter, toCenter);
    const float r2 = g.radius * g.radius;
    if (distance2 > r2 * 1.0001f) {
      // Outside: uniformly within the subtended cone.
      const float distance = std::sqrt(distance2);
      const glm::vec3 axis = toCenter / distance;
      const float sin2Max = r2 / distance2;
      const float cosMax = std::sqrt(std::max(0.0f, 1.0f - sin2Max));
      const float oneMinusCosMax = sin2Max / (1.0f + cosMax);
      glm::vec3 t, b;
      orthonormalBasis(axis, t, b);
      const glm::vec3 wi = sampleCone(axis, t, b, oneMinusCosMax, u, v);
      // The nearer intersection with the sphere (the tangent point if rounding misses it).
      const float along = glm::dot(toCenter, wi);
      const float h2 = std::max(0.0f, r2 - (distance2 - along * along));
      const float hitDistance = along - std::sqrt(h2);
      out.wi = wi;
      out.distance = hitDistance;
      out.pdf = e.probability / (2.0f * kPi * oneMinusCosMax);
      out.radianceOverPdf = e.emission / out.pdf;
      return out.pdf > 0.0f && std::isfinite(out.pdf) && hitDistance > 0.0f;
    }
    // Inside (or on it): uniformly by area.
    const float z = 1.0f - 2.0f * u;
    const float ring = std::sqrt(std::max(0.0f, 1.0f - z * z));
    float sinPhi, cosPhi;
    sinCos2Pi(v, sinPhi, cosPhi);
    normal = glm::vec3(ring * cosPhi, ring * sinPhi, z);
    target = g.center + g.radius * normal;
  } else {
    // Uniformly by area (the square-root parameterization, PBRT 4th ed. 6.5.4).
    const std::uint32_t* tri = g.indices + 3 * std::size_t(e.primitive);
    const glm::vec3 p0 = vertex(g, tri[0]), p1 = vertex(g, tri[1]), p2 = vertex(g, tri[2]);
    const float su = std::sqrt(u);
    const float b0 = 1.0f - su, b1 = v * su;
    target = b0 * p0 + b1 * p1 + (1.0f - b0 - b1) * p2;
    normal = glm::cross(p1 - p0, p2 - p0);
    const float length = glm::length(normal);
    if (!(length > 0.0f)) return false;
    normal /= length;
  }
  const glm::vec3 d = target - point;
  const float distance2 = glm::dot(d, d);
  if (!(distance2 > 0.0f)) return false;
  const float distance = std::sqrt(distance2);
  out.wi = d / distance;
  const float cosLight = std::abs(glm::dot(normal, out.wi));  // both sides emit
  if (!(cosLight > 1e-7f)) return false;
  out.distance = distance;
  out.pdf = e.probability * distance2 / (e.area * cosLight);
  if (!(out.pdf > 0.0f && std::isfinite(out.pdf))) return false;
  out.radianceOverPdf = e.emission / out.pdf;
  return true;
}

float LightSampler::emitterPdf(int emitterIndex, const glm::vec3& from, const glm::vec3& hitPoint,
                               const glm::vec3& normal) const {
  const Emitter& e = emitters_[emitterIndex];
  const GeometryRecord& g = *e.geometry;
  if (g.kind == GeometryKind::Sphere) {
    const glm::vec3 toCenter = g.center - from;
    const float distance2 = glm::dot(toCenter, toCenter);
    const float r2 = g.radius * g.radius;
    if (distance2 > r2 * 1.0001f) {
      const float sin2Max = r2 / distance2;
      const float cosMax = std::sqrt(std::max(0.0f, 1.0f - sin2Max));
      return e.probability / (2.0f * kPi * (sin2Max / (1.0f + cosMax)));
    }
  }
  const glm::vec3 d = hitPoint - from;
  const float distance2 = glm::dot(d, d);
  const float cosLight = std::abs(glm::dot(normal, d)) / std::sqrt(distance2);
  if (!(cosLight > 1e-7f)) return 0.0f;
  return e.probability * distance2 / (e.area * cosLight);
}

glm::vec3 LightSampler::sunRadiance(const glm::vec3& dir, float bsdfPdf) const {
  glm::vec3 radiance(0.0f);
  for (const Sun& sun : suns_) {
    if (sun.pdf == 0.0f || glm::dot(dir, sun.towardSun) < sun.cosMax) continue;
    const float weight = bsdfPdf > 0.0f ? powerHeuristic(bsdfPdf, sun.pdf) : 1.0f;
    radiance += weight * sun.radiance;
  }
  return radiance;
}

}  // namespace flypath::render
