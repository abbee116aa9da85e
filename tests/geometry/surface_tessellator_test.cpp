#include "geometry/surface_tessellator.h"

#include <cmath>
#include <cstdio>
#include <map>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "core/error.h"
#include "geometry/mesh_welding.h"
#include "geometry/nurbs_shapes.h"
#include "geometry_test_support.h"

namespace flypath::geometry {
namespace {

TessellationOptions tolerance(double t) {
  TessellationOptions options;
  options.tolerance = t;
  return options;
}

TessellationOptions resolution(int r) {
  TessellationOptions options;
  options.resolution = r;
  return options;
}

// Every vertex of the tessellated NURBS sphere lies on the sphere (it is exact), every normal
// points straight out, and the mesh is closed.
TEST(SurfaceTessellator, SphereVerticesLieOnTheSphereAndNormalsPointOutward) {
  const glm::dvec3 center(1.5, -2.0, 0.25);
  const double radius = 2.5;
  const spline::NurbsSurface sphere = nurbsSphere(center, radius);
  for (double tol : {1e-2, 1e-3, 1e-4}) {
    const Tessellation t = tessellate(sphere, tolerance(tol), "sphere");
    ASSERT_FALSE(meshProblem(t.mesh)) << *meshProblem(t.mesh);
    for (std::size_t i = 0; i < t.mesh.positions.size(); ++i) {
      const glm::dvec3 radial = t.mesh.positions[i] - center;
      EXPECT_NEAR(glm::length(radial), radius, 1e-9 * radius) << "tol=" << tol << " vertex " << i;
      EXPECT_GT(glm::dot(t.mesh.normals[i], radial / radius), 1.0 - 1e-9)
          << "tol=" << tol << " vertex " << i;
    }
    // The winding agrees with the normals: every face normal points out too.
    for (const glm::uvec3& tri : t.mesh.triangles) {
      const glm::dvec3 a = t.mesh.positions[tri.x], b = t.mesh.positions[tri.y],
                       c = t.mesh.positions[tri.z];
      EXPECT_GT(glm::dot(glm::cross(b - a, c - a), (a + b + c) / 3.0 - center), 0.0);
    }
    const EdgeTopology topology = edgeTopology(t.mesh);
    EXPECT_TRUE(topology.boundaryEdges.empty()) << "tol=" << tol;
    EXPECT_EQ(topology.nonManifoldEdges, 0u);
    EXPECT_EQ(topology.misorientedEdges, 0u);
    EXPECT_LE(t.maxDeviation, tol);
    // Exactly: the deepest point of every triangle, whole (closed form, not the samples).
    EXPECT_LE(test::sphereDeviation(t.mesh, center, radius), tol) << "tol=" << tol;
  }
}

// The rational sphere gets about the triangles its shape needs, not those its uneven
// parameterization would ask for: issue 15's R = 2.5 at 1e-3 had 68,976 triangles when the
// deviation was taken at equal parameters (counting the parameters' slip); a UV sphere of
// equal angles needs about 25,000 at that tolerance, rows shortened towards the poles fewer.
TEST(SurfaceTessellator, RationalSphereGetsTheTrianglesItsShapeNeeds) {
  const glm::dvec3 center(0.0);
  const double radius = 2.5;
  const Tessellation t = tessellate(nurbsSphere(center, radius), tolerance(1e-3), "sphere");
  std::printf("R = 2.5 sphere at 1e-3: %zu triangles\n", t.mesh.triangles.size());
  EXPECT_LE(t.mesh.triangles.size(), 25'000u);
  EXPECT_LE(test::sphereDeviation(t.mesh, center, radius), 1e-3);
  EXPECT_GT(test::sphereDeviation(t.mesh, center, radius), 0.5e-3);  // not needlessly fine
}

// The measured deviation (edge midpoints and centroids against the exact surface) stays
// within the tolerance on random patches: Bezier and multi-span, polynomial and rational.
TEST(SurfaceTessellator, DeviationStaysWithinToleranceOnRandomPatches) {
  for (std::uint32_t seed = 1; seed <= 12; ++seed) {
    const bool rational = seed % 2 == 0;
    const int order = seed % 3 == 0 ? 3 : 4;
    const int count = seed % 4 == 0 ? order : order + 3;
    const spline::NurbsSurface patch = test::randomPatch(seed, order, count, rational);
    for (double tol : {1e-2, 1e-3, 1e-4}) {
      const Tessellation t = tessellate(patch, tolerance(tol));
      ASSERT_FALSE(meshProblem(t.mesh)) << *meshProblem(t.mesh);
      EXPECT_LE(t.maxDeviation, tol) << "seed=" << seed << " tol=" << tol;
      // Up to 1500 triangles spread over the mesh (the search costs about 4,500
      // evaluations per triangle): each within the tolerance, and the tessellator's figure
      // for each the one the search finds.
      const std::size_t stride = std::max<std::size_t>(1, t.mesh.triangles.size() / 1500);
      auto reported = [&](const glm::dvec3(&p)[3], const glm::dvec2(&q)[3]) {
        return triangleDeviation(patch, p, q);
      };
      const test::DeviationCheck check = test::checkDeviation(patch, t.mesh, stride, reported);
      EXPECT_LE(check.worst, tol) << "seed=" << seed << " tol=" << tol;
      // Both figures are distances to points of the surface, so upper bounds of the true
      // distance; they agree to 2% of the tolerance.
      EXPECT_LE(check.largestDisagreement, 0.02 * tol) << "seed=" << seed << " tol=" << tol;
    }
  }
}

TEST(SurfaceTessellator, TriangleCountFallsAsTheToleranceGrows) {
  std::vector<spline::NurbsSurface> shapes = {
      nurbsSphere(glm::dvec3(0.0), 1.0), nurbsTorus(glm::dvec3(0.0), 1.0, 0.3),
      test::randomPatch(7, 4, 7, false), test::randomPatch(8, 4, 7, true)};
  for (std::size_t k = 0; k < shapes.size(); ++k) {
    std::size_t previous = 0;
    for (double tol : {1e-4, 1e-3, 1e-2, 1e-1}) {
      const std::size_t count = tessellate(shapes[k], tolerance(tol)).mesh.triangleCount();
      if (previous > 0) {
        EXPECT_LT(count, previous) << "shape " << k << " tol=" << tol;
      }
      previous = count;
    }
  }
}

// Flat regions get few triangles, curved regions many: a terrain flat on one half and
// bumpy on the other.
TEST(SurfaceTessellator, FlatRegionsGetFewTrianglesCurvedRegionsMany) {
  const int n = 16;
  std::vector<double> heights(n * n, 0.0);
  for (int i = n / 2; i < n; ++i)
    for (int k = 0; k < n; ++k) heights[i * n + k] = 0.2 * std::sin(1.7 * i) * std::cos(2.3 * k);
  const spline::NurbsSurface terrain =
      bicubicTerrain(heights, n, n, glm::dvec3(0.0), glm::dvec2(1.0, 1.0));
  const Tessellation t = tessellate(terrain, tolerance(1e-3));
  int flat = 0, curved = 0, middle = 0;
  for (const glm::uvec3& tri : t.mesh.triangles) {
    const double x =
        (t.mesh.positions[tri.x].x + t.mesh.positions[tri.y].x + t.mesh.positions[tri.z].x) / 3.0;
    ++(x < 0.25 ? flat : x > 0.6 ? curved : middle);
  }
  EXPECT_GT(curved, 10 * flat) << "flat=" << flat << " curved=" << curved;
  EXPECT_LE(test::measuredDeviation(terrain, t.mesh), 1e-3);

  // A planar bicubic patch with evenly spaced control points is two triangles.
  std::vector<double> zero(16, 0.0);
  const Tessellation plane = tessellate(
      bicubicTerrain(zero, 4, 4, glm::dvec3(0.0), glm::dvec2(2.0, 1.0)), tolerance(1e-6));
  EXPECT_EQ(plane.mesh.triangleCount(), 2u);
  EXPECT_LT(plane.maxDeviation, 1e-12);
}

// A patch that is only C0 across its knot line u = 1 (order `order` in u, the knot repeated
// order - 1 times): two sheets meeting at a right angle along x = 1, flat (order 2) or bent
// along v (order 3).
spline::NurbsSurface creasedPatch(int order) {
  spline::NurbsSurface patch;
  patch.orderU = order;
  patch.orderV = 3;
  patch.knotsV = {0, 0, 0, 1, 1, 1};
  patch.countV = 3;
  if (order == 2) {
    patch.knotsU = {0, 0, 1, 2, 2};
    patch.countU = 3;
    for (double x : {0.0, 1.0, 2.0})
      for (double y : {0.0, 0.5, 1.0}) patch.points.push_back({x, y, x <= 1.0 ? x : 2.0 - x});
  } else {
    patch.knotsU = {0, 0, 0, 1, 1, 2, 2, 2};
    patch.countU = 5;
    for (double x : {0.0, 0.5, 1.0, 1.5, 2.0})
      for (double y : {0.0, 0.5, 1.0})
        patch.points.push_back({x, y, (x <= 1.0 ? x : 2.0 - x) + 0.3 * (y == 0.5)});
  }
  return patch;
}

// Issue 15: a C0 knot line inside a patch gets split vertices, each side's triangles with
// the normals of their own side (a crease of 90 degrees; on the flat roof the normals are
// exactly the planes'), at bitwise the same positions, so the surface stays closed across it.
TEST(SurfaceTessellator, CreaseVerticesGetTheNormalOfEachSide) {
  for (int order : {2, 3})
    for (const TessellationOptions& options : {tolerance(1e-3), resolution(6)}) {
      const spline::NurbsSurface patch = creasedPatch(order);
      const Tessellation t = tessellate(patch, options, "roof");
      ASSERT_FALSE(meshProblem(t.mesh)) << *meshProblem(t.mesh);
      std::size_t onRidge = 0;
      std::map<double, int> ridgeCopies;  // y of a ridge position -> its vertices
      for (std::size_t i = 0; i < t.mesh.positions.size(); ++i)
        if (t.mesh.positions[i].x == 1.0) {
          ++onRidge;
          ++ridgeCopies[t.mesh.positions[i].y];
        }
      ASSERT_GE(ridgeCopies.size(), 2u);
      for (const auto& [y, copies] : ridgeCopies)
        EXPECT_EQ(copies, 2) << "order " << order << " y " << y;
      for (const glm::uvec3& tri : t.mesh.triangles) {
        const glm::dvec3 a = t.mesh.positions[tri.x], b = t.mesh.positions[tri.y],
                         c = t.mesh.positions[tri.z];
        const glm::dvec3 face = glm::normalize(glm::cross(b - a, c - a));
        const double side = (a.x + b.x + c.x) / 3.0 < 1.0 ? -1.0 : 1.0;
        EXPECT_GT(face.x * side, 0.0);
        for (unsigned vertex : {tri.x, tri.y, tri.z}) {
          const glm::dvec3 n = t.mesh.normals[vertex];
          EXPECT_GT(n.x * side, 0.3) << "order " << order << " vertex " << vertex;
          if (order == 2) {
            EXPECT_NEAR(glm::dot(n, face), 1.0, 1e-12) << "vertex " << vertex;
          }
        }
      }
      // Closed across the crease: the only boundary edges are on the rim.
      for (const MeshEdge& edge : edgeTopology(t.mesh).boundaryEdges) {
        const glm::dvec3 a = t.mesh.positions[edge.a], b = t.mesh.positions[edge.b];
        EXPECT_FALSE(a.x == 1.0 && b.x == 1.0) << "a boundary edge along the crease";
      }
      EXPECT_LE(t.maxDeviation, options.tolerance > 0 ? options.tolerance : 1.0);
    }
}

// A smooth surface whose knots are crease knots (the rational sphere's double knots: C0 in
// its parameters, smooth in shape) gets no split vertices: vertices at one position have one
// normal.
TEST(SurfaceTessellator, SmoothSurfacesWithDoubleKnotsAreNotSplit) {
  const spline::NurbsSurface sphere = nurbsSphere(glm::dvec3(0.0), 1.0);
  const Tessellation t = tessellate(sphere, tolerance(1e-3), "sphere");
  const std::vector<unsigned> classes = positionClasses(t.mesh);
  for (std::size_t i = 0; i < classes.size(); ++i)
    EXPECT_LE(glm::length(t.mesh.normals[i] - t.mesh.normals[classes[i]]), 1e-9) << i;
}

// Patches that share boundary curves, in all orientations, come out watertight where they
// join: the only boundary edges are on the outer rim of the quilt.
TEST(SurfaceTessellator, MultiPatchModelHasNoBoundaryEdgesWhereItsPatchesJoin) {
  for (std::uint32_t seed = 1; seed <= 4; ++seed)
    for (double tol : {1e-2, 1e-3}) {
      const std::vector<spline::NurbsSurface> quilt =
          test::randomQuilt(4, 3, seed, 0.3, seed % 2 == 0, true);
      const Tessellation t = tessellate(quilt, tolerance(tol), "quilt");
      ASSERT_FALSE(meshProblem(t.mesh)) << *meshProblem(t.mesh);
      const EdgeTopology topology = edgeTopology(t.mesh);
      EXPECT_EQ(topology.nonManifoldEdges, 0u) << "seed=" << seed;
      EXPECT_EQ(topology.misorientedEdges, 0u) << "seed=" << seed;
      ASSERT_FALSE(topology.boundaryEdges.empty());
      for (const MeshEdge& e : topology.boundaryEdges) {
        const glm::dvec3 a = t.mesh.positions[e.a], b = t.mesh.positions[e.b];
        auto onRim = [](const glm::dvec3& p) {
          const double e = 1e-12;
          return p.x < e || p.x > 1.0 - e || p.y < e || p.y > 1.0 - e;
        };
        EXPECT_TRUE(onRim(a) && onRim(b))
            << "seed=" << seed << " tol=" << tol << " edge (" << a.x << ", " << a.y << ", " << a.z
            << ") - (" << b.x << ", " << b.y << ", " << b.z << ")";
      }
      EXPECT_LE(t.maxDeviation, tol);
    }
}

// The sphere cut into its 8 Bezier patches, each reparameterized at random, is closed.
TEST(SurfaceTessellator, SphereFromEightPatchesIsClosed) {
  const spline::NurbsSurface sphere = nurbsSphere(glm::dvec3(0.0, 0.0, 1.0), 1.0);
  for (std::uint32_t seed = 1; seed <= 6; ++seed) {
    const Tessellation t = tessellate(test::splitSphere(sphere, seed), tolerance(1e-3), "sphere");
    ASSERT_FALSE(meshProblem(t.mesh)) << *meshProblem(t.mesh);
    const EdgeTopology topology = edgeTopology(t.mesh);
    EXPECT_TRUE(topology.boundaryEdges.empty())
        << "seed=" << seed << ": " << topology.boundaryEdges.size() << " boundary edges";
    EXPECT_EQ(topology.nonManifoldEdges, 0u);
    EXPECT_EQ(topology.misorientedEdges, 0u);
    for (const glm::dvec3& p : t.mesh.positions)
      EXPECT_NEAR(glm::length(p - glm::dvec3(0.0, 0.0, 1.0)), 1.0, 1e-9);
  }
}

TEST(SurfaceTessellator, TorusAndVaseAreClosedWhereTheyShouldBe) {
  const Tessellation torus = tessellate(nurbsTorus(glm::dvec3(0.0), 2.0, 0.5), tolerance(1e-3));
  EXPECT_TRUE(edgeTopology(torus.mesh).boundaryEdges.empty());
  EXPECT_LE(torus.maxDeviation, 1e-3);
  // The vase is closed at its base (a pole on the axis) and open at the lip, z = height.
  const spline::NurbsSurface vase =
      revolve(vaseProfile(2.0, 0.5), glm::dvec3(0.0), glm::dvec3(0.0, 0.0, 1.0));
  const Tessellation t = tessellate(vase, tolerance(1e-3), "vase");
  ASSERT_FALSE(meshProblem(t.mesh)) << *meshProblem(t.mesh);
  const EdgeTopology topology = edgeTopology(t.mesh);
  ASSERT_FALSE(topology.boundaryEdges.empty());
  for (const MeshEdge& e : topology.boundaryEdges) {
    EXPECT_NEAR(t.mesh.positions[e.a].z, 2.0, 1e-12);
    EXPECT_NEAR(t.mesh.positions[e.b].z, 2.0, 1e-12);
  }
  EXPECT_LE(test::measuredDeviation(vase, t.mesh), 1e-3);
  // The base's normals point down, out of the vase.
  for (std::size_t i = 0; i < t.mesh.positions.size(); ++i)
    if (t.mesh.positions[i].z == 0.0 && glm::length(glm::dvec2(t.mesh.positions[i])) < 0.3) {
      EXPECT_LT(t.mesh.normals[i].z, -0.999) << "vertex " << i;
    }
}

TEST(SurfaceTessellator, TextureCoordinatesAreTheNormalizedParameters) {
  const spline::NurbsSurface patch = test::randomPatch(3, 4, 6, true);
  const Tessellation t = tessellate(patch, tolerance(1e-3));
  bool origin = false, far = false;
  const spline::ParamRange du = patch.domainU(), dv = patch.domainV();
  for (std::size_t i = 0; i < t.mesh.uvs.size(); ++i) {
    const glm::dvec2 uv = t.mesh.uvs[i];
    ASSERT_GE(uv.x, 0.0);
    ASSERT_LE(uv.x, 1.0);
    ASSERT_GE(uv.y, 0.0);
    ASSERT_LE(uv.y, 1.0);
    origin = origin || (uv.x == 0.0 && uv.y == 0.0);
    far = far || (uv.x == 1.0 && uv.y == 1.0);
    const glm::dvec3 exact =
        spline::evaluate(patch, du.begin + uv.x * du.length(), dv.begin + uv.y * dv.length());
    EXPECT_LT(glm::length(exact - t.mesh.positions[i]), 1e-12) << "vertex " << i;
  }
  EXPECT_TRUE(origin && far);
}

TEST(SurfaceTessellator, FixedResolutionGivesAGrid) {
  const spline::NurbsSurface patch = test::randomPatch(5, 4, 4, false);
  const Tessellation t = tessellate(patch, resolution(8));
  EXPECT_EQ(t.mesh.triangleCount(), 2u * 8 * 8);
  EXPECT_EQ(t.mesh.vertexCount(), 9u * 9);
  for (const glm::dvec2& uv : t.mesh.uvs) {
    EXPECT_NEAR(uv.x * 8, std::round(uv.x * 8), 1e-12);
    EXPECT_NEAR(uv.y * 8, std::round(uv.y * 8), 1e-12);
  }
  EXPECT_NEAR(t.maxDeviation, test::measuredDeviation(patch, t.mesh), 1e-9 * t.maxDeviation);
  // The sphere: 16 x 16 cells; at each pole the 16 triangles that collapse are dropped.
  const Tessellation sphere = tessellate(nurbsSphere(glm::dvec3(0.0), 1.0), resolution(16));
  EXPECT_EQ(sphere.mesh.triangleCount(), 2u * 16 * 16 - 2 * 16);
  EXPECT_TRUE(edgeTopology(sphere.mesh).boundaryEdges.empty());
}

TEST(SurfaceTessellator, UnusableRequestsAreErrors) {
  const spline::NurbsSurface patch = test::randomPatch(5, 4, 4, false);
  auto message = [&](const TessellationOptions& options) {
    try {
      tessellate(patch, options, "patch");
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message(resolution(1000000)),
            "patch: error: the resolution 1000000 gives 2e+12 triangles, more than the limit of "
            "20000000; lower the resolution");
  EXPECT_EQ(message(tolerance(1e-15)),
            "patch: error: the tolerance 1e-15 is below what double precision resolves on a "
            "surface of size 1.51402; the tolerance must be at least 1.51402e-12");
  TessellationOptions small = tolerance(1e-6);
  small.maxTriangles = 1000;
  EXPECT_EQ(message(small),
            "patch: error: tessellating to the tolerance 1e-06 needs more than the limit of 1000 "
            "triangles; raise the tolerance");
  EXPECT_EQ(message(TessellationOptions{}),
            "patch: error: give either a tolerance (adaptive) or a resolution (fixed grid), not "
            "neither");
  TessellationOptions both = tolerance(1e-3);
  both.resolution = 4;
  EXPECT_EQ(message(both),
            "patch: error: give either a tolerance (adaptive) or a resolution (fixed grid), not "
            "both");
  EXPECT_EQ(message(tolerance(std::nan(""))),
            "patch: error: the tolerance is nan; it must be finite and > 0");

  spline::NurbsSurface broken = patch;
  broken.points.pop_back();
  EXPECT_THROW(tessellate(broken, tolerance(1e-3)), Error);
}

}  // namespace
}  // namespace flypath::geometry
