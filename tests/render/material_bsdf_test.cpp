// render::Bsdf: roughness 1 is exactly Lambertian, energy is conserved for white materials
// (a BSDF-level white furnace), f is reciprocal, and sample() draws from the density pdf()
// reports.

#include "render/material_bsdf.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "core/error.h"
#include "render/sampler.h"
#include "render_test_support.h"

namespace flypath::render {
namespace {

constexpr double kPi = std::numbers::pi;

ShadingMaterial shading(const glm::dvec3& color, double roughness, double metallic) {
  return makeShadingMaterial(testing::material("m", color, roughness, metallic), "test.yaml");
}

glm::vec3 direction(float muO, float phi = 0.0f) {
  const float s = std::sqrt(1.0f - muO * muO);
  return {s * std::cos(phi), s * std::sin(phi), muO};
}

// The directional albedo: the mean over samples of f cos / pdf (lost samples count 0).
glm::dvec3 albedo(const ShadingMaterial& m, const glm::vec3& wo, int count = 1 << 16) {
  const Bsdf bsdf(m, wo);
  glm::dvec3 sum(0.0);
  for (int i = 0; i < count; ++i) {
    const SampleStream s(3, 0, std::uint32_t(i), 0);
    float u1, u2;
    s.get2D(Dimension::BsdfDirection, 0, 0, u1, u2);
    Bsdf::Sample sample;
    if (bsdf.sample(s.get1D(Dimension::LobeChoice, 0), u1, u2, sample))
      sum += glm::dvec3(sample.weight);
  }
  return sum / double(count);
}

TEST(Bsdf, RoughnessOneDielectricIsLambertian) {
  const glm::dvec3 color(0.2, 0.5, 0.9);
  const ShadingMaterial m = shading(color, 1.0, 0.0);
  for (float muO : {0.05f, 0.3f, 0.7f, 1.0f}) {
    const Bsdf bsdf(m, direction(muO));
    for (float muI : {0.01f, 0.2f, 0.5f, 0.99f}) {
      float pdf;
      const glm::vec3 f = bsdf.evaluate(direction(muI, 2.0f), pdf);
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(f[c], color[c] * muI / kPi, 1e-6) << "muO=" << muO << " muI=" << muI;
      EXPECT_NEAR(pdf, muI / kPi, 1e-6);
    }
  }
}

TEST(Bsdf, WhiteMaterialsReflectAllLight) {
  // A white dielectric at any roughness: its coat and its base together reflect all light
  // (the base gets what the coat leaves). A white metal: single plus multiple scattering.
  for (double metallic : {0.0, 0.5, 1.0})
    for (double roughness : {0.0, 0.1, 0.3, 0.6, 0.9, 1.0})
      for (float muO : {0.1f, 0.5f, 0.9f}) {
        const glm::dvec3 a = albedo(shading(glm::dvec3(1.0), roughness, metallic), direction(muO));
        for (int c = 0; c < 3; ++c)
          EXPECT_NEAR(a[c], 1.0, 0.02)
              << "metallic=" << metallic << " roughness=" << roughness << " muO=" << muO;
      }
}

TEST(Bsdf, ColouredMaterialsReflectLessThanWhiteOnes) {
  for (double roughness : {0.0, 0.4, 1.0}) {
    const glm::dvec3 a = albedo(shading({0.5, 0.5, 0.5}, roughness, 0.0), direction(0.7f));
    EXPECT_LT(a.x, 1.0) << roughness;
    EXPECT_GT(a.x, 0.5 - 1e-2) << roughness;  // the coat adds to the 50 % base
  }
}

TEST(Bsdf, IsReciprocal) {
  for (double roughness : {0.05, 0.3, 0.8})
    for (double metallic : {0.0, 0.3, 1.0}) {
      const ShadingMaterial m = shading({0.9, 0.4, 0.1}, roughness, metallic);
      const glm::vec3 a = direction(0.8f, 0.3f), b = direction(0.35f, 2.5f);
      float pdf;
      const glm::vec3 fab = Bsdf(m, a).evaluate(b, pdf) / b.z;
      const glm::vec3 fba = Bsdf(m, b).evaluate(a, pdf) / a.z;
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(fab[c], fba[c], 1e-4 * std::max(1.0f, fab[c]))
            << "roughness=" << roughness << " metallic=" << metallic << " c=" << c;
    }
}

TEST(Bsdf, SampleDensityMatchesPdf) {
  // E[1 / pdf] over the samples equals the solid angle of the hemisphere, 2 pi, when sample()
  // draws from pdf() (samples that leave the hemisphere count 0).
  for (double roughness : {0.1, 0.5, 1.0})
    for (double metallic : {0.0, 1.0}) {
      const ShadingMaterial m = shading({0.7, 0.7, 0.7}, roughness, metallic);
      const Bsdf bsdf(m, direction(0.6f));
      double sum = 0.0;
      constexpr int kCount = 1 << 17;
      for (int i = 0; i < kCount; ++i) {
        const SampleStream s(11, 0, std::uint32_t(i), 0);
        float u1, u2;
        s.get2D(Dimension::BsdfDirection, 0, 0, u1, u2);
        Bsdf::Sample sample;
        if (!bsdf.sample(s.get1D(Dimension::LobeChoice, 0), u1, u2, sample)) continue;
        float pdf;
        bsdf.evaluate(sample.wi, pdf);
        EXPECT_NEAR(pdf, sample.pdf, 1e-5f * pdf);
        sum += 1.0 / pdf;
      }
      if (metallic == 1.0 && roughness < 0.5) continue;  // no cosine lobe: support is a cone
      EXPECT_NEAR(sum / kCount, 2.0 * kPi, 0.05 * 2.0 * kPi)
          << "roughness=" << roughness << " metallic=" << metallic;
    }
}

TEST(Bsdf, NothingBelowTheSurface) {
  const ShadingMaterial m = shading({0.8, 0.8, 0.8}, 0.5, 0.5);
  float pdf;
  const glm::vec3 f = Bsdf(m, direction(0.5f)).evaluate({0.0f, 0.6f, -0.8f}, pdf);
  EXPECT_EQ(f, glm::vec3(0.0f));
  EXPECT_EQ(pdf, 0.0f);
}

TEST(ShadingMaterial, RejectsValuesOutsideTheirRanges) {
  try {
    shading({1.2, 0.5, 0.5}, 0.5, 0.0);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "test.yaml: error: material 'm': the colour (1.200000, 0.500000, 0.500000) has a "
              "component outside [0, 1]; albedo must lie in [0, 1]");
  }
  EXPECT_THROW(shading({0.5, 0.5, 0.5}, -0.1, 0.0), Error);
  EXPECT_THROW(shading({0.5, 0.5, 0.5}, 0.5, 1.5), Error);
  EXPECT_THROW(shading({0.5, std::nan(""), 0.5}, 0.5, 0.0), Error);
  EXPECT_THROW(
      makeShadingMaterial(testing::material("e", glm::dvec3(0.5), 0.5, 0.0, glm::dvec3(-1.0)),
                          "test.yaml"),
      Error);
}

}  // namespace
}  // namespace flypath::render
