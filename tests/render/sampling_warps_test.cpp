// render/sampling_warps.h: the polynomial sine and cosine against libm, and the warps'
// densities (mean cosine of the cosine-weighted hemisphere, the cone's extent and uniformity).

#include "render/sampling_warps.h"

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "render/sampler.h"

namespace flypath::render {
namespace {

TEST(SamplingWarps, SinCos2PiMatchesLibm) {
  double worst = 0.0;
  for (int i = 0; i < (1 << 20); ++i) {
    const float u = float(i) / float(1 << 20);
    float s, c;
    sinCos2Pi(u, s, c);
    const double angle = 2.0 * std::numbers::pi * double(u);
    worst = std::max({worst, std::abs(s - std::sin(angle)), std::abs(c - std::cos(angle))});
  }
  EXPECT_LT(worst, 4e-7);
}

TEST(SamplingWarps, OrthonormalBasisIsOrthonormal) {
  for (int i = 0; i < 1000; ++i) {
    const SampleStream r(1, 0, std::uint32_t(i), 0);
    float u, v;
    r.get2D(Dimension::BsdfDirection, 0, 0, u, v);
    const float z = 1.0f - 2.0f * u;
    float s, c;
    sinCos2Pi(v, s, c);
    const float ring = std::sqrt(std::max(0.0f, 1.0f - z * z));
    const glm::vec3 n(ring * c, ring * s, z);
    glm::vec3 t, b;
    orthonormalBasis(n, t, b);
    EXPECT_NEAR(glm::dot(t, t), 1.0f, 1e-5f) << i;
    EXPECT_NEAR(glm::dot(b, b), 1.0f, 1e-5f) << i;
    EXPECT_NEAR(glm::dot(t, b), 0.0f, 1e-5f) << i;
    EXPECT_NEAR(glm::dot(t, n), 0.0f, 1e-5f) << i;
    EXPECT_NEAR(glm::dot(b, n), 0.0f, 1e-5f) << i;
  }
}

TEST(SamplingWarps, CosineHemisphereHasMeanCosineTwoThirds) {
  double sum = 0.0;
  constexpr int kCount = 1 << 18;
  for (int i = 0; i < kCount; ++i) {
    const SampleStream r(2, 0, std::uint32_t(i), 0);
    float u, v;
    r.get2D(Dimension::BsdfDirection, 0, 0, u, v);
    const glm::vec3 w = sampleCosineHemisphere(u, v);
    ASSERT_NEAR(glm::length(w), 1.0f, 1e-5f);
    ASSERT_GE(w.z, 0.0f);
    sum += w.z;
  }
  // E[cos] = integral cos^2 / pi = 2/3; its standard deviation per sample is sqrt(1/18).
  EXPECT_NEAR(sum / kCount, 2.0 / 3.0, 5.0 * std::sqrt(1.0 / 18.0 / kCount));
}

TEST(SamplingWarps, ConeSamplesStayInsideAndFillTheCone) {
  const glm::vec3 axis = glm::normalize(glm::vec3(0.3f, -0.5f, 0.8f));
  glm::vec3 t, b;
  orthonormalBasis(axis, t, b);
  for (double halfAngle : {0.00436, 0.1, 1.0}) {
    const float oneMinusCos = float(2.0 * std::sin(0.5 * halfAngle) * std::sin(0.5 * halfAngle));
    double meanOneMinusCos = 0.0;
    constexpr int kCount = 1 << 16;
    for (int i = 0; i < kCount; ++i) {
      const SampleStream r(3, 0, std::uint32_t(i), 0);
      float u, v;
      r.get2D(Dimension::LightPosition, 0, 0, u, v);
      const glm::vec3 w = sampleCone(axis, t, b, oneMinusCos, u, v);
      ASSERT_NEAR(glm::length(w), 1.0f, 1e-5f);
      const double angle = std::atan2(double(glm::length(glm::cross(w, axis))), glm::dot(w, axis));
      ASSERT_LE(angle, halfAngle * (1.0 + 1e-4) + 1e-6) << "halfAngle=" << halfAngle;
      meanOneMinusCos += (1.0 - std::cos(angle)) / kCount;
    }
    // Uniform in solid angle: 1 - cos is uniform on [0, 1 - cos(theta_max)].
    EXPECT_NEAR(meanOneMinusCos, 0.5 * oneMinusCos, 0.02 * oneMinusCos) << halfAngle;
  }
}

}  // namespace
}  // namespace flypath::render
