#include "render/material_bsdf.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "core/error.h"
#include "render/ggx.h"
#include "render/sampling_warps.h"

namespace flypath::render {

namespace {

constexpr float kPi = std::numbers::pi_v<float>;
constexpr float kCoatF0 = 0.04f;  // a dielectric of index 1.5 at normal incidence

bool inUnitRange(double value) {
  return value >= 0.0 && value <= 1.0;
}

std::string vectorText(const glm::dvec3& v) {
  return "(" + std::to_string(v.x) + ", " + std::to_string(v.y) + ", " + std::to_string(v.z) + ")";
}

}  // namespace

ShadingMaterial makeShadingMaterial(const scene::Material& material, const std::string& file) {
  const auto fail = [&](const std::string& what) {
    throw Error(SourceLoc{file, 0, 0}, "material '" + material.name + "': " + what);
  };
  for (int k = 0; k < 3; ++k) {
    if (!inUnitRange(material.color[k]))
      fail("the colour " + vectorText(material.color) +
           " has a component outside [0, 1]; albedo must lie in [0, 1]");
    if (!(std::isfinite(material.emission[k]) && material.emission[k] >= 0.0))
      fail("the emission " + vectorText(material.emission) +
           " has a negative or non-finite component; emission must be finite and >= 0");
  }
  if (!inUnitRange(material.roughness))
    fail("roughness is " + std::to_string(material.roughness) + "; it must lie in [0, 1]");
  if (!inUnitRange(material.metallic))
    fail("metallic is " + std::to_string(material.metallic) + "; it must lie in [0, 1]");

  ShadingMaterial m;
  m.emission = glm::vec3(material.emission);
  m.emits = m.emission.x > 0.0f || m.emission.y > 0.0f || m.emission.z > 0.0f;
  m.normalScale = float(material.normalScale);
  m.opacity = float(std::clamp(material.alpha, 0.0, 1.0));
  m.alphaMask = material.alphaMask;
  m.alphaCutoff = float(material.alphaCutoff);
  m.doubleSided = material.doubleSided;
  return withSurface(m, glm::vec3(material.color), float(material.roughness),
                     float(material.metallic));
}

ShadingMaterial withSurface(const ShadingMaterial& material, const glm::vec3& color,
                            float roughness, float metallic) {
  ShadingMaterial m = material;
  m.roughness = roughness;
  m.metallic = metallic;
  m.alpha = ggx::alphaFromRoughness(m.roughness);
  m.coatWeight = 1.0f - m.roughness;
  m.row = SpecularAlbedo::row(m.roughness);
  const SpecularAlbedo::Terms average = SpecularAlbedo::instance().average(m.row);
  m.coatAverage = m.coatWeight * (kCoatF0 * average.a + average.b);
  m.metalAverage = average.a + average.b;
  return withColor(m, color);
}

ShadingMaterial withColor(const ShadingMaterial& material, const glm::vec3& color) {
  ShadingMaterial m = material;
  m.color = color;
  // Kulla and Conty's tint: the Fresnel-weighted share of the energy that scatters more than
  // once, with the hemispherical average of Schlick's Fresnel F_avg = f0 + (1 - f0) / 21.
  const glm::vec3 fresnelAverage = m.color + (glm::vec3(1.0f) - m.color) / 21.0f;
  m.multipleScatterTint = fresnelAverage * fresnelAverage * m.metalAverage /
                          (glm::vec3(1.0f) - fresnelAverage * (1.0f - m.metalAverage));
  return m;
}

Bsdf::Bsdf(const ShadingMaterial& material, const glm::vec3& wo) : material_(material), wo_(wo) {
  const float muO = std::max(wo.z, 1e-6f);
  wo_.z = muO;
  if (material.coatWeight == 0.0f && material.metallic == 0.0f) {
    lambertian_ = true;
    diffuseScale_ = 1.0f / kPi;
    specularProbability_ = luminance(material.color) > 0.0f ? 0.0f : -1.0f;
    return;
  }
  const SpecularAlbedo::Terms e = SpecularAlbedo::instance().directional(material.row, muO);
  coatAlbedoO_ = material.coatWeight * (kCoatF0 * e.a + e.b);
  metalAlbedoO_ = e.a + e.b;
  const float dielectric = 1.0f - material.metallic;
  diffuseScale_ = dielectric * (1.0f - coatAlbedoO_) / (kPi * (1.0f - material.coatAverage));
  // Near a mirror E_avg -> 1 and the lobe vanishes (0/0): leave it out there.
  const float msDenominator = kPi * (1.0f - material.metalAverage);
  if (material.metallic > 0.0f && msDenominator > 1e-4f)
    msScale_ = material.metallic * material.multipleScatterTint *
               std::max(0.0f, 1.0f - metalAlbedoO_) / msDenominator;
  lambdaO_ = ggx::lambda(muO, material.alpha);

  // Lobe choice in proportion to the energy each strategy's lobes reflect toward wo.
  const float specularEnergy = dielectric * coatAlbedoO_ +
                               material.metallic * luminance(material.color * e.a + glm::vec3(e.b));
  const float diffuseEnergy = dielectric * luminance(material.color) * (1.0f - coatAlbedoO_) +
                              material.metallic * luminance(material.multipleScatterTint) *
                                  std::max(0.0f, 1.0f - metalAlbedoO_) *
                                  (msScale_ == glm::vec3(0.0f) ? 0.0f : 1.0f);
  const float total = specularEnergy + diffuseEnergy;
  specularProbability_ = total > 0.0f ? specularEnergy / total : -1.0f;
}

glm::vec3 Bsdf::evaluate(const glm::vec3& wi, float& pdf) const {
  pdf = 0.0f;
  const float muI = wi.z;
  if (muI <= 0.0f || specularProbability_ < 0.0f) return glm::vec3(0.0f);
  const ShadingMaterial& m = material_;
  if (lambertian_) {
    pdf = muI / kPi;
    return (muI / kPi) * m.color;
  }

  // Diffuse base and multiple scattering: separable in mu_o and mu_i.
  const SpecularAlbedo::Terms e = SpecularAlbedo::instance().directional(m.row, muI);
  const float coatAlbedoI = m.coatWeight * (kCoatF0 * e.a + e.b);
  const float metalAlbedoI = e.a + e.b;
  glm::vec3 result = (diffuseScale_ * (1.0f - coatAlbedoI) * muI) * m.color +
                     (std::max(0.0f, 1.0f - metalAlbedoI) * muI) * msScale_;

  // The specular lobes share D and G; with |cos_i| the 1 / (4 mu_o mu_i) loses its mu_i.
  const glm::vec3 h = glm::normalize(wo_ + wi);
  const float d = ggx::distribution(h.z, m.alpha);
  const float lambdaI = ggx::lambda(muI, m.alpha);
  const float common = d / (4.0f * wo_.z * (1.0f + lambdaO_ + lambdaI));
  const float s5 = ggx::schlickWeight(glm::dot(wo_, h));
  const float dielectric = 1.0f - m.metallic;
  const glm::vec3 fresnel =
      glm::vec3(dielectric * m.coatWeight * (kCoatF0 + (1.0f - kCoatF0) * s5)) +
      m.metallic * (m.color + (glm::vec3(1.0f) - m.color) * s5);
  result += common * fresnel;

  // The mixture pdf: visible-normal reflection G1(wo) D / (4 mu_o), or cosine.
  const float specularPdf = d / (4.0f * wo_.z * (1.0f + lambdaO_));
  pdf = specularProbability_ * specularPdf + (1.0f - specularProbability_) * muI / kPi;
  return result;
}

bool Bsdf::sample(float uLobe, float u1, float u2, Sample& out) const {
  if (specularProbability_ < 0.0f) return false;
  glm::vec3 wi;
  if (uLobe < specularProbability_) {
    const glm::vec3 h = ggx::sampleVisibleNormal(wo_, material_.alpha, u1, u2);
    wi = 2.0f * glm::dot(wo_, h) * h - wo_;
  } else {
    wi = sampleCosineHemisphere(u1, u2);
  }
  if (!(wi.z > 1e-7f)) return false;
  if (lambertian_) {
    // f cos / pdf = (c cos / pi) / (cos / pi): the colour, without dividing.
    out.wi = wi;
    out.weight = material_.color;
    out.pdf = wi.z / kPi;
    return true;
  }
  float pdf;
  const glm::vec3 f = evaluate(wi, pdf);
  if (!(pdf > 0.0f)) return false;
  out.wi = wi;
  out.weight = f / pdf;
  out.pdf = pdf;
  return true;
}

}  // namespace flypath::render
