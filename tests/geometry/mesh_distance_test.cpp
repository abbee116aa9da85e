// Closest points on triangles checked against dense sampling of the triangle, the BVH against
// a brute-force search, and Hausdorff distances against shapes whose distance is known in
// closed form.

#include "geometry/mesh_distance.h"

#include <cmath>
#include <limits>
#include <random>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "geometry/primitives.h"

namespace flypath::geometry {
namespace {

glm::dvec3 randomPoint(std::mt19937_64& rng, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  return glm::dvec3(u(rng), u(rng), u(rng));
}

TriangleMesh square(double z, double x0, double side) {
  TriangleMesh mesh;
  mesh.positions = {glm::dvec3(x0, 0, z), glm::dvec3(x0 + side, 0, z),
                    glm::dvec3(x0 + side, side, z), glm::dvec3(x0, side, z)};
  mesh.triangles = {glm::uvec3(0, 1, 2), glm::uvec3(0, 2, 3)};
  return mesh;
}

TEST(ClosestPointOnTriangle, ClosedFormsOverTheFaceAndBeyondAVertexAndAnEdge) {
  const glm::dvec3 a(0, 0, 0), b(2, 0, 0), c(0, 2, 0);
  // Above the face: the foot of the perpendicular.
  const glm::dvec3 q1 = closestPointOnTriangle(glm::dvec3(0.5, 0.5, 3), a, b, c);
  EXPECT_NEAR(glm::length(q1 - glm::dvec3(0.5, 0.5, 0)), 0.0, 1e-15);
  // Beyond vertex b.
  const glm::dvec3 q2 = closestPointOnTriangle(glm::dvec3(3, -1, 1), a, b, c);
  EXPECT_NEAR(glm::length(q2 - b), 0.0, 1e-15);
  // Beyond the hypotenuse bc: the projection onto it, (1.5, 0.5).
  const glm::dvec3 q3 = closestPointOnTriangle(glm::dvec3(2, 1, -1), a, b, c);
  EXPECT_NEAR(glm::length(q3 - glm::dvec3(1.5, 0.5, 0)), 0.0, 1e-15);
}

TEST(ClosestPointOnTriangle, NoDenseSampleOfTheTriangleIsCloser) {
  std::mt19937_64 rng(13);
  const int n = 60;  // samples per edge
  for (int trial = 0; trial < 200; ++trial) {
    const glm::dvec3 a = randomPoint(rng, 1), b = randomPoint(rng, 1), c = randomPoint(rng, 1);
    const glm::dvec3 p = randomPoint(rng, 2);
    const double d = glm::length(closestPointOnTriangle(p, a, b, c) - p);
    double sampled = std::numeric_limits<double>::infinity();
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j) {
        const glm::dvec3 s = a + (double(i) / n) * (b - a) + (double(j) / n) * (c - a);
        sampled = std::min(sampled, glm::length(s - p));
      }
    // The exact distance is at most any sample's, and within the sampling pitch of the best.
    const double pitch = std::max({glm::length(b - a), glm::length(c - a)}) / n;
    EXPECT_LE(d, sampled + 1e-12) << "trial " << trial;
    EXPECT_GE(d, sampled - pitch) << "trial " << trial;
  }
}

TEST(TriangleBvh, DistancesEqualABruteForceSearch) {
  TessellationOptions options;
  options.resolution = 40;
  const TriangleMesh sphere = sphereMesh(glm::dvec3(0.3, -0.2, 0.1), 1.0, options).mesh;
  ASSERT_GT(sphere.triangles.size(), 1000u);
  const TriangleBvh bvh(sphere);
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 300; ++trial) {
    const glm::dvec3 p = randomPoint(rng, 2.5);
    double brute = std::numeric_limits<double>::infinity();
    for (const glm::uvec3& t : sphere.triangles) {
      const glm::dvec3 q = closestPointOnTriangle(p, sphere.positions[t.x], sphere.positions[t.y],
                                                  sphere.positions[t.z]);
      brute = std::min(brute, glm::length(q - p));
    }
    EXPECT_NEAR(bvh.distance(p), brute, 1e-14) << "p=" << p.x << "," << p.y << "," << p.z;
  }
}

TEST(Hausdorff, ParallelSquaresAreTheirOffsetApart) {
  EXPECT_NEAR(hausdorffDistance(square(0, 0, 1), square(0.25, 0, 1)), 0.25, 1e-15);
}

TEST(Hausdorff, ShiftedSquaresAreTheShiftApartBothWays) {
  // Every point of either square is within 0.5 of the other; their outer edges are exactly 0.5
  // away.
  EXPECT_NEAR(oneSidedHausdorff(square(0, 0, 1), square(0, 0.5, 1)), 0.5, 1e-15);
  EXPECT_NEAR(oneSidedHausdorff(square(0, 0.5, 1), square(0, 0, 1)), 0.5, 1e-15);
}

TEST(Hausdorff, OneSidedDistanceOfASmallSquareInsideALargeOneIsZero) {
  const TriangleMesh large = square(0, 0, 4), small = square(0, 1, 1);
  EXPECT_NEAR(oneSidedHausdorff(small, large), 0.0, 1e-15);
  // The small one spans x in [1, 2], y in [0, 1]: the large one's corner (4, 4) is farthest,
  // (2, 3) from the small one's corner (2, 1).
  EXPECT_NEAR(oneSidedHausdorff(large, small), std::sqrt(13.0), 1e-14);
}

TEST(Hausdorff, EmptyMeshes) {
  const TriangleMesh empty;
  EXPECT_EQ(oneSidedHausdorff(empty, square(0, 0, 1)), 0.0);
  EXPECT_TRUE(std::isinf(oneSidedHausdorff(square(0, 0, 1), empty)));
}

}  // namespace
}  // namespace flypath::geometry
