// The up vector on paths that go vertical, loop, turn over at the vertical or reverse:
// paths/vertical_loop.yaml and synthetic loops, including loops exactly in a vertical plane
// whose gaze passes exactly through vertical. No jump between consecutive frames: the twist
// of each frame's up against the previous up carried by the smallest rotation (the
// rotation-minimizing step) stays within the levelling rate, and the up never turns by more
// than the gaze did plus that rate.

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "path/frame_sampler.h"
#include "path/up_vector.h"
#include "path_test_support.h"

namespace flypath::path {
namespace {

using testing::angleDegrees;
using testing::makePath;
using testing::text;

const glm::dvec3 kX(1, 0, 0);
const glm::dvec3 kY(0, 1, 0);
const glm::dvec3 kUpZ(0, 0, 1);

// No up-vector jump: for every pair of consecutive frames, the twist about the gaze beyond
// the rotation-minimizing step is at most the levelling rate's share of one frame, and the
// up turns by at most the gaze's turn plus that. Also at most `fewDegrees` per frame overall.
void expectNoUpJump(const SampledPath& sampled, double fps, double fewDegrees,
                    const std::string& what) {
  const double budget = kLevellingDegreesPerSecond / fps;
  for (size_t j = 1; j < sampled.frames.size(); ++j) {
    const CameraFrame& a = sampled.frames[j - 1];
    const CameraFrame& b = sampled.frames[j];
    const double gazeTurn = angleDegrees(a.gaze, b.gaze);
    const double upTurn = angleDegrees(a.up, b.up);
    const double twist = angleDegrees(b.up, carryUp(a.gaze, a.up, b.gaze));
    EXPECT_LE(twist, budget + 1e-9) << what << ": " << text(a) << " -> " << text(b);
    EXPECT_LE(upTurn, gazeTurn + budget + 1e-9) << what << ": " << text(a) << " -> " << text(b);
    EXPECT_LE(upTurn, fewDegrees) << what << ": " << text(a) << " -> " << text(b);
    ASSERT_NEAR(glm::dot(b.up, b.gaze), 0.0, 1e-12) << what << ": " << text(b);
  }
}

const CameraFrame& highestFrame(const SampledPath& sampled) {
  const CameraFrame* top = &sampled.frames.front();
  for (const CameraFrame& f : sampled.frames)
    if (f.position.z > top->position.z) top = &f;
  return *top;
}

TEST(VerticalLoop, ExamplePathHasNoUpJump) {
  // paths/vertical_loop.yaml: 8 s at 30 fps. The loop drifts sideways, so its gaze passes a
  // few degrees from vertical on the way up and on the way down.
  const SampledPath sampled = samplePath(makePath(testing::verticalLoopCurve(), 241, 30.0));
  expectNoUpJump(sampled, 30.0, 6.0, "vertical_loop.yaml");
  // Inverted over the top; level and upright at the exit.
  const CameraFrame& top = highestFrame(sampled);
  EXPECT_LT(top.up.z, -0.99) << text(top);
  const CameraFrame& last = sampled.frames.back();
  EXPECT_LT(glm::length(last.gaze - kX), 1e-12) << text(last);
  EXPECT_LT(glm::length(last.up - kUpZ), 1e-12) << text(last);
  EXPECT_LT(glm::length(sampled.frames.front().up - kUpZ), 1e-12);
  EXPECT_FALSE(sampled.summary.nearVerticalFrames.empty());
  EXPECT_TRUE(sampled.summary.velocityFallbackFrames.empty());
}

TEST(VerticalLoop, ExamplePathAtOtherFrameRates) {
  for (double fps : {24.0, 60.0, 120.0}) {
    const int frames = static_cast<int>(8 * fps) + 1;
    const SampledPath sampled = samplePath(makePath(testing::verticalLoopCurve(), frames, fps));
    expectNoUpJump(sampled, fps, 8.0, "vertical_loop.yaml at " + std::to_string(fps) + " fps");
    EXPECT_LT(glm::length(sampled.frames.back().up - kUpZ), 1e-12) << fps;
  }
}

// A circle exactly in a vertical plane, entered at the bottom moving along `forward`
// (horizontal): the gaze is exactly vertical at t = 1 and t = 3. With the camera upright at
// the start, up must point at the centre of the loop on every frame, right stays the plane's
// normal, and the camera is exactly inverted at the top.
void expectPlanarLoop(const glm::dvec3& forward, int frameCount, Timing timing) {
  const double radius = 10.0;
  const glm::dvec3 center(3, -2, 1 + radius);
  const PathCurve curve = testing::circle(center, radius, -kUpZ, forward);
  const double fps = 30.0;
  const SampledPath sampled = samplePath(makePath(curve, frameCount, fps, timing));
  const std::string what = "loop along " + text(forward) + " with " + std::to_string(frameCount) +
                           " frames, " + timingName(timing);
  const glm::dvec3 normal = glm::cross(forward, kUpZ);  // right = gaze x up at the start
  for (const CameraFrame& f : sampled.frames) {
    const glm::dvec3 inward = glm::normalize(center - f.position);
    EXPECT_LT(glm::length(f.up - inward), 1e-9) << what << ": " << text(f);
    EXPECT_LT(glm::length(f.right - normal), 1e-9) << what << ": " << text(f);
  }
  if (frameCount > 40) expectNoUpJump(sampled, fps, 6.0, what);
  const CameraFrame& top = highestFrame(sampled);
  EXPECT_LT(top.up.z, -0.99) << what << ": " << text(top);
  EXPECT_LT(glm::length(sampled.frames.back().up - kUpZ), 1e-12) << what;
  EXPECT_LT(glm::length(sampled.frames.back().gaze - forward), 1e-12) << what;
}

TEST(VerticalLoop, LoopExactlyInAVerticalPlaneThroughExactlyVerticalGaze) {
  // Parameter timing with 4k+1 frames puts frames exactly at t = 1 and t = 3.
  for (int frames : {9, 17, 121, 241}) {
    const SampledPath sampled = samplePath(
        makePath(testing::circle({0, 0, 10}, 10, -kUpZ, kX), frames, 30.0, Timing::Parameter));
    const CameraFrame& up = sampled.frames[(frames - 1) / 4];
    const CameraFrame& down = sampled.frames[3 * (frames - 1) / 4];
    ASSERT_EQ(up.t, 1.0);
    ASSERT_EQ(down.t, 3.0);
    EXPECT_LT(glm::length(up.gaze - kUpZ), 1e-15) << text(up);
    EXPECT_LT(glm::length(down.gaze + kUpZ), 1e-15) << text(down);
    EXPECT_TRUE(up.nearVertical) << text(up);
    expectPlanarLoop(kX, frames, Timing::Parameter);
  }
}

TEST(VerticalLoop, PlanarLoopsInAnyAzimuthAndTiming) {
  const double a = 30.0 * std::numbers::pi / 180.0;
  for (const glm::dvec3& forward : {kX, kY, -kX, glm::dvec3(std::cos(a), std::sin(a), 0.0)})
    for (Timing timing : {Timing::ArcLength, Timing::Parameter})
      for (int frames : {120, 241}) expectPlanarLoop(forward, frames, timing);
}

TEST(VerticalLoop, LoopStartingStraightUp) {
  // Frame 0 looks exactly up: its up is world x made orthogonal to the gaze, then carried.
  const glm::dvec3 center(0, 0, 0);
  const PathCurve curve = testing::circle(center, 8.0, kX, kUpZ);
  const SampledPath sampled = samplePath(makePath(curve, 200, 30.0));
  EXPECT_LT(glm::length(sampled.frames[0].gaze - kUpZ), 1e-15);
  EXPECT_LT(glm::length(sampled.frames[0].up - kX), 1e-15);
  EXPECT_TRUE(sampled.frames[0].nearVertical);
  expectNoUpJump(sampled, 30.0, 6.0, "loop starting straight up");
  // A planar loop: up stays radial (here pointing away from the centre) on every frame.
  for (const CameraFrame& f : sampled.frames)
    EXPECT_LT(glm::length(f.up - glm::normalize(f.position - center)), 1e-9) << text(f);
}

TEST(VerticalLoop, SideslippingLoopsComeOutLevelWithoutAJump) {
  // Loops like vertical_loop.yaml with more and more sideways drift: the gaze passes 1.4, 3.5,
  // 6.4, 12.5 and 24 degrees from vertical, and the carried up drifts further off level before
  // levelling brings it back. Within 10 degrees of vertical levelling is off, and the camera
  // goes over the top inverted; further out it rolls upright through the top (a wingover).
  for (double drift : {0.0, 0.5, 1.0, 2.0, 4.0}) {
    std::vector<glm::dvec3> points = testing::verticalLoopCurve().controlPoints();
    for (size_t k = 0; k < points.size(); ++k) points[k].y = drift * static_cast<double>(k);
    const SampledPath sampled = samplePath(makePath(testing::openBSpline(points), 241, 30.0));
    const std::string what = "drift " + std::to_string(drift);
    expectNoUpJump(sampled, 30.0, 6.0, what);
    if (drift <= 1.0) {
      EXPECT_LT(highestFrame(sampled).up.z, -0.9) << what << ": " << text(highestFrame(sampled));
    }
    const CameraFrame& last = sampled.frames.back();
    const glm::dvec3 level = glm::normalize(kUpZ - last.gaze.z * last.gaze);
    EXPECT_LT(glm::length(last.up - level), 1e-9) << what << ": " << text(last);
  }
}

TEST(VerticalLoop, TurningOverAtTheVerticalRollsBackToLevel) {
  // Fly +x, pull up to vertical, then tip over toward +y (a hammerhead turn). Carried alone,
  // up would end lying sideways (-x) while flying level along +y.
  const PathCurve curve = testing::openBSpline({{-30, 0, 0},
                                                {-10, 0, 0},
                                                {0, 0, 0},
                                                {5, 0, 5},
                                                {5, 0, 20},
                                                {5, 0, 30},
                                                {5, 5, 35},
                                                {5, 20, 35},
                                                {5, 40, 35}});
  const SampledPath sampled = samplePath(makePath(curve, 200, 30.0));
  expectNoUpJump(sampled, 30.0, 6.0, "hammerhead");
  const CameraFrame& last = sampled.frames.back();
  EXPECT_LT(glm::length(last.gaze - kY), 1e-9) << text(last);
  EXPECT_LT(glm::length(last.up - kUpZ), 1e-9) << text(last);
}

TEST(VerticalLoop, HalfLoopEndsInverted) {
  // Up, over and level again the other way (an Immelmann without the roll-out): the inverted
  // top stays inverted, so the camera ends upside down. This is the documented policy.
  const PathCurve curve = testing::openBSpline(
      {{-30, 0, 0}, {-10, 0, 0}, {0, 0, 0}, {10, 0, 10}, {0, 0, 20}, {-10, 0, 20}, {-30, 0, 20}});
  const SampledPath sampled = samplePath(makePath(curve, 200, 30.0));
  expectNoUpJump(sampled, 30.0, 6.0, "half loop");
  EXPECT_LT(glm::length(sampled.frames.back().up + kUpZ), 1e-12) << text(sampled.frames.back());
}

TEST(VerticalLoop, ACuspInAVerticalPlaneDoesNotTipTheCameraOver) {
  // Forward along +x, stop at C (a triple control point), then back and up toward D: the gaze
  // turns by 160 degrees in one frame. Carrying up through that turn would leave the camera
  // upside down for the rest of the path; it starts level again instead.
  const glm::dvec3 c(10, 0, 0);
  const glm::dvec3 d(2, 0, 3);
  const PathCurve curve = testing::openBSpline({{0, 0, 0}, {5, 0, 0}, c, c, c, d, {0, 0, 6}});
  const SampledPath sampled = samplePath(makePath(curve, 41, 24.0, Timing::Parameter));
  EXPECT_EQ(sampled.summary.velocityFallbackFrames, std::vector<int>{20});
  for (const CameraFrame& f : sampled.frames) {
    const glm::dvec3 level = glm::normalize(kUpZ - f.gaze.z * f.gaze);
    EXPECT_LT(glm::length(f.up - level), 1e-9) << text(f);
  }
}

TEST(VerticalLoop, AnExactReversalKeepsUp) {
  // A quadratic Bezier out and back along the same line: the gaze reverses exactly at t = 0.5.
  const PathCurve curve(spline::BezierCurve{{{0, 0, 0}, {10, 0, 0}, {0, 0, 0}}});
  const SampledPath sampled = samplePath(makePath(curve, 21, 24.0, Timing::Parameter));
  EXPECT_EQ(sampled.summary.velocityFallbackFrames, std::vector<int>{10});
  EXPECT_LT(glm::length(sampled.frames[10].gaze + kX), 1e-15) << text(sampled.frames[10]);
  for (const CameraFrame& f : sampled.frames) EXPECT_LT(glm::length(f.up - kUpZ), 1e-15) << text(f);
}

}  // namespace
}  // namespace flypath::path
