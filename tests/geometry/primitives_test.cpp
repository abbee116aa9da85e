#include "geometry/primitives.h"

#include <cmath>
#include <random>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "core/error.h"
#include "geometry/mesh_welding.h"

namespace flypath::geometry {
namespace {

TessellationOptions toleranceOptions(double t) {
  TessellationOptions options;
  options.tolerance = t;
  return options;
}

TEST(Primitives, SphereMeshStaysWithinTheTolerance) {
  const glm::dvec3 center(-1.0, 2.0, 0.5);
  const double radius = 3.0;
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::size_t previous = 0;
  for (double tol : {1e-1, 1e-2, 1e-3}) {
    const Tessellation t = sphereMesh(center, radius, toleranceOptions(tol), "ball");
    ASSERT_FALSE(meshProblem(t.mesh)) << *meshProblem(t.mesh);
    EXPECT_LE(t.maxDeviation, tol);
    EXPECT_GT(t.maxDeviation, 0.5 * tol) << "not much finer than needed";
    EXPECT_GT(t.mesh.triangleCount(), previous);
    previous = t.mesh.triangleCount();
    for (std::size_t i = 0; i < t.mesh.vertexCount(); ++i) {
      EXPECT_NEAR(glm::length(t.mesh.positions[i] - center), radius, 1e-12 * radius);
      EXPECT_NEAR(glm::dot(t.mesh.normals[i], (t.mesh.positions[i] - center) / radius), 1.0, 1e-12);
    }
    // Random points of every triangle lie within the tolerance of the sphere.
    double worst = 0.0;
    for (const glm::uvec3& tri : t.mesh.triangles) {
      double a = unit(random), b = unit(random);
      if (a + b > 1.0) a = 1.0 - a, b = 1.0 - b;
      const glm::dvec3 p = t.mesh.positions[tri.x] +
                           a * (t.mesh.positions[tri.y] - t.mesh.positions[tri.x]) +
                           b * (t.mesh.positions[tri.z] - t.mesh.positions[tri.x]);
      worst = std::max(worst, radius - glm::length(p - center));
    }
    EXPECT_LE(worst, t.maxDeviation);
    const EdgeTopology topology = edgeTopology(t.mesh);
    EXPECT_TRUE(topology.boundaryEdges.empty());
    EXPECT_EQ(topology.misorientedEdges, 0u);
  }
}

TEST(Primitives, SphereMeshAtAFixedResolution) {
  TessellationOptions options;
  options.resolution = 8;
  const Tessellation t = sphereMesh(glm::dvec3(0.0), 1.0, options);
  EXPECT_EQ(t.mesh.triangleCount(), 2u * 8 * 7);  // 8 around, 8 bands, the poles as fans
  EXPECT_THROW(sphereMesh(glm::dvec3(0.0), -1.0, options), Error);
  options.resolution = 100000;
  EXPECT_THROW(sphereMesh(glm::dvec3(0.0), 1.0, options), Error);
}

TEST(Primitives, PlaneMeshIsASquareFacingItsNormal) {
  const glm::dvec3 normal = glm::normalize(glm::dvec3(1.0, -2.0, 0.5));
  const Tessellation t = planeMesh(glm::dvec3(1, 2, 3), 2.0 * normal, 4.0, 1, "floor");
  ASSERT_FALSE(meshProblem(t.mesh));
  EXPECT_EQ(t.mesh.triangleCount(), 2u);
  EXPECT_EQ(t.maxDeviation, 0.0);
  for (const glm::dvec3& p : t.mesh.positions) {
    EXPECT_NEAR(glm::dot(p - glm::dvec3(1, 2, 3), normal), 0.0, 1e-12);
    EXPECT_NEAR(glm::length(p - glm::dvec3(1, 2, 3)), 2.0 * std::sqrt(2.0), 1e-12);
  }
  for (const glm::uvec3& tri : t.mesh.triangles) {
    const glm::dvec3 face = glm::cross(t.mesh.positions[tri.y] - t.mesh.positions[tri.x],
                                       t.mesh.positions[tri.z] - t.mesh.positions[tri.x]);
    EXPECT_NEAR(glm::dot(glm::normalize(face), normal), 1.0, 1e-12);
  }
  EXPECT_EQ(planeMesh(glm::dvec3(0.0), glm::dvec3(0, 0, 1), 1.0, 4).mesh.triangleCount(), 32u);
  EXPECT_THROW(planeMesh(glm::dvec3(0.0), glm::dvec3(0.0), 1.0), Error);
  EXPECT_THROW(planeMesh(glm::dvec3(0.0), glm::dvec3(0, 0, 1), 0.0), Error);
}

TEST(Primitives, OrthonormalBasisIsRightHanded) {
  std::mt19937 random(3);
  std::normal_distribution<double> gauss;
  for (int k = 0; k < 1000; ++k) {
    glm::dvec3 n(gauss(random), gauss(random), gauss(random));
    if (k == 0) n = glm::dvec3(0, 0, -1);
    n = glm::normalize(n);
    glm::dvec3 t1, t2;
    orthonormalBasis(n, t1, t2);
    EXPECT_NEAR(glm::length(t1), 1.0, 1e-12);
    EXPECT_NEAR(glm::dot(t1, t2), 0.0, 1e-12);
    EXPECT_NEAR(glm::length(glm::cross(t1, t2) - n), 0.0, 1e-12) << "k=" << k;
  }
}

}  // namespace
}  // namespace flypath::geometry
