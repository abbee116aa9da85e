// render::Renderer as an API: settings and their overrides, the film's layout, statistics,
// and the errors a bad scene or bad options produce.

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "core/error.h"
#include "render/renderer.h"
#include "render_test_support.h"

namespace flypath::render {
namespace {

std::string errorText(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

scene::Scene ballScene() {
  scene::Scene scene = testing::emptyScene(40, 30, 2, 1, {0.1, 0.2, 0.3});
  scene.materials.push_back(testing::material("grey", glm::dvec3(0.5)));
  scene.objects.push_back(testing::sphereObject("ball", {0, 0, 0}, 1.0, 0));
  scene.lights.push_back(testing::sun({0, 0, -1}, 1.0, 0.5));
  return scene;
}

const path::CameraFrame kCamera = testing::lookAt({0, -5, 0}, {0, 0, 0});

TEST(Renderer, OptionsOverrideTheSceneSettings) {
  RenderOptions options;
  options.width = 17;
  options.height = 9;
  options.samplesPerPixel = 3;
  options.maxBounces = 0;
  options.threads = 2;
  Renderer renderer(ballScene(), options);
  EXPECT_EQ(renderer.settings().width, 17);
  EXPECT_EQ(renderer.settings().height, 9);
  EXPECT_EQ(renderer.settings().samplesPerPixel, 3);
  EXPECT_EQ(renderer.settings().maxBounces, 0);
  EXPECT_EQ(renderer.settings().threads, 2);
  const Film film = renderer.renderFrame(kCamera, 40.0, 0);
  EXPECT_EQ(film.width, 17);
  EXPECT_EQ(film.height, 9);
  EXPECT_EQ(film.rgba.size(), 4u * 17u * 9u);
  const RenderStats stats = renderer.stats();
  EXPECT_EQ(stats.rays.primary, 17u * 9u * 3u);
  EXPECT_EQ(stats.rays.bounce, 0u) << "max_bounces 0: no indirect rays";
  EXPECT_GT(stats.rays.shadow, 0u);
  EXPECT_EQ(stats.spheres, 1u);
  EXPECT_EQ(stats.triangles, 0u);
  EXPECT_EQ(stats.frames, 1);
}

TEST(Renderer, AnOpaqueFilmShowsTheBackgroundWhereCameraRaysMiss) {
  const Film film = Renderer(ballScene(), RenderOptions{}).renderFrame(kCamera, 40.0, 0);
  const float* corner = film.pixel(0, 0);
  EXPECT_FLOAT_EQ(corner[0], 0.1f);
  EXPECT_FLOAT_EQ(corner[1], 0.2f);
  EXPECT_FLOAT_EQ(corner[2], 0.3f);
  EXPECT_FLOAT_EQ(corner[3], 1.0f);
  EXPECT_FLOAT_EQ(film.pixel(20, 15)[3], 1.0f);
}

TEST(Renderer, ATransparentFilmHasCoverageAlphaAndAssociatedColour) {
  RenderOptions options;
  options.transparentBackground = true;
  options.samplesPerPixel = 16;
  const Film film = Renderer(ballScene(), options).renderFrame(kCamera, 40.0, 0);
  const float* corner = film.pixel(0, 0);
  EXPECT_EQ(corner[0], 0.0f);
  EXPECT_EQ(corner[1], 0.0f);
  EXPECT_EQ(corner[2], 0.0f);
  EXPECT_EQ(corner[3], 0.0f);
  EXPECT_FLOAT_EQ(film.pixel(20, 15)[3], 1.0f);
  // Edge pixels: partial coverage, and colour that goes to 0 with it.
  int partial = 0;
  for (int y = 0; y < film.height; ++y)
    for (int x = 0; x < film.width; ++x) {
      const float* p = film.pixel(x, y);
      if (p[3] > 0.0f && p[3] < 1.0f) ++partial;
      if (p[3] == 0.0f) {
        EXPECT_EQ(p[0] + p[1] + p[2], 0.0f) << x << "," << y;
      }
    }
  EXPECT_GT(partial, 10);
}

TEST(Renderer, AnEmptySceneRendersTheBackground) {
  scene::Scene scene = testing::emptyScene(8, 8, 1, 2, {0.5, 0.5, 0.5});
  const Film film = Renderer(scene, RenderOptions{}).renderFrame(kCamera, 40.0, 0);
  for (int i = 0; i < 64; ++i) EXPECT_FLOAT_EQ(film.rgba[4 * i], 0.5f);
}

TEST(Renderer, CountsBounceRaysWhenBouncing) {
  RenderOptions options;
  options.maxBounces = 3;
  Renderer renderer(ballScene(), options);
  renderer.renderFrame(kCamera, 40.0, 0);
  renderer.renderFrame(kCamera, 40.0, 1);
  const RenderStats stats = renderer.stats();
  EXPECT_GT(stats.rays.bounce, 0u);
  EXPECT_EQ(stats.frames, 2);
  EXPECT_EQ(stats.totalRays.primary, 2u * stats.rays.primary);
  EXPECT_GT(stats.embreePeakBytes, 0u);
}

TEST(Renderer, RejectsBadOptions) {
  RenderOptions options;
  options.samplesPerPixel = 0;
  EXPECT_EQ(errorText([&] { Renderer(ballScene(), options); }),
            "render options: error: the number of samples per pixel is 0; it must be >= 1");
  options = {};
  options.maxBounces = -1;
  EXPECT_EQ(errorText([&] { Renderer(ballScene(), options); }),
            "render options: error: max bounces is -1; it must be between 0 and 1024");
  options = {};
  options.width = 0;
  EXPECT_EQ(errorText([&] { Renderer(ballScene(), options); }),
            "render options: error: the image width is 0; it must be between 1 and 32768");
}

TEST(Renderer, RejectsBadGeometryAtTheObject) {
  scene::Scene scene = ballScene();
  scene.objects[0].material = 3;
  EXPECT_EQ(errorText([&] { Renderer(scene, RenderOptions{}); }),
            "test.yaml:7:3: error: object 'ball': material index 3 is out of range; the scene "
            "has 1 materials");

  scene = ballScene();
  scene.objects.push_back(
      testing::meshObject("sheet", testing::quad({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 1.0), 0));
  scene.objects.back().mesh.positions[2].y = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(errorText([&] { Renderer(scene, RenderOptions{}); }),
            "test.yaml:7:3: error: object 'sheet': vertex 2 has a non-finite position; "
            "positions must be finite");

  scene = ballScene();
  scene.objects.back().mesh.triangles[0].y = 999;
  RenderOptions meshes;
  meshes.exactSpheres = false;
  EXPECT_EQ(errorText([&] { Renderer(scene, meshes); }).substr(0, 60),
            "test.yaml:7:3: error: object 'ball': triangle 0 refers to ve");

  scene = ballScene();
  scene.objects[0].sphere->radius = -1.0;
  EXPECT_EQ(errorText([&] { Renderer(scene, RenderOptions{}); }),
            "test.yaml:7:3: error: object 'ball': the sphere's radius is -1.000000; it must be "
            "finite and > 0");
}

TEST(Renderer, RejectsBadLights) {
  scene::Scene scene = ballScene();
  scene.lights[0].angleDegrees = 120.0;
  EXPECT_EQ(errorText([&] { Renderer(scene, RenderOptions{}); }),
            "test.yaml: error: light 0: the sun's angle is 120.000000 degrees; it must lie in "
            "[0, 90]");
  scene = ballScene();
  scene.lights[0].direction = glm::dvec3(0.0);
  EXPECT_NE(errorText([&] { Renderer(scene, RenderOptions{}); }).find("direction is zero"),
            std::string::npos);
}

TEST(Renderer, RejectsBadCameras) {
  Renderer renderer(ballScene(), RenderOptions{});
  EXPECT_EQ(errorText([&] { renderer.renderFrame(kCamera, 190.0, 0); }),
            "camera: error: the vertical field of view is 190.000000 degrees; it must lie "
            "strictly between 0 and 180");
  EXPECT_THROW(renderer.renderFrame(kCamera, 40.0, -1), Error);
}

}  // namespace
}  // namespace flypath::render
