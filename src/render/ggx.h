#pragma once

// The GGX (Trowbridge-Reitz) microfacet distribution with Smith height-correlated masking and
// shadowing and Schlick's Fresnel, in a local shading frame where the normal is +z.
// Sources: Walter et al., "Microfacet Models for Refraction through Rough Surfaces" (EGSR
// 2007); Heitz, "Understanding the Masking-Shadowing Function in Microfacet-Based BRDFs"
// (JCGT 2014); Heitz, "Sampling the GGX Distribution of Visible Normals" (JCGT 2018).

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "render/sampling_warps.h"

namespace flypath::render::ggx {

// The smallest alpha the renderer uses: a roughness of 0 becomes a near-mirror lobe rather
// than a delta, so that one code path (and MIS) serves every material.
inline constexpr float kMinAlpha = 1e-3f;

// The usual perceptual mapping alpha = roughness^2 (Burley 2012), kept above kMinAlpha.
inline float alphaFromRoughness(float roughness) {
  return std::max(roughness * roughness, kMinAlpha);
}

// D(h) for a half vector with cos(theta_h) = cosH > 0.
inline float distribution(float cosH, float alpha) {
  const float a2 = alpha * alpha;
  const float d = cosH * cosH * (a2 - 1.0f) + 1.0f;
  return a2 / (std::numbers::pi_v<float> * d * d);
}

// Smith's Lambda for a direction with cos(theta) = cosTheta > 0; written with the cosine
// rather than tan^2 so that it stays finite at grazing angles.
inline float lambda(float cosTheta, float alpha) {
  const float c2 = cosTheta * cosTheta;
  const float a2 = alpha * alpha;
  return 0.5f * (std::sqrt(c2 + a2 * (1.0f - c2)) / cosTheta - 1.0f);
}

// Schlick's (1994) approximation, affine in f0: f0 + (1 - f0) (1 - cosD)^5.
inline float schlickWeight(float cosD) {
  const float m = std::clamp(1.0f - cosD, 0.0f, 1.0f);
  const float m2 = m * m;
  return m2 * m2 * m;
}

// A visible normal for the view direction wo (wo.z > 0), distributed as D_wo(h) =
// G1(wo) max(0, wo.h) D(h) / wo.z, from two uniform numbers (Heitz 2018, listing 1).
inline glm::vec3 sampleVisibleNormal(const glm::vec3& wo, float alpha, float u1, float u2) {
  // Stretch the view direction to the hemisphere configuration.
  const glm::vec3 vh = glm::normalize(glm::vec3(alpha * wo.x, alpha * wo.y, wo.z));
  // An orthonormal basis around it (t1 arbitrary at normal incidence).
  const float lengthSquared = vh.x * vh.x + vh.y * vh.y;
  const glm::vec3 t1 = lengthSquared > 0.0f
                           ? glm::vec3(-vh.y, vh.x, 0.0f) / std::sqrt(lengthSquared)
                           : glm::vec3(1.0f, 0.0f, 0.0f);
  const glm::vec3 t2 = glm::cross(vh, t1);
  // A point on the projected disc, warped to the visible half.
  const float r = std::sqrt(u1);
  float sinPhi, cosPhi;
  sinCos2Pi(u2, sinPhi, cosPhi);
  const float p1 = r * cosPhi;
  float p2 = r * sinPhi;
  const float s = 0.5f * (1.0f + vh.z);
  p2 = (1.0f - s) * std::sqrt(std::max(0.0f, 1.0f - p1 * p1)) + s * p2;
  // Reproject onto the hemisphere and unstretch.
  const glm::vec3 nh = p1 * t1 + p2 * t2 + std::sqrt(std::max(0.0f, 1.0f - p1 * p1 - p2 * p2)) * vh;
  return glm::normalize(glm::vec3(alpha * nh.x, alpha * nh.y, std::max(1e-7f, nh.z)));
}

}  // namespace flypath::render::ggx
