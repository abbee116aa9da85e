// AOVs (render --aovs): the first hit's camera-space depth along the gaze (the nearest of a
// pixel's samples), its world-space shading normal (facing the camera) and its base colour,
// checked against scenes whose values are known exactly.

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "render/renderer.h"
#include "render_test_support.h"

namespace flypath::render {
namespace {

constexpr int kWidth = 64, kHeight = 48;

RenderOptions aovOptions(int threads = 2) {
  RenderOptions options;
  options.aovs.depth = options.aovs.normal = options.aovs.albedo = true;
  options.threads = threads;
  return options;
}

// A camera at the origin looking along +y (right +x, up +z).
path::CameraFrame camera() {
  return testing::lookAt({0, 0, 0}, {0, 1, 0});
}

TEST(Aovs, DepthNormalAndAlbedoOfAPlaneAtAKnownDistance) {
  // A wall at y = 7 facing the camera, wider than the view; its albedo is exact in float.
  scene::Scene scene = testing::emptyScene(kWidth, kHeight, 8, 2, glm::dvec3(0.3));
  scene.materials.push_back(testing::material("paint", {0.25, 0.5, 0.75}));
  scene.objects.push_back(
      testing::meshObject("wall", testing::quad({0, 7, 0}, {1, 0, 0}, {0, 0, 1}, 100.0), 0));
  scene.lights.push_back(testing::sun({0, 1, -1}, 2.0, 0.5));
  Renderer renderer(scene, aovOptions());
  const Film film = renderer.renderFrame(camera(), 50.0, 0);
  ASSERT_EQ(film.depth.size(), std::size_t(kWidth * kHeight));
  ASSERT_EQ(film.normal.size(), std::size_t(3 * kWidth * kHeight));
  ASSERT_EQ(film.albedo.size(), std::size_t(3 * kWidth * kHeight));
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const std::size_t i = std::size_t(y) * kWidth + x;
      // Embree's hit distance times the ray's gaze cosine: 7 to float rounding.
      EXPECT_NEAR(film.depth[i], 7.0f, 4e-6f) << x << ", " << y;
      // The quad's normal, x cross z = -y, faces the camera.
      EXPECT_EQ(film.normal[3 * i + 0], 0.0f) << x << ", " << y;
      EXPECT_EQ(film.normal[3 * i + 1], -1.0f) << x << ", " << y;
      EXPECT_EQ(film.normal[3 * i + 2], 0.0f) << x << ", " << y;
      EXPECT_EQ(film.albedo[3 * i + 0], 0.25f) << x << ", " << y;
      EXPECT_EQ(film.albedo[3 * i + 1], 0.5f) << x << ", " << y;
      EXPECT_EQ(film.albedo[3 * i + 2], 0.75f) << x << ", " << y;
    }
}

TEST(Aovs, SphereNormalsAndMisses) {
  // A unit sphere at depth 5 in front of an empty sky.
  scene::Scene scene = testing::emptyScene(kWidth, kHeight, 4, 1, glm::dvec3(0.3));
  scene.materials.push_back(testing::material("grey", glm::dvec3(0.5)));
  scene.objects.push_back(testing::sphereObject("ball", {0, 5, 0}, 1.0, 0));
  Renderer renderer(scene, aovOptions());
  const Film film = renderer.renderFrame(camera(), 40.0, 0);
  // The centre pixel looks at the sphere's nearest point: depth 4, normal toward the camera.
  const std::size_t centre = std::size_t(kHeight / 2) * kWidth + kWidth / 2;
  EXPECT_NEAR(film.depth[centre], 4.0f, 2e-3f);
  EXPECT_NEAR(film.normal[3 * centre + 1], -1.0f, 1e-3f);
  // A corner pixel misses: depth infinite, normal and albedo zero.
  EXPECT_EQ(film.depth[0], std::numeric_limits<float>::infinity());
  EXPECT_EQ(film.normal[0], 0.0f);
  EXPECT_EQ(film.normal[1], 0.0f);
  EXPECT_EQ(film.normal[2], 0.0f);
  EXPECT_EQ(film.albedo[0], 0.0f);
  // Every hit pixel: the normal is the sphere's at the nearest hit point of that pixel, unit.
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const std::size_t i = std::size_t(y) * kWidth + x;
      if (!std::isfinite(film.depth[i])) continue;
      const glm::dvec3 n(film.normal[3 * i], film.normal[3 * i + 1], film.normal[3 * i + 2]);
      EXPECT_NEAR(glm::length(n), 1.0, 1e-5) << x << ", " << y;
      EXPECT_LT(n.y, 0.0) << "faces the camera at " << x << ", " << y;
    }
}

TEST(Aovs, WithoutAovsTheFilmHasNone) {
  scene::Scene scene = testing::emptyScene(8, 8, 1, 0);
  Renderer renderer(scene, RenderOptions{});
  const Film film = renderer.renderFrame(camera(), 40.0, 0);
  EXPECT_TRUE(film.depth.empty());
  EXPECT_TRUE(film.normal.empty());
  EXPECT_TRUE(film.albedo.empty());
}

}  // namespace
}  // namespace flypath::render
