// camera.aperture and camera.focus in path files: numbers or keys over time like camera.fov,
// focus as a distance, a fixed point or the look-at point; every error with its whole text.

#include <string>

#include <gtest/gtest.h>

#include "core/error.h"
#include "parse/path_loader.h"
#include "parse/scene_loader.h"
#include "parse/yaml_document.h"
#include "path/frame_sampler.h"

namespace flypath::parse {
namespace {

path::CameraPath parse(const std::string& yaml) {
  YamlDocument doc = YamlDocument::fromString(yaml, "x.yaml");
  return parseCameraPath(doc);
}

std::string errorOf(const std::string& yaml) {
  try {
    path::samplePath(parse(yaml));
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

// Along +x from 0 to 10 in 4 s (frames 0 ... 96).
const std::string kHead =
    "fps: 24\nduration: 4\ncurve: {type: bezier, points: [[0,0,0], [10,0,0]]}\n";

TEST(LensKeys, FocusKeysAreHonouredPerFrame) {
  const path::SampledPath sampled = path::samplePath(
      parse(kHead + "camera:\n  aperture: 0.05\n"
                    "  focus: [{time: 1, value: 4}, {time: 3, value: 12, ease: linear}]\n"));
  ASSERT_EQ(sampled.frames.size(), 97u);
  for (const path::CameraFrame& frame : sampled.frames) {
    const double t = frame.timeSeconds;
    const double expected = t <= 1 ? 4.0 : t >= 3 ? 12.0 : 4.0 + 8.0 * (t - 1.0) / 2.0;
    EXPECT_NEAR(frame.focusDistance, expected, 1e-12) << "frame " << frame.frame;
    EXPECT_EQ(frame.apertureRadius, 0.05);
  }
  EXPECT_EQ(sampled.frames[48].focusDistance, 8.0);
}

TEST(LensKeys, ApertureKeysAndFocusOnAFixedPoint) {
  const path::SampledPath sampled = path::samplePath(
      parse(kHead +
            "camera:\n  aperture: [{time: 0, value: 0}, {time: 4, value: 0.2, ease: linear}]\n"
            "  focus: {at: [20, 3, 0]}\n"));
  EXPECT_EQ(sampled.frames[0].apertureRadius, 0.0);
  EXPECT_DOUBLE_EQ(sampled.frames[48].apertureRadius, 0.1);
  EXPECT_DOUBLE_EQ(sampled.frames[96].apertureRadius, 0.2);
  // The point's depth along the gaze (+x), not its distance.
  EXPECT_DOUBLE_EQ(sampled.frames[0].focusDistance, 20.0);
  EXPECT_DOUBLE_EQ(sampled.frames[48].focusDistance, 15.0);
  EXPECT_DOUBLE_EQ(sampled.frames[96].focusDistance, 10.0);
}

TEST(LensKeys, FocusFollowsTheLookAtTargetByDefault) {
  const path::SampledPath sampled = path::samplePath(
      parse(kHead + "camera:\n  aperture: 0.1\n"
                    "  look: {curve: {type: bezier, points: [[5, 10, 0], [15, 10, 0]]}}\n"));
  for (const path::CameraFrame& frame : sampled.frames) {
    ASSERT_TRUE(frame.target);
    EXPECT_NEAR(frame.focusDistance, glm::length(*frame.target - frame.position), 1e-9)
        << "frame " << frame.frame;
  }
}

TEST(LensKeys, PinholeByDefault) {
  const path::SampledPath sampled = path::samplePath(parse(kHead));
  EXPECT_EQ(sampled.frames[10].apertureRadius, 0.0);
  EXPECT_EQ(sampled.frames[10].focusDistance, 0.0);
}

TEST(LensKeys, BadLensesAreLocatedErrors) {
  EXPECT_EQ(errorOf(kHead + "camera: {aperture: -0.1, focus: 3}\n"),
            "x.yaml:4:20: error: camera.aperture -0.1 is negative; the aperture is the lens "
            "radius in scene units, >= 0 (0: a pinhole camera, everything sharp)");
  EXPECT_EQ(errorOf(kHead + "camera: {aperture: [{time: 0, value: 0}, {time: 1, value: -1}]}\n"),
            "x.yaml:4:59: error: camera.aperture[1].value -1 is negative; the aperture is the "
            "lens radius in scene units, >= 0 (0: a pinhole camera, everything sharp)");
  EXPECT_EQ(errorOf(kHead + "camera: {aperture: 0.1, focus: 0}\n"),
            "x.yaml:4:32: error: camera.focus 0 is not in front of the camera; the focus "
            "distance is in scene units along the gaze, > 0");
  EXPECT_EQ(errorOf(kHead + "camera: {aperture: 0.1}\n"),
            "x.yaml:4:20: error: camera.aperture opens the lens but nothing says where it "
            "focuses; give camera.focus (a distance along the gaze, keys [{time, value}], or "
            "{at: [x, y, z]}), or a look-at point (camera.look) to focus on");
  EXPECT_EQ(errorOf(kHead + "camera: {aperture: 0.1, focus: {point: [1, 2, 3]}}\n"),
            "x.yaml:4:33: error: unknown key 'point' in camera.focus; allowed keys are 'at'");
  EXPECT_EQ(errorOf(kHead + "camera: {aperture: 0.1, focus: {}}\n"),
            "x.yaml:4:32: error: missing key 'camera.focus.at'");
  EXPECT_EQ(errorOf(kHead + "camera: {aperture: 0.1, focus: {at: [-5, 0, 0]}}\n"),
            "x.yaml:4:32: error: camera.focus.at is not in front of the camera at frame 0 (time "
            "0 s, depth -5 along the gaze), so the lens cannot focus on it; the plane in focus "
            "must lie in front of the camera");
  EXPECT_EQ(errorOf(kHead + "camera: {apertrue: 0.1}\n"),
            "x.yaml:4:10: error: unknown key 'apertrue' in camera; did you mean 'aperture'?");
}

}  // namespace
}  // namespace flypath::parse

namespace flypath::parse {
namespace {

std::string sceneErrorOf(const std::string& text) {
  try {
    YamlDocument doc = YamlDocument::fromString(text, "s.yaml");
    parseSceneDescription(doc);
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(RenderShutter, ReadsTheFractionAndDefaultsToZero) {
  YamlDocument a = YamlDocument::fromString("render: {shutter: 0.5}\nobjects: []\n", "s.yaml");
  EXPECT_EQ(parseSceneDescription(a).render.shutter, 0.5);
  YamlDocument b = YamlDocument::fromString("objects: []\n", "s.yaml");
  EXPECT_EQ(parseSceneDescription(b).render.shutter, 0.0);
}

TEST(RenderShutter, OutsideZeroToOneIsALocatedError) {
  EXPECT_EQ(sceneErrorOf("render: {shutter: 1.5}\nobjects: []\n"),
            "s.yaml:1:19: error: render.shutter 1.5 is out of range; the shutter is open a "
            "fraction of the frame interval, from 0 (no motion blur) to 1");
  EXPECT_EQ(sceneErrorOf("render: {shutter: -0.25}\nobjects: []\n"),
            "s.yaml:1:19: error: render.shutter -0.25 is out of range; the shutter is open a "
            "fraction of the frame interval, from 0 (no motion blur) to 1");
}

}  // namespace
}  // namespace flypath::parse
