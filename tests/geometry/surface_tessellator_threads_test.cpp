// The tessellation of many patches runs them in parallel (TBB); these tests prove the result
// is the serial loop's, bit for bit, whatever the number of threads: every position, normal
// and texture coordinate, the triangle order, the measured deviation, and the errors (which
// patch ran out of the triangle budget, and the budget it had left).

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include "core/error.h"
#include "geometry/nurbs_shapes.h"
#include "geometry/surface_tessellator.h"
#include "geometry_test_support.h"

namespace flypath::geometry {
namespace {

TessellationOptions withTolerance(double t) {
  TessellationOptions options;
  options.tolerance = t;
  return options;
}

// FNV-1a over the bytes of every array of the mesh and the deviation.
std::uint64_t fingerprint(const Tessellation& t) {
  std::uint64_t hash = 1469598103934665603ull;
  auto add = [&](const void* data, std::size_t bytes) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < bytes; ++i) hash = (hash ^ p[i]) * 1099511628211ull;
  };
  add(t.mesh.positions.data(), t.mesh.positions.size() * sizeof(glm::dvec3));
  add(t.mesh.normals.data(), t.mesh.normals.size() * sizeof(glm::dvec3));
  add(t.mesh.uvs.data(), t.mesh.uvs.size() * sizeof(glm::dvec2));
  add(t.mesh.triangles.data(), t.mesh.triangles.size() * sizeof(glm::uvec3));
  add(&t.maxDeviation, sizeof t.maxDeviation);
  return hash;
}

template <class T>
bool sameBits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

void expectSameBits(const Tessellation& a, const Tessellation& b, const std::string& what) {
  EXPECT_TRUE(sameBits(a.mesh.positions, b.mesh.positions)) << what;
  EXPECT_TRUE(sameBits(a.mesh.normals, b.mesh.normals)) << what;
  EXPECT_TRUE(sameBits(a.mesh.uvs, b.mesh.uvs)) << what;
  EXPECT_TRUE(sameBits(a.mesh.triangles, b.mesh.triangles)) << what;
  EXPECT_EQ(std::memcmp(&a.maxDeviation, &b.maxDeviation, sizeof(double)), 0) << what;
}

Tessellation withThreads(int threads, std::span<const spline::NurbsSurface> patches,
                         const TessellationOptions& options) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
  return tessellate(patches, options, "model");
}

struct Model {
  std::string name;
  std::vector<spline::NurbsSurface> patches;
  TessellationOptions options;
};

std::vector<Model> models() {
  TessellationOptions grid;
  grid.resolution = 9;
  return {
      {"bicubic quilt 8x8 at 1e-3", test::randomQuilt(8, 8, 42, 0.2, false, false),
       withTolerance(1e-3)},
      {"rational quilt 5x4, mixed orientation, at 1e-4",
       test::randomQuilt(5, 4, 7, 0.3, true, true), withTolerance(1e-4)},
      {"sphere in 8 patches at 1e-3", test::splitSphere(nurbsSphere(glm::dvec3(0, 0, 1), 1.0), 3),
       withTolerance(1e-3)},
      {"quilt 6x6 as a 9x9 grid", test::randomQuilt(6, 6, 5, 0.2, false, true), grid},
  };
}

TEST(SurfaceTessellatorThreads, TheSameMeshBitForBitWithOneTwoAndFourThreads) {
  for (const Model& model : models()) {
    const Tessellation one = withThreads(1, model.patches, model.options);
    ASSERT_GT(one.mesh.triangleCount(), 1000u) << model.name;
    for (int threads : {2, 4})
      expectSameBits(one, withThreads(threads, model.patches, model.options),
                     model.name + ", " + std::to_string(threads) + " threads");
  }
}

// The meshes of this test's models as FNV-1a fingerprints of their bytes (and deviation), as
// the serial loop gives them: pinned when the patches began to run in parallel (main at
// 1105fd5) and again when the deviation became geometric (rows laid out by the surface's
// normal curvature), so any change to the meshes shows here first.
// Rounding differs with FMA contraction (FLYPATH_NATIVE builds on CPUs with FMA), so such builds
// skip the comparison.
TEST(SurfaceTessellatorThreads, TheSameMeshAsTheSerialLoopBefore) {
#if defined(__FMA__)
  GTEST_SKIP() << "built with FMA contraction (-march=native): other rounding than the reference";
#endif
  const std::uint64_t expected[] = {0x2b742ea9d38696c9ull, 0xe328d56b770beb47ull,
                                    0x270e52b1ae830a80ull, 0x4b2aa88599f2cd0cull};
  const std::vector<Model> all = models();
  for (std::size_t k = 0; k < all.size(); ++k) {
    const std::uint64_t got = fingerprint(withThreads(2, all[k].patches, all[k].options));
    EXPECT_EQ(got, expected[k]) << all[k].name << std::hex << ": fingerprint 0x" << got;
  }
}

// The triangle budget runs out in the fourth patch: the error names that patch and the budget
// the three before it left, as the serial loop's did, with any number of threads.
TEST(SurfaceTessellatorThreads, BudgetErrorsNameThePatchAndTheBudgetItHadLeft) {
  const std::vector<spline::NurbsSurface> quilt = test::randomQuilt(3, 3, 11, 0.3, false, false);
  std::vector<std::size_t> counts;
  for (const spline::NurbsSurface& patch : quilt)
    counts.push_back(tessellate(patch, withTolerance(1e-4)).mesh.triangleCount());
  const std::size_t before = counts[0] + counts[1] + counts[2];
  TessellationOptions options = withTolerance(1e-4);
  options.maxTriangles = before + counts[3] / 2;
  const std::string expected =
      "quilt (patch 3): error: tessellating to the tolerance 0.0001 needs more than the limit "
      "of " +
      std::to_string(options.maxTriangles - before) + " triangles; raise the tolerance";
  for (int threads : {1, 2, 4}) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
    try {
      tessellate(quilt, options, "quilt");
      ADD_FAILURE() << "no error with " << threads << " threads";
    } catch (const Error& e) {
      EXPECT_EQ(std::string(e.what()), expected) << threads << " threads";
    }
  }
  // And a surface that is not valid is reported as the first one in order, not the first to
  // fail in time.
  std::vector<spline::NurbsSurface> broken = quilt;
  broken[5].points.pop_back();
  broken[7].points.pop_back();
  std::string first;
  for (int threads : {1, 2, 4}) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
    try {
      tessellate(broken, withTolerance(1e-3), "quilt");
      ADD_FAILURE() << "no error with " << threads << " threads";
    } catch (const Error& e) {
      if (first.empty()) first = e.what();
      EXPECT_EQ(std::string(e.what()), first) << threads << " threads";
    }
  }
  EXPECT_EQ(first.rfind("quilt (patch 5): error: the surface is not valid: ", 0), 0u) << first;
}

}  // namespace
}  // namespace flypath::geometry
