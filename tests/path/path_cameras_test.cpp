// path::PathCameras: the camera at any time, for motion blur. At a frame's time it is that
// frame; between frames it is the exact path there (the same path sampled at a higher frame
// rate puts its frames at those times), never a blend of neighbouring frames.

#include "path/path_cameras.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "path_test_support.h"

namespace flypath::path {
namespace {

using testing::text;

// 241 frames at 24 fps over the flythrough curve, and the same path at 96 fps.
CameraPath flythrough(double fps) {
  const int frames = int(std::lround(10.0 * fps)) + 1;
  return testing::makePath(testing::flythroughCurve(), frames, fps);
}

TEST(PathCameras, AtAFrameTimeIsThatFrame) {
  const CameraPath path = flythrough(24.0);
  const PathCameras cameras(path);
  for (const CameraFrame& frame : cameras.sampled().frames) {
    const CameraFrame at = cameras.at(frame.timeSeconds);
    EXPECT_EQ(at.position, frame.position) << text(frame);
    EXPECT_EQ(at.gaze, frame.gaze) << text(frame);
    EXPECT_EQ(at.up, frame.up) << text(frame);
  }
}

TEST(PathCameras, BetweenFramesIsTheExactPathAtThatTime) {
  const CameraPath slow = flythrough(24.0);
  const CameraPath fast = flythrough(96.0);
  const PathCameras cameras(slow);
  const SampledPath dense = samplePath(fast);
  ASSERT_EQ(dense.frames.size(), 961u);
  for (const CameraFrame& reference : dense.frames) {
    const CameraFrame at = cameras.at(reference.timeSeconds);
    EXPECT_LT(glm::length(at.position - reference.position), 1e-9) << text(reference);
    EXPECT_LT(glm::length(at.gaze - reference.gaze), 1e-12) << text(reference);
    // The flythrough stays far from vertical, so both ups are levelled exactly.
    EXPECT_LT(glm::length(at.up - reference.up), 1e-9) << text(reference);
    EXPECT_DOUBLE_EQ(at.speed, reference.speed) << text(reference);
  }
}

TEST(PathCameras, KeyedFovRollAndLensBetweenFrames) {
  CameraPath path = flythrough(24.0);
  path.camera.fovYDegrees = Track({{0.0, 50.0}, {10.0, 30.0, KeyEase::Linear}});
  path.camera.apertureRadius = Track({{0.0, 0.0}, {10.0, 1.0, KeyEase::Linear}});
  path.camera.focusDistance = Track({{0.0, 2.0}, {10.0, 12.0, KeyEase::Linear}});
  const PathCameras cameras(path);
  const CameraFrame at = cameras.at(2.5 + 0.5 / 24.0);
  const double time = 2.5 + 0.5 / 24.0;
  EXPECT_DOUBLE_EQ(at.fovYDegrees, 50.0 - 2.0 * time);
  EXPECT_DOUBLE_EQ(at.apertureRadius, time / 10.0);
  EXPECT_DOUBLE_EQ(at.focusDistance, 2.0 + time);
}

TEST(PathCameras, ShutterInstantsSpreadEvenlyOverTheInterval) {
  const CameraPath path = flythrough(24.0);
  const PathCameras cameras(path);
  const std::vector<CameraFrame> shutter = cameras.shutterCameras(100, 0.5, 8);
  ASSERT_EQ(shutter.size(), 8u);
  const double centre = 100.0 / 24.0;
  for (int k = 0; k < 8; ++k) {
    const double time = centre + 0.5 / 24.0 * ((k + 0.5) / 8.0 - 0.5);
    EXPECT_DOUBLE_EQ(shutter[k].timeSeconds, time);
    EXPECT_EQ(shutter[k].frame, 100);
    EXPECT_EQ(shutter[k].position, cameras.at(time).position);
  }
  // A closed shutter is the frame itself.
  const std::vector<CameraFrame> closed = cameras.shutterCameras(100, 0.0, 256);
  ASSERT_EQ(closed.size(), 1u);
  EXPECT_EQ(closed[0].position, cameras.sampled().frames[100].position);
  EXPECT_EQ(closed[0].up, cameras.sampled().frames[100].up);
}

TEST(PathCameras, OpenPathsHoldStillOutsideTheirDurationLoopsWrapRound) {
  const CameraPath open = flythrough(24.0);
  const PathCameras cameras(open);
  EXPECT_EQ(cameras.at(-0.01).position, cameras.sampled().frames.front().position);
  EXPECT_EQ(cameras.at(10.01).position, cameras.sampled().frames.back().position);

  CameraPath loop = testing::makePath(testing::orbitCurve(), 96);
  loop.travel.closed = true;
  const PathCameras orbit(loop);
  const double duration = loop.durationSeconds();
  const CameraFrame before = orbit.at(-0.25 / 24.0);
  const CameraFrame wrapped = orbit.at(duration - 0.25 / 24.0);
  EXPECT_LT(glm::length(before.position - wrapped.position), 1e-12);
  EXPECT_LT(glm::length(before.up - wrapped.up), 1e-12);
  // Just before the end of the loop the camera is back beside frame 0.
  EXPECT_LT(glm::length(orbit.at(duration - 1e-9).position - orbit.sampled().frames[0].position),
            1e-6);
  EXPECT_LT(glm::length(orbit.at(duration - 1e-9).up - orbit.sampled().frames[0].up), 1e-6);
}

}  // namespace
}  // namespace flypath::path
