// The page's data built in process: cameras exactly as sampled (through the JSON text), the
// packed meshes aligned and decoding to the decimated triangles within the quantization, and
// normals that the page's normal matrix turns back into the world's.

#include "viewer/view_data.h"

#include <cmath>
#include <cstring>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "geometry/primitives.h"
#include "path/path_test_support.h"

namespace flypath::viewer {
namespace {

struct Fixture {
  path::CameraPath path = path::testing::makePath(path::testing::bezierArcCurve(), 49);
  path::SampledPath sampled;
  geometry::TriangleMesh ball, ground;
  ViewInput input;

  Fixture() {
    path.camera.fovYDegrees = 35.0;
    sampled = path::samplePath(path);
    geometry::TessellationOptions options;
    options.resolution = 48;
    ball = geometry::sphereMesh(glm::dvec3(1, 2, 3), 1.5, options).mesh;
    ground = geometry::planeMesh(glm::dvec3(0, 0, -1), glm::dvec3(0, 0, 1), 40.0, 8).mesh;
    input.pathFile = "arc.yaml";
    input.sceneFile = "scene.yaml";
    input.path = &path;
    input.sampled = &sampled;
    input.objects = {{"ball", &ball, glm::dvec3(0.8, 0.2, 0.1), glm::dvec3(0.0)},
                     {"ground", &ground, glm::dvec3(0.5), glm::dvec3(0.0)}};
  }
};

TEST(ViewData, FramesAreTheSampledCamerasExactly) {
  Fixture f;
  const ViewData data = buildViewData(f.input, ViewOptions{});
  const nlohmann::json json = nlohmann::json::parse(data.json);
  ASSERT_EQ(json["frames"].size(), f.sampled.frames.size());
  for (std::size_t i = 0; i < f.sampled.frames.size(); ++i) {
    const path::CameraFrame& c = f.sampled.frames[i];
    const nlohmann::json& j = json["frames"][i];
    EXPECT_EQ(j["frame"], c.frame);
    EXPECT_EQ(double(j["time"]), c.timeSeconds);
    EXPECT_EQ(double(j["fov"]), 35.0);
    for (int k = 0; k < 3; ++k) {
      // Shortest round-trip doubles: bit for bit.
      EXPECT_EQ(double(j["position"][k]), c.position[k]) << "frame " << i;
      EXPECT_EQ(double(j["gaze"][k]), c.gaze[k]) << "frame " << i;
      EXPECT_EQ(double(j["up"][k]), c.up[k]) << "frame " << i;
    }
  }
  EXPECT_EQ(json["controlPoints"].size(), 4u);
  EXPECT_EQ(json["weights"], nlohmann::json::array({1.0, 1.0, 1.0, 1.0}));
  EXPECT_TRUE(json["knots"].empty()) << "a Bezier curve is one piece";
}

TEST(ViewData, MeshesArePackedAlignedAndDecodeWithinTheQuantization) {
  Fixture f;
  ViewOptions options;
  options.maxTriangles = 1500;
  const ViewData data = buildViewData(f.input, options);
  EXPECT_LE(data.outputTriangles, 1500u);
  EXPECT_EQ(data.inputTriangles, f.ball.triangleCount() + f.ground.triangleCount());
  const nlohmann::json json = nlohmann::json::parse(data.json);
  const nlohmann::json& ball = json["scene"]["objects"][0];
  EXPECT_EQ(ball["name"], "ball");
  const std::size_t vertices = ball["vertices"], triangles = ball["triangles"];
  for (const char* array : {"positions", "normals", "indices"})
    EXPECT_EQ(std::size_t(ball[array]["offset"]) % 4, 0u) << array;
  EXPECT_EQ(ball["indices"]["bits"], 16);
  const auto u16 = [&](std::size_t at) {
    return std::uint16_t(data.meshBytes.at(at) | (data.meshBytes.at(at + 1) << 8));
  };
  glm::dvec3 lo, extent;
  for (int k = 0; k < 3; ++k) {
    lo[k] = ball["lo"][k];
    extent[k] = ball["extent"][k];
  }
  // Every decoded vertex is on the sphere, to the quantization step.
  const double step = std::max({extent.x, extent.y, extent.z}) / 65535.0;
  for (std::size_t i = 0; i < vertices; ++i) {
    glm::dvec3 p, n;
    for (int k = 0; k < 3; ++k) {
      p[k] = lo[k] +
             extent[k] * u16(std::size_t(ball["positions"]["offset"]) + 2 * (3 * i + k)) / 65535.0;
      n[k] = static_cast<std::int8_t>(
                 data.meshBytes.at(std::size_t(ball["normals"]["offset"]) + 3 * i + k)) /
             127.0;
    }
    EXPECT_NEAR(glm::length(p - glm::dvec3(1, 2, 3)), 1.5, step) << "vertex " << i;
    // The page's normal matrix is the inverse transpose of the box's scale.
    const glm::dvec3 world = glm::normalize(n / extent);
    EXPECT_GT(glm::dot(world, glm::normalize(p - glm::dvec3(1, 2, 3))), 0.99) << "vertex " << i;
  }
  for (std::size_t i = 0; i < 3 * triangles; ++i)
    EXPECT_LT(u16(std::size_t(ball["indices"]["offset"]) + 2 * i), vertices);
}

TEST(ViewData, WithoutASceneThereAreNoMeshes) {
  Fixture f;
  f.input.sceneFile.clear();
  f.input.objects.clear();
  const ViewData data = buildViewData(f.input, ViewOptions{});
  EXPECT_TRUE(nlohmann::json::parse(data.json)["scene"].is_null());
  EXPECT_TRUE(data.meshBytes.empty());
}

}  // namespace
}  // namespace flypath::viewer
