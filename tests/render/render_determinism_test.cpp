// Deterministic sampling: a frame is bit-identical whatever the thread count, the order in
// which frames are rendered, or which Renderer (process) renders it; the seed mode decides
// whether the noise changes from frame to frame.

#include <limits>

#include <gtest/gtest.h>

#include "render/renderer.h"
#include "render_test_support.h"

namespace flypath::render {
namespace {

// Everything the tracer can do at once: exact and tessellated spheres, a plane, glossy,
// metal and emissive materials, a soft sun, a point light, a background, several bounces
// with Russian roulette, an image size that leaves partial tiles.
scene::Scene busyScene() {
  scene::Scene scene = testing::emptyScene(83, 61, 4, 5, {0.2, 0.25, 0.3});
  scene.materials = {testing::material("ground", {0.6, 0.55, 0.5}, 0.9),
                     testing::material("plastic", {0.8, 0.2, 0.1}, 0.3),
                     testing::material("gold", {1.0, 0.8, 0.3}, 0.2, 1.0),
                     testing::material("lamp", {0.0, 0.0, 0.0}, 1.0, 0.0, {4.0, 3.0, 2.0})};
  scene.objects.push_back(
      testing::meshObject("ground", testing::quad({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 30.0), 0));
  scene.objects.push_back(testing::sphereObject("ball", {0, 0, 1}, 1.0, 1));
  scene.objects.push_back(
      testing::meshObject("mesh ball", testing::uvSphere({2.2, 0.5, 0.8}, 0.8, 12, 24), 2));
  scene.objects.push_back(
      testing::meshObject("panel", testing::quad({-2, 1, 2.5}, {1, 0, 0}, {0, 0.6, 0.8}, 1.0), 3));
  scene.lights.push_back(testing::sun({0.4, 0.5, -1.0}, 2.0, 2.0));
  scene.lights.push_back(testing::pointLight({1, -2, 3}, 5.0));
  return scene;
}

const path::CameraFrame kCamera = testing::lookAt({1.5, -7, 3}, {0, 0, 0.8});

Film render(const scene::Scene& scene, int threads, int frameNumber,
            SeedMode mode = SeedMode::Animated, std::uint64_t seed = 1) {
  RenderOptions options;
  options.threads = threads;
  options.seedMode = mode;
  options.seed = seed;
  return Renderer(scene, options).renderFrame(kCamera, 45.0, frameNumber);
}

TEST(RenderDeterminism, ThreadCountDoesNotChangeAFrame) {
  const scene::Scene scene = busyScene();
  const Film one = render(scene, 1, 3);
  const Film two = render(scene, 2, 3);
  const Film five = render(scene, 5, 3);
  EXPECT_TRUE(testing::identical(one, two));
  EXPECT_TRUE(testing::identical(one, five));
  // And the frame is not trivially black: the comparison means something.
  EXPECT_GT(testing::meanChannel(one, 0, 0, 0, one.width, one.height), 0.05);
}

TEST(RenderDeterminism, RenderingTheSameFrameTwiceGivesTheSameBits) {
  const scene::Scene scene = busyScene();
  RenderOptions options;
  options.threads = 2;
  Renderer renderer(scene, options);
  const Film first = renderer.renderFrame(kCamera, 45.0, 7);
  renderer.renderFrame(kCamera, 45.0, 2);  // other frames in between leave no trace
  const Film again = renderer.renderFrame(kCamera, 45.0, 7);
  EXPECT_TRUE(testing::identical(first, again));
  // A second Renderer (as another process would build it) agrees too.
  EXPECT_TRUE(testing::identical(first, Renderer(scene, options).renderFrame(kCamera, 45.0, 7)));
}

TEST(RenderDeterminism, AFilmOfTheRightSizeIsOverwrittenWhole) {
  // A film reused from another frame (image::AsyncImageWriter::reusablePixels) holds that
  // frame's values, here NaN everywhere: every one of them is overwritten.
  const scene::Scene scene = busyScene();
  RenderOptions options;
  options.threads = 2;
  Renderer renderer(scene, options);
  const Film fresh = renderer.renderFrame(kCamera, 45.0, 4);
  Film reused;
  reused.rgba.assign(fresh.rgba.size(), std::numeric_limits<float>::quiet_NaN());
  const float* buffer = reused.rgba.data();
  renderer.renderFrame(kCamera, 45.0, 4, reused);
  EXPECT_EQ(reused.rgba.data(), buffer);  // rendered in place, not reallocated
  EXPECT_EQ(reused.width, fresh.width);
  EXPECT_EQ(reused.height, fresh.height);
  EXPECT_TRUE(testing::identical(fresh, reused));
}

TEST(RenderDeterminism, SeedModeDecidesWhetherTheNoiseMoves) {
  const scene::Scene scene = busyScene();
  EXPECT_FALSE(testing::identical(render(scene, 2, 0), render(scene, 2, 1)));
  EXPECT_TRUE(testing::identical(render(scene, 2, 0, SeedMode::Fixed),
                                 render(scene, 2, 9, SeedMode::Fixed)));
  EXPECT_FALSE(testing::identical(render(scene, 2, 0, SeedMode::Fixed, 1),
                                  render(scene, 2, 0, SeedMode::Fixed, 2)));
}

TEST(RenderDeterminism, SeedAndSeedModeDefaultToTheScene) {
  scene::Scene scene = busyScene();
  scene.render.seed = 1;
  scene.render.seedMode = SeedMode::Fixed;
  const Film fromScene = Renderer(scene, RenderOptions{}).renderFrame(kCamera, 45.0, 4);
  EXPECT_TRUE(testing::identical(fromScene, render(scene, 2, 0, SeedMode::Fixed, 1)));
}

}  // namespace
}  // namespace flypath::render
