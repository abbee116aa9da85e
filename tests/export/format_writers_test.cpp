// Every export format read back by the independent readers of exported_cameras.h and compared
// with the cameras it was written from: random orthonormal cameras (fixed seed) plus the hard
// cases (looking along +y, the Nuke gimbal pole; straight down; along +x), an animated fov.

#include "export/format_writers.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "export/camera_conventions.h"
#include "export/export_format.h"
#include "export/exported_cameras.h"
#include "export/test_cameras.h"

namespace {

using namespace flypath;
using flypath::testing::cameraLookingAlong;
using flypath::testing::ReadCamera;

// Frames 0-3 the hard cases (along +x; along +y, Nuke's gimbal pole; straight down; a hair
// off +y), frames 4-39 random; `animated`: the fov and the lens keyed.
exporting::CameraExport testCameras(bool animated) {
  const glm::dvec3 z(0, 0, 1);
  return flypath::testing::randomCameras(
      {.fixed = {cameraLookingAlong(0, {1, 2, 3}, {1, 0, 0}, z, 50),
                 cameraLookingAlong(1, {-4, 5.5, 0.25}, {0, 1, 0}, z, 50),
                 cameraLookingAlong(2, {0, 0, 10}, {0, 0, -1}, {0, 1, 0}, 50),
                 cameraLookingAlong(3, {0, 0, 10}, {1e-9, 1, 0}, z, 50)},
       .endFrame = 40,
       .seed = 12,
       .extent = 100.0,
       .animated = animated});
}

// How a format holds the lens: exactly (doubles in the text), or not at all.
enum class Lens { Exact, None };

void expectSameCameras(const std::vector<ReadCamera>& read, const exporting::CameraExport& sent,
                       double tolerance, const std::string& format, Lens lens) {
  const bool lensOpens = exporting::lensOpens(sent);
  ASSERT_EQ(read.size(), sent.frames.size()) << format;
  for (size_t i = 0; i < read.size(); ++i) {
    const path::CameraFrame& c = sent.frames[i];
    const glm::dmat4& m = read[i].worldFromCamera;
    SCOPED_TRACE(format + " frame " + std::to_string(c.frame));
    EXPECT_EQ(read[i].frame, c.frame);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(m[0][k], c.right[k], tolerance) << "right " << k;
      EXPECT_NEAR(m[1][k], c.up[k], tolerance) << "up " << k;
      EXPECT_NEAR(-m[2][k], c.gaze[k], tolerance) << "gaze " << k;
      EXPECT_NEAR(m[3][k], c.position[k], tolerance * std::max(1.0, std::abs(c.position[k])))
          << "position " << k;
    }
    EXPECT_NEAR(read[i].fovYDegrees, c.fovYDegrees, 1e3 * tolerance) << "fov";
    // Orthonormal and right-handed.
    const glm::dvec3 x(m[0]), y(m[1]), z(m[2]);
    EXPECT_NEAR(glm::dot(x, y), 0.0, tolerance);
    EXPECT_NEAR(glm::dot(y, z), 0.0, tolerance);
    EXPECT_NEAR(glm::length(x), 1.0, tolerance);
    EXPECT_NEAR(glm::dot(glm::cross(x, y), z), 1.0, tolerance);
    // The lens, where the format has a place for it, exactly as sent (closed frames too).
    if (lens == Lens::Exact && lensOpens) {
      ASSERT_TRUE(read[i].aperture && read[i].focus);
      EXPECT_EQ(*read[i].aperture, c.apertureRadius);
      EXPECT_EQ(*read[i].focus, c.focusDistance);
    } else if (lens == Lens::None || !lensOpens) {
      EXPECT_FALSE(read[i].aperture.has_value() && *read[i].aperture > 0.0);
    }
  }
}

std::string only(const exporting::ExportedFiles& files) {
  EXPECT_EQ(files.size(), 1u);
  EXPECT_EQ(files.at(0).name, "");
  return files.at(0).text;
}

int frameOfName(const std::string& name) {
  // "frames/frame_0012.png" -> 12
  const size_t digits = name.find_first_of("0123456789");
  return std::stoi(name.substr(digits));
}

class FormatWriters : public ::testing::TestWithParam<bool> {};

TEST_P(FormatWriters, BlenderScriptHoldsTheExactMatrices) {
  const exporting::CameraExport cameras = testCameras(GetParam());
  expectSameCameras(
      flypath::testing::readBlenderScript(only(exporting::writeBlenderScript(cameras))), cameras,
      1e-15, "blender", Lens::Exact);
}

TEST_P(FormatWriters, NukeChanRecomposesToTheCameraInZxyOrder) {
  const exporting::CameraExport cameras = testCameras(GetParam());
  expectSameCameras(flypath::testing::readNukeChan(only(exporting::writeNukeChan(cameras))),
                    cameras, 1e-9, "chan", Lens::None);
}

TEST_P(FormatWriters, NerfstudioCameraPathHoldsTheExactMatrices) {
  const exporting::CameraExport cameras = testCameras(GetParam());
  const std::string text = only(exporting::writeNerfstudioCameraPath(cameras));
  expectSameCameras(flypath::testing::readNerfstudioCameraPath(text), cameras, 1e-15, "nerfstudio",
                    Lens::Exact);
  const nlohmann::json file = nlohmann::json::parse(text);
  EXPECT_EQ(file.at("camera_type"), "perspective");
  EXPECT_EQ(file.at("render_width"), 640);
  EXPECT_EQ(file.at("render_height"), 360);
  EXPECT_EQ(file.at("fps"), 24.0);
  EXPECT_DOUBLE_EQ(file.at("seconds").get<double>(), 40.0 / 24.0);
  EXPECT_DOUBLE_EQ(file.at("camera_path").at(0).at("aspect").get<double>(), 640.0 / 360.0);
}

TEST_P(FormatWriters, TransformsJsonIntrinsicsAndFramePaths) {
  exporting::CameraExport cameras = testCameras(GetParam());
  cameras.framePattern = "out/frame_####.png";
  const std::string text = only(exporting::writeTransformsJson(cameras));
  std::vector<std::string> paths;
  expectSameCameras(flypath::testing::readTransformsJson(text, &paths), cameras, 1e-13,
                    "transforms", Lens::Exact);
  EXPECT_EQ(paths.at(0), "out/frame_0000.png");
  EXPECT_EQ(paths.at(13), "out/frame_0013.png");
  const nlohmann::json file = nlohmann::json::parse(text);
  const double fov = cameras.frames[0].fovYDegrees * std::numbers::pi / 180.0;
  // Closed forms: f = (h/2) / tan(fovY/2); camera_angle_x = 2 atan((w/2) / f).
  const double f = 180.0 / std::tan(0.5 * fov);
  EXPECT_NEAR(file.at("fl_x").get<double>(), f, 1e-12 * f);
  EXPECT_NEAR(file.at("fl_y").get<double>(), f, 1e-12 * f);
  EXPECT_NEAR(file.at("camera_angle_x").get<double>(), 2.0 * std::atan(320.0 / f), 1e-14);
  EXPECT_EQ(file.at("cx"), 320.0);
  EXPECT_EQ(file.at("cy"), 180.0);
  EXPECT_EQ(file.at("w"), 640);
  EXPECT_EQ(file.at("h"), 360);
}

TEST_P(FormatWriters, ColmapModelInOpenCvAxes) {
  const exporting::CameraExport cameras = testCameras(GetParam());
  const exporting::ExportedFiles files = exporting::writeColmapModel(cameras);
  ASSERT_EQ(files.size(), 3u);
  EXPECT_EQ(files[0].name, "cameras.txt");
  EXPECT_EQ(files[1].name, "images.txt");
  EXPECT_EQ(files[2].name, "points3D.txt");
  std::vector<std::string> names;
  expectSameCameras(
      flypath::testing::readColmapModel(files[0].text, files[1].text, frameOfName, &names), cameras,
      1e-12, "colmap", Lens::None);
  EXPECT_EQ(names.at(5), "frames/frame_0005.png");
  // One camera for a constant fov.
  if (!GetParam()) {
    EXPECT_NE(files[0].text.find("\n1 PINHOLE 640 360 "), std::string::npos) << files[0].text;
    EXPECT_EQ(files[0].text.find("\n2 PINHOLE"), std::string::npos) << files[0].text;
  }
  std::istringstream points(files[2].text);
  for (std::string line; std::getline(points, line);) EXPECT_EQ(line[0], '#') << line;
}

TEST_P(FormatWriters, GltfStoresTheFloatsOfTheCamerasInAYUpWorld) {
  const exporting::CameraExport cameras = testCameras(GetParam());
  const std::string text = only(exporting::writeGltf(cameras));
  const std::vector<ReadCamera> read = flypath::testing::readGltf(text, cameras.fps);
  // glTF animation data is float32: recovered to float rounding ...
  expectSameCameras(read, cameras, 2e-5, "gltf", Lens::Exact);
  // ... and each stored value is the nearest float of the exact one, (x, y, z) -> (x, z, -y).
  for (size_t i = 0; i < read.size(); ++i) {
    const glm::dvec3 p = cameras.frames[i].position;
    EXPECT_EQ(read[i].gltfTranslation, (std::vector<float>{float(p.x), float(p.z), float(-p.y)}));
  }
  const nlohmann::json gltf = nlohmann::json::parse(text);
  EXPECT_EQ(gltf.at("asset").at("version"), "2.0");
  const nlohmann::json& perspective = gltf.at("cameras").at(0).at("perspective");
  EXPECT_DOUBLE_EQ(perspective.at("aspectRatio").get<double>(), 640.0 / 360.0);
  EXPECT_DOUBLE_EQ(perspective.at("yfov").get<double>(),
                   cameras.frames[0].fovYDegrees * std::numbers::pi / 180.0);
  EXPECT_EQ(gltf.contains("extensionsUsed"), GetParam());
  // The animation input: times frame / fps, with min and max.
  const std::vector<float> times = flypath::testing::gltfFloats(gltf, 0);
  EXPECT_EQ(times.back(), float(39 / 24.0));
  EXPECT_EQ(gltf.at("accessors").at(0).at("max").at(0).get<float>(), float(39 / 24.0));
  EXPECT_EQ(gltf.at("accessors").at(0).at("min").at(0).get<float>(), 0.0f);
}

INSTANTIATE_TEST_SUITE_P(ConstantAndAnimatedFovAndLens, FormatWriters, ::testing::Bool());

TEST(GltfAxes, AYUpPathIsWrittenAsItIs) {
  exporting::CameraExport cameras = testCameras(false);
  cameras.worldUp = glm::dvec3(0, 1, 0);
  const std::vector<ReadCamera> read =
      flypath::testing::readGltf(only(exporting::writeGltf(cameras)), cameras.fps, false);
  expectSameCameras(read, cameras, 2e-5, "gltf y-up", Lens::Exact);
}

TEST(ExportFormats, TableAndNames) {
  EXPECT_EQ(exporting::exportFormatNames(), "blender, gltf, chan, nerfstudio, transforms, colmap");
  EXPECT_EQ(exporting::exportFormatFromPath("a/cams.py")->name, "blender");
  EXPECT_EQ(exporting::exportFormatFromPath("cams.gltf")->name, "gltf");
  EXPECT_EQ(exporting::exportFormatFromPath("cams.chan")->name, "chan");
  EXPECT_EQ(exporting::exportFormatFromPath("x/camera_path.json")->name, "nerfstudio");
  EXPECT_EQ(exporting::exportFormatFromPath("x/transforms.json")->name, "transforms");
  EXPECT_EQ(exporting::exportFormatFromPath("sparse/0/")->name, "colmap");
  EXPECT_EQ(exporting::exportFormatFromPath("cams.json"), nullptr);
  EXPECT_EQ(exporting::exportFormatFromPath("cams"), nullptr);
  EXPECT_EQ(exporting::findExportFormat("maya"), nullptr);
}

}  // namespace
