// Decimation to a budget: the budget is kept, the surface stays close to the original
// (Hausdorff distance measured and printed), the triangles go where the surface is curved,
// kept vertices are the original ones, and meshes whose topology blocks edge collapse are
// clustered instead of breaking the budget.

#include "geometry/mesh_simplify.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <tuple>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "geometry/mesh_distance.h"
#include "geometry/primitives.h"

namespace flypath::geometry {
namespace {

TriangleMesh sphere(int resolution, const glm::dvec3& centre = glm::dvec3(0.0),
                    double radius = 1.0) {
  TessellationOptions options;
  options.resolution = resolution;
  return sphereMesh(centre, radius, options, "sphere").mesh;
}

TriangleMesh finePlane(int resolution) {
  return planeMesh(glm::dvec3(0, 0, -2), glm::dvec3(0, 0, 1), 10.0, resolution, "plane").mesh;
}

// A cube of side `size` at `origin` with a normal per face (24 vertices, 12 triangles): every
// corner is a crease of three faces, which edge collapse must leave in place.
TriangleMesh hardCube(const glm::dvec3& origin, double size) {
  TriangleMesh mesh;
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      glm::dvec3 n(0.0);
      n[axis] = side ? 1.0 : -1.0;
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      const unsigned base = static_cast<unsigned>(mesh.positions.size());
      for (int corner = 0; corner < 4; ++corner) {
        glm::dvec3 p(0.0);
        p[axis] = side * size;
        p[u] = (corner == 1 || corner == 2) ? size : 0.0;
        p[v] = (corner >= 2) ? size : 0.0;
        mesh.positions.push_back(origin + p);
        mesh.normals.push_back(n);
      }
      // Counter-clockwise about n: (u, v) is right-handed with the axis for side 1.
      if (side)
        mesh.triangles.insert(mesh.triangles.end(), {glm::uvec3(base, base + 1, base + 2),
                                                     glm::uvec3(base, base + 2, base + 3)});
      else
        mesh.triangles.insert(mesh.triangles.end(), {glm::uvec3(base, base + 2, base + 1),
                                                     glm::uvec3(base, base + 3, base + 2)});
    }
  return mesh;
}

SimplifiedMeshes simplify(const std::vector<const TriangleMesh*>& meshes, std::size_t budget) {
  return simplifyMeshes(std::span<const TriangleMesh* const>(meshes), budget);
}

TEST(SimplifyMeshes, MeshesWithinTheBudgetAreUnchanged) {
  const TriangleMesh a = sphere(16), b = finePlane(4);
  const SimplifiedMeshes result = simplify({&a, &b}, a.triangleCount() + b.triangleCount());
  ASSERT_EQ(result.meshes.size(), 2u);
  EXPECT_EQ(result.meshes[0].positions, a.positions);
  EXPECT_EQ(result.meshes[0].triangles, a.triangles);
  EXPECT_EQ(result.meshes[1].triangles, b.triangles);
  EXPECT_EQ(result.outputTriangles, result.inputTriangles);
  EXPECT_EQ(result.errorEstimate, 0.0);
}

TEST(SimplifyMeshes, KeepsTheBudgetAndTheSilhouette) {
  const TriangleMesh a = sphere(120);  // 28,560 triangles
  for (std::size_t budget : {20000u, 5000u, 1000u, 200u}) {
    const SimplifiedMeshes result = simplify({&a}, budget);
    ASSERT_EQ(result.meshes.size(), 1u);
    const TriangleMesh& s = result.meshes[0];
    EXPECT_LE(s.triangleCount(), budget);
    EXPECT_GE(s.triangleCount(), budget * 9 / 10) << "the budget is used, budget " << budget;
    EXPECT_EQ(result.outputTriangles, s.triangleCount());
    EXPECT_TRUE(result.clusteredMeshes.empty());
    EXPECT_FALSE(meshProblem(s).has_value()) << *meshProblem(s);
    const double hausdorff = hausdorffDistance(a, s);
    std::printf(
        "sphere of %zu triangles to %zu: Hausdorff distance %.3g (radius 1), "
        "meshoptimizer's estimate %.3g\n",
        a.triangleCount(), s.triangleCount(), hausdorff, result.errorEstimate);
    ::testing::Test::RecordProperty("hausdorff_" + std::to_string(budget),
                                    std::to_string(hausdorff));
    // A polyhedron of n equilateral triangles inscribed in the unit sphere has edges e of
    // about sqrt(8 pi / (sqrt(3) n)) and its faces sag e^2 / 6 below the sphere: the best a
    // decimation can do. Edge collapse leaves uneven triangles; allow eight times that, and
    // at least 0.2% of the radius (the collapses work among the original's own uneven
    // triangles, long thin ones at the poles).
    const double edge = std::sqrt(8.0 * M_PI / (std::sqrt(3.0) * budget));
    EXPECT_LT(hausdorff, std::max(8.0 * edge * edge / 6.0, 0.002)) << "budget " << budget;
  }
}

TEST(SimplifyMeshes, TheBudgetGoesWhereTheSurfaceIsCurved) {
  const TriangleMesh flat = finePlane(100);  // 20,000 triangles, all in one plane
  const TriangleMesh round = sphere(100);    // 19,800 triangles
  const SimplifiedMeshes result = simplify({&flat, &round}, 4000);
  ASSERT_EQ(result.meshes.size(), 2u);
  EXPECT_LE(result.outputTriangles, 4000u);
  // A plane needs two triangles; its border vertices keep a few more.
  EXPECT_LT(result.meshes[0].triangleCount(), 400u);
  EXPECT_GT(result.meshes[1].triangleCount(), 3600u);
  // The plane is still the whole square, exactly: a one-sided distance of zero both ways.
  EXPECT_LT(hausdorffDistance(flat, result.meshes[0]), 1e-12);
  const double hausdorff = hausdorffDistance(round, result.meshes[1]);
  std::printf("plane + sphere to %zu triangles: Hausdorff distance of the sphere %.3g\n",
              result.outputTriangles, hausdorff);
  EXPECT_LT(hausdorff, 0.01);
}

TEST(SimplifyMeshes, KeptVerticesKeepTheirPositionsAndNormals) {
  const TriangleMesh a = sphere(60);
  const SimplifiedMeshes result = simplify({&a}, 1000);
  const TriangleMesh& s = result.meshes[0];
  ASSERT_EQ(s.normals.size(), s.positions.size());
  std::map<std::tuple<double, double, double>, std::vector<std::size_t>> original;
  for (std::size_t i = 0; i < a.positions.size(); ++i)
    original[{a.positions[i].x, a.positions[i].y, a.positions[i].z}].push_back(i);
  for (std::size_t i = 0; i < s.positions.size(); ++i) {
    const auto it = original.find({s.positions[i].x, s.positions[i].y, s.positions[i].z});
    ASSERT_NE(it, original.end()) << "vertex " << i << " is not an original vertex";
    bool found = false;
    // (Renormalized: the same to rounding.)
    for (std::size_t j : it->second)
      found = found || glm::length(a.normals[j] - s.normals[i]) < 1e-15;
    EXPECT_TRUE(found) << "vertex " << i << " has another normal";
  }
}

TEST(SimplifyMeshes, CreasesStaySharp) {
  // A cube's faces keep their own normals: no vertex of the result mixes two faces'.
  TessellationOptions options;
  options.resolution = 1;
  TriangleMesh cubes;
  for (int i = 0; i < 10; ++i) appendMesh(cubes, hardCube(glm::dvec3(3.0 * i, 0, 0), 1.0));
  const TriangleMesh round = sphere(60);
  const SimplifiedMeshes result = simplify({&cubes, &round}, 2000);
  EXPECT_EQ(result.meshes[0].triangleCount(), cubes.triangleCount()) << "nothing to take";
  for (const glm::dvec3& n : result.meshes[0].normals)
    EXPECT_EQ(std::abs(n.x) + std::abs(n.y) + std::abs(n.z), 1.0);
}

TEST(SimplifyMeshes, ManyLockedPartsAreClusteredToKeepTheBudget) {
  // 3000 cubes of 12 triangles whose every corner is a crease: nothing can collapse.
  TriangleMesh parts;
  for (int i = 0; i < 3000; ++i)
    appendMesh(parts, hardCube(glm::dvec3(2.0 * (i % 60), 2.0 * ((i / 60) % 50), 0), 1.0));
  const TriangleMesh round = sphere(40);
  const SimplifiedMeshes result = simplify({&round, &parts}, 2000);
  EXPECT_LE(result.outputTriangles, 2000u);
  EXPECT_EQ(result.meshes[0].triangleCount() + result.meshes[1].triangleCount(),
            result.outputTriangles);
  ASSERT_EQ(result.clusteredMeshes, std::vector<std::size_t>{1});
  EXPECT_GT(result.meshes[1].triangleCount(), 0u);
  EXPECT_FALSE(meshProblem(result.meshes[1]).has_value()) << *meshProblem(result.meshes[1]);
  // The clustered cubes still cover the block they filled, within a cell or so.
  const double hausdorff = oneSidedHausdorff(result.meshes[1], parts);
  std::printf("3000 locked cubes clustered to %zu triangles: the result is within %.3g of them\n",
              result.meshes[1].triangleCount(), hausdorff);
  EXPECT_LT(hausdorff, 10.0);
}

TEST(SimplifyMeshes, AZeroBudgetLeavesNothing) {
  const TriangleMesh a = sphere(20);
  const SimplifiedMeshes result = simplify({&a}, 0);
  ASSERT_EQ(result.meshes.size(), 1u);
  EXPECT_EQ(result.meshes[0].triangleCount(), 0u);
  EXPECT_EQ(result.outputTriangles, 0u);
}

}  // namespace
}  // namespace flypath::geometry
