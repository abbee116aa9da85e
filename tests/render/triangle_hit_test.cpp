// render/triangle_hit.h: the hit flypath recomputes from the triangle Embree reports.

#include "render/triangle_hit.h"

#include <cstdint>
#include <random>

#include <gtest/gtest.h>

namespace {

using flypath::render::intersectTriangle;
using flypath::render::TriangleHit;

TEST(TriangleHit, AxisAlignedTriangleInClosedForm) {
  const float positions[] = {0, 0, 1, 1, 0, 1, 0, 1, 1};
  const std::uint32_t indices[] = {0, 1, 2};
  TriangleHit hit;
  ASSERT_TRUE(intersectTriangle(positions, indices, 0, glm::vec3(0.25f, 0.5f, -1.0f),
                                glm::vec3(0, 0, 1), hit));
  EXPECT_EQ(hit.t, 2.0f);
  EXPECT_EQ(hit.u, 0.25f);
  EXPECT_EQ(hit.v, 0.5f);
  // Embree's convention: Ng = (p0 - p1) x (p2 - p0) = (-1, 0, 0) x (0, 1, 0).
  EXPECT_EQ(hit.ng, glm::vec3(0, 0, -1));
}

TEST(TriangleHit, ParallelAndBackwardRaysKeepTheReportedHit) {
  const float positions[] = {0, 0, 1, 1, 0, 1, 0, 1, 1};
  const std::uint32_t indices[] = {0, 1, 2};
  TriangleHit hit{7.0f, 0.1f, 0.2f, glm::vec3(1, 2, 3)};
  EXPECT_FALSE(intersectTriangle(positions, indices, 0, glm::vec3(0.2f, 0.2f, 0.0f),
                                 glm::vec3(1, 0, 0), hit));
  EXPECT_FALSE(intersectTriangle(positions, indices, 0, glm::vec3(0.2f, 0.2f, 2.0f),
                                 glm::vec3(0, 0, 1), hit));
  EXPECT_EQ(hit.t, 7.0f);
  EXPECT_EQ(hit.ng, glm::vec3(1, 2, 3));
}

// Rays aimed at known barycentrics of random triangles (the second of two in the buffers)
// find them again: t, u and v to float rounding, and a hit just outside an edge (as a kernel
// may report one, up to rounding) is clamped onto the triangle.
TEST(TriangleHit, RecoversTheBarycentricsARayWasAimedAt) {
  std::mt19937 random(7);
  std::uniform_real_distribution<float> coordinate(-10.0f, 10.0f), unit(0.0f, 1.0f);
  for (int trial = 0; trial < 1000; ++trial) {
    float positions[18];
    for (float& p : positions) p = coordinate(random);
    const std::uint32_t indices[] = {0, 1, 2, 3, 4, 5};
    const glm::vec3 p0(positions[9], positions[10], positions[11]);
    const glm::vec3 p1(positions[12], positions[13], positions[14]);
    const glm::vec3 p2(positions[15], positions[16], positions[17]);
    const glm::vec3 normal = glm::cross(p1 - p0, p2 - p0);
    float u = unit(random), v = unit(random);
    if (u + v > 1.0f) u = 1.0f - u, v = 1.0f - v;
    const glm::dvec3 target =
        (1.0 - u - v) * glm::dvec3(p0) + double(u) * glm::dvec3(p1) + double(v) * glm::dvec3(p2);
    glm::vec3 direction =
        glm::normalize(glm::vec3(coordinate(random), coordinate(random), coordinate(random)));
    // Not grazing: the error of any intersection grows as the ray turns into the plane.
    if (std::abs(glm::dot(direction, glm::normalize(normal))) < 0.2f) continue;
    const float t = 1.0f + 20.0f * unit(random);
    const glm::vec3 origin = glm::vec3(target - double(t) * glm::dvec3(direction));
    TriangleHit hit;
    ASSERT_TRUE(intersectTriangle(positions, indices, 1, origin, direction, hit));
    EXPECT_NEAR(hit.t, t, 1e-4f * (t + 10.0f)) << trial;
    EXPECT_NEAR(hit.u, u, 1e-4f) << trial;
    EXPECT_NEAR(hit.v, v, 1e-4f) << trial;
    EXPECT_GE(hit.u, 0.0f);
    EXPECT_GE(hit.v, 0.0f);
    EXPECT_LE(hit.u + hit.v, 1.0f + 1e-7f);
    const glm::vec3 ng = glm::cross(p0 - p1, p2 - p0);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(hit.ng[k], ng[k], 1e-5f * glm::length(ng)) << trial;
  }
}

}  // namespace
