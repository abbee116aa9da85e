// Paths authored the way people plan a shot: waypoints with times, closed loops, orbits,
// keyed lens and roll, moving look-at targets. Loaded from YAML strings and sampled, so each
// test covers the loader and the sampler together; every new error with its whole text.

#include <cmath>
#include <numbers>
#include <string>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "core/error.h"
#include "parse/path_loader.h"
#include "parse/yaml_document.h"
#include "path/frame_sampler.h"
#include "support/value_text.h"

namespace flypath::parse {
namespace {

using flypath::testing::text;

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

double angleBetween(const glm::dvec3& a, const glm::dvec3& b) {
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

const char* const kTimed = R"(fps: 24
curve:
  type: interpolate
  points: [[0, 0, 2], [10, 0, 3], [10, 10, 4], [0, 10, 5], [-5, 5, 3]]
  times: [0, 1.5, 4, 6, 8]
)";

TEST(TimedPath, TheCameraIsAtEachWaypointAtItsTime) {
  const path::CameraPath path = parse(kTimed);
  EXPECT_EQ(path.frameCount, 193);  // 8 s at 24 fps, both ends
  EXPECT_DOUBLE_EQ(path.durationSeconds(), 8.0);
  ASSERT_EQ(path.travel.waypoints.size(), 5u);
  const path::SampledPath sampled = path::samplePath(path);
  const spline::ArcLengthTable table = path.curve.arcLengthTable();
  const double times[] = {0, 1.5, 4, 6, 8};
  for (int k = 0; k < 5; ++k) {
    const glm::dvec3 waypoint = path.travel.waypoints[k].position;
    EXPECT_EQ(path.travel.waypoints[k].timeSeconds, times[k]);
    // The frame at that time, and the motion at that time directly.
    const path::CameraFrame& frame =
        sampled.frames[static_cast<size_t>(std::lround(times[k] * 24))];
    EXPECT_DOUBLE_EQ(frame.timeSeconds, times[k]);
    EXPECT_LT(glm::length(frame.position - waypoint), 1e-12 * 15)
        << "waypoint " << k << " at " << text(frame.position);
    const glm::dvec3 direct = path::motionAt(path, table, times[k]).curve.position;
    EXPECT_LT(glm::length(direct - waypoint), 1e-12 * 15) << "waypoint " << k;
  }
}

TEST(TimedPath, ArcLengthNeverRunsBackAndSpeedIsContinuousAtTheKeys) {
  const path::CameraPath path = parse(kTimed);
  const path::SampledPath sampled = path::samplePath(path);
  for (size_t f = 1; f < sampled.frames.size(); ++f)
    EXPECT_GT(sampled.frames[f].s, sampled.frames[f - 1].s) << "frame " << f;
  const spline::ArcLengthTable table = path.curve.arcLengthTable();
  for (const double key : {1.5, 4.0, 6.0}) {
    const double before = path::motionAt(path, table, key - 1e-7).speed;
    const double after = path::motionAt(path, table, key + 1e-7).speed;
    EXPECT_NEAR(before, after, 1e-5 * after) << "key " << key;
    // And the speed is the rate of arc length: a finite difference of s over time.
    const double h = 1e-4;
    const double rate =
        (path::motionAt(path, table, key + h).s - path::motionAt(path, table, key - h).s) / (2 * h);
    EXPECT_NEAR(rate, path::motionAt(path, table, key).speed, 1e-5 * rate) << "key " << key;
  }
  for (const path::CameraFrame& frame : sampled.frames) EXPECT_GE(frame.speed, 0.0);
}

TEST(TimedPath, ParameterTimingKeysTheParameterInstead) {
  const path::CameraPath path = parse(std::string(kTimed) + "timing: parameter\n");
  const path::SampledPath sampled = path::samplePath(path);
  EXPECT_LT(glm::length(sampled.frames[96].position - glm::dvec3(10, 10, 4)), 1e-12 * 15);
  EXPECT_DOUBLE_EQ(sampled.frames[96].t, path.travel.waypoints[2].t);
}

TEST(TimedPath, DurationOrFramesMustAgreeWithTheTimes) {
  EXPECT_NO_THROW(parse(std::string(kTimed) + "duration: 8\n"));
  EXPECT_NO_THROW(parse(std::string(kTimed) + "frames: 193\n"));
  EXPECT_EQ(errorOf(std::string(kTimed) + "duration: 10\n"),
            "x.yaml:6:11: error: duration 10 does not agree with the last of curve.times, 8 s; "
            "leave duration out (it follows from the times) or make them agree");
  EXPECT_EQ(errorOf(std::string(kTimed) + "frames: 100\n"),
            "x.yaml:6:9: error: frames 100 does not agree with the last of curve.times, 8 s at "
            "24 fps (193 frames); leave frames out (it follows from the times) or make them "
            "agree");
  EXPECT_EQ(errorOf(std::string(kTimed) + "easing: in_out\n"),
            "x.yaml:6:9: error: easing is for untimed paths; with curve.times the speed follows "
            "the times (leave easing out, or add waypoints and times where it should slow down)");
}

TEST(TimedPath, BadTimesAreLocated) {
  auto with = [](const std::string& times) {
    return errorOf(
        "fps: 24\ncurve: {type: interpolate, points: [[0,0,0], [1,0,0], [2,1,0]], "
        "times: " +
        times + "}\n");
  };
  EXPECT_EQ(with("[0, 1]"),
            "x.yaml:2:72: error: curve.times has 2 values for 3 waypoints; give one time per "
            "waypoint");
  EXPECT_EQ(with("[0.5, 1, 2]"),
            "x.yaml:2:73: error: curve.times[0] is 0.5; the first waypoint is at time 0");
  EXPECT_EQ(with("[0, 2, 2]"),
            "x.yaml:2:79: error: curve.times[2] is 2, not after 2; times must increase from "
            "waypoint to waypoint");
  EXPECT_EQ(errorOf("fps: 24\ncurve: {type: interpolate, closed: true, points: [[0,0,0], [1,0,0], "
                    "[1,1,0]], times: [0, 1, 2]}\n"),
            "x.yaml:2:86: error: curve.times has 3 values for 3 waypoints; give one time per "
            "waypoint and one more for the return to the start (4 in all)");
}

TEST(InterpolatedPath, ErrorsSayWhatIsWrongWhere) {
  EXPECT_EQ(errorOf("fps: 24\nframes: 10\ncurve: {type: interpolate, points: [[0,0,0], [1,0,0], "
                    "[1,0,0]]}\n"),
            "x.yaml:3:55: error: curve.points: points 1 and 2 are equal; consecutive waypoints "
            "must differ (the curve would have to stop or turn back there)");
  EXPECT_EQ(errorOf("fps: 24\nframes: 10\ncurve: {type: interpolate, points: [[0,0,0]]}\n"),
            "x.yaml:3:36: error: curve.points: an interpolating curve needs at least 2 points, "
            "got 1");
  EXPECT_EQ(errorOf("fps: 24\nframes: 10\ncurve: {type: interpolate, order: 5, points: [[0,0,0], "
                    "[1,0,0], [1,1,0]]}\n"),
            "x.yaml:3:35: error: curve.order: order 5 is too high for 3 points; the order can be "
            "at most the number of points, here 3");
  EXPECT_EQ(errorOf("fps: 24\nframes: 10\ncurve: {type: interpolate, points: [[0,0,0], [1,0,0]], "
                    "tangents: {4: [1, 0, 0]}}\n"),
            "x.yaml:3:67: error: curve.tangents: tangent index 4 is not a point; the points are "
            "numbered 0 to 1");
  EXPECT_EQ(errorOf("fps: 24\nframes: 10\ncurve: {type: interpolate, parameterization: chordal, "
                    "points: [[0,0,0], [1,0,0]]}\n"),
            "x.yaml:3:46: error: curve.parameterization 'chordal' is not known; it must be "
            "'uniform', 'chord' or 'centripetal' (did you mean 'chord'?)");
  EXPECT_EQ(errorOf("fps: 24\nframes: 10\ncurve: {type: bspline, center: [0, 0, 0], points: "
                    "[[0,0,0], [1,0,0]], order: 2}\n"),
            "x.yaml:3:32: error: curve.center is not a key of type 'bspline'; it is for type "
            "'orbit'");
}

TEST(InterpolatedPath, TangentsSetTheDirectionTheCameraLeavesIn) {
  const path::CameraPath path = parse(
      "fps: 24\nframes: 50\ncurve: {type: interpolate, points: [[0,0,0], [10,0,0], [10,10,0]], "
      "tangents: {0: [0, 1, 0]}}\n");
  const path::SampledPath sampled = path::samplePath(path);
  EXPECT_LT(glm::length(sampled.frames[0].gaze - glm::dvec3(0, 1, 0)), 1e-12)
      << text(sampled.frames[0].gaze);
}

// A loop that passes straight up and over (its gaze goes vertical twice), so the carried up
// comes back turned: the seam must be as smooth as any other frame step.
const char* const kLoop = R"(fps: 24
duration: 5
curve:
  type: interpolate
  closed: true
  points: [[0, 0, 1], [8, 0, 3], [10, 0, 10], [4, 3, 14], [-3, 4, 8], [-6, 1, 3]]
)";

TEST(ClosedPath, FramesCoverOneLoopWithoutRepeatingTheStart) {
  const path::CameraPath path = parse(kLoop);
  EXPECT_TRUE(path.closed());
  EXPECT_EQ(path.frameCount, 120);  // round(5 * 24), frame 120 would be frame 0
  EXPECT_DOUBLE_EQ(path.durationSeconds(), 5.0);
  const path::SampledPath sampled = path::samplePath(path);
  ASSERT_EQ(sampled.frames.size(), 120u);
  const spline::ArcLengthTable table = path.curve.arcLengthTable();
  const glm::dvec3 end = path::motionAt(path, table, 5.0).curve.position;
  EXPECT_LT(glm::length(end - sampled.frames[0].position), 1e-12 * 15);
  EXPECT_LT(glm::length(sampled.frames.back().position - sampled.frames[0].position), 2.0);
}

TEST(ClosedPath, PositionGazeAndUpContinueAcrossTheSeam) {
  for (const std::string extra : {"", "camera: {roll: 15}\n"}) {
    const path::CameraPath path = parse(std::string(kLoop) + extra);
    const path::SampledPath sampled = path::samplePath(path);
    const std::vector<path::CameraFrame>& frames = sampled.frames;
    double maxStep = 0, maxGazeTurn = 0, maxUpTurn = 0;
    for (size_t f = 1; f < frames.size(); ++f) {
      maxStep = std::max(maxStep, glm::length(frames[f].position - frames[f - 1].position));
      maxGazeTurn = std::max(maxGazeTurn, angleBetween(frames[f].gaze, frames[f - 1].gaze));
      maxUpTurn = std::max(maxUpTurn, angleBetween(frames[f].up, frames[f - 1].up));
    }
    const path::CameraFrame& last = frames.back();
    const path::CameraFrame& first = frames.front();
    EXPECT_LE(glm::length(first.position - last.position), 1.01 * maxStep);
    EXPECT_LE(angleBetween(first.gaze, last.gaze), 1.01 * maxGazeTurn);
    EXPECT_LE(angleBetween(first.up, last.up), 1.01 * maxUpTurn) << "roll '" << extra << "'";
    for (const path::CameraFrame& frame : frames) {
      EXPECT_NEAR(glm::length(frame.up), 1.0, 1e-12);
      EXPECT_NEAR(glm::dot(frame.up, frame.gaze), 0.0, 1e-12);
    }
  }
}

TEST(ClosedPath, ClosedBsplineIsPeriodic) {
  const path::CameraPath path = parse(
      "fps: 10\nduration: 2\ncurve: {type: bspline, closed: true, points: [[0,0,0], [4,0,0], "
      "[4,4,1], [0,4,1]]}\n");
  EXPECT_EQ(path.frameCount, 20);
  EXPECT_EQ(path.curve.controlPoints().size(), 7u);  // 4 + m-1 wrapped
  const spline::ParamRange domain = path.curve.domain();
  const std::vector<glm::dvec3> a = path.curve.derivativesUpTo(domain.begin, 2);
  const std::vector<glm::dvec3> b = path.curve.derivativesUpTo(domain.end, 2);
  for (int j = 0; j <= 2; ++j) EXPECT_LT(glm::length(a[j] - b[j]), 1e-12) << "derivative " << j;
  EXPECT_EQ(errorOf("fps: 10\nduration: 2\ncurve: {type: bspline, closed: true, knots: standard, "
                    "points: [[0,0,0], [4,0,0], [4,4,1], [0,4,1]]}\n"),
            "x.yaml:3:45: error: curve.knots must be 'uniform' (or left out) for a closed curve: "
            "a periodic B-spline has uniform knots");
}

TEST(Orbit, EveryPositionOnTheCircleAtConstantSpeedAndClosed) {
  const path::CameraPath path = parse(
      "fps: 24\nduration: 4\ncurve: {type: orbit, center: [1, 2, 3], radius: 5, axis: [0, 1, 1], "
      "turns: 2, start_angle: 30}\n");
  EXPECT_TRUE(path.closed());
  EXPECT_EQ(path.frameCount, 96);
  const path::SampledPath sampled = path::samplePath(path);
  const glm::dvec3 axis = glm::normalize(glm::dvec3(0, 1, 1));
  const double speed = 2 * 2 * std::numbers::pi * 5 / 4.0;
  for (const path::CameraFrame& frame : sampled.frames) {
    const glm::dvec3 r = frame.position - glm::dvec3(1, 2, 3);
    EXPECT_NEAR(glm::length(r), 5.0, 5e-12) << "frame " << frame.frame;
    EXPECT_NEAR(glm::dot(r, axis), 0.0, 5e-12) << "frame " << frame.frame;
    EXPECT_NEAR(frame.speed, speed, 1e-9 * speed) << "frame " << frame.frame;
  }
  // Equal steps, including the one across the seam.
  const double step = glm::length(sampled.frames[1].position - sampled.frames[0].position);
  for (size_t f = 1; f < sampled.frames.size(); ++f)
    EXPECT_NEAR(glm::length(sampled.frames[f].position - sampled.frames[f - 1].position), step,
                1e-9);
  EXPECT_NEAR(glm::length(sampled.frames.front().position - sampled.frames.back().position), step,
              1e-9);
  // Counter-clockwise about the axis.
  EXPECT_GT(
      glm::dot(glm::cross(sampled.frames[0].position - glm::dvec3(1, 2, 3), sampled.frames[0].gaze),
               axis),
      0.0);
}

TEST(Orbit, ClimbingOrbitIsOpenAndRises) {
  const path::CameraPath path =
      parse("fps: 24\nduration: 3\ncurve: {type: orbit, center: [0, 0, 0], radius: 2, climb: 3}\n");
  EXPECT_FALSE(path.closed());
  const path::SampledPath sampled = path::samplePath(path);
  EXPECT_NEAR(sampled.frames.back().position.z, 3.0, 1e-12);
  EXPECT_NEAR(sampled.frames.front().position.z, 0.0, 1e-12);
  EXPECT_EQ(errorOf("fps: 24\nframes: 9\ncurve: {type: orbit, center: [0, 0, 0], radius: 0}\n"),
            "x.yaml:3:49: error: curve.radius 0 must be greater than 0");
}

TEST(KeyedLens, FovAndRollAtTheKeysAndHeldOutside) {
  const path::CameraPath path = parse(
      "fps: 24\nduration: 4\ncurve: {type: bezier, points: [[0,0,0], [10,0,0]]}\n"
      "camera:\n  fov: [{time: 1, value: 50}, {time: 3, value: 30, ease: in_out}]\n"
      "  roll: [{time: 0, value: 0}, {time: 4, value: 20, ease: linear}]\n");
  const path::SampledPath sampled = path::samplePath(path);
  EXPECT_EQ(sampled.frames[0].fovYDegrees, 50.0);
  EXPECT_EQ(sampled.frames[24].fovYDegrees, 50.0);
  EXPECT_EQ(sampled.frames[48].fovYDegrees, 40.0);  // smoothstep halfway
  EXPECT_EQ(sampled.frames[72].fovYDegrees, 30.0);
  EXPECT_EQ(sampled.frames[96].fovYDegrees, 30.0);
  EXPECT_DOUBLE_EQ(sampled.frames[48].rollDegrees, 10.0);
  EXPECT_EQ(sampled.summary.minFovYDegrees, 30.0);
  EXPECT_EQ(sampled.summary.maxFovYDegrees, 50.0);
  // The roll turns the up about the gaze by the keyed angle.
  const glm::dvec3 up = sampled.frames[48].up;
  EXPECT_NEAR(std::acos(glm::dot(up, glm::dvec3(0, 0, 1))), 10.0 * std::numbers::pi / 180, 1e-12);
}

TEST(KeyedLens, BadKeysAreLocated) {
  const std::string head =
      "fps: 24\nframes: 9\ncurve: {type: bezier, points: [[0,0,0], [1,0,0]]}\n";
  EXPECT_EQ(errorOf(head + "camera: {fov: [{time: 0, value: 50}, {time: 1, value: 190}]}\n"),
            "x.yaml:4:55: error: camera.fov[1].value 190 is out of range; the vertical field of "
            "view must be between 0 and 180 degrees, exclusive");
  EXPECT_EQ(errorOf(head + "camera: {fov: [{time: 2, value: 50}, {time: 1, value: 40}]}\n"),
            "x.yaml:4:45: error: camera.fov[1].time 1 is not after the previous key's 2; key "
            "times must increase");
  EXPECT_EQ(errorOf(head + "camera: {roll: [{time: 0, value: 5, ease: bouncy}]}\n"),
            "x.yaml:4:43: error: camera.roll[0].ease 'bouncy' is not known; it must be 'smooth', "
            "'linear', 'in', 'out' or 'in_out'");
  EXPECT_EQ(errorOf(head + "camera: {fov: [{time: 0}]}\n"),
            "x.yaml:4:16: error: missing key 'camera.fov[0].value'");
}

TEST(MovingTarget, GazeIsTheUnitVectorToTheTargetAtTheSameTime) {
  const path::CameraPath path = parse(
      "fps: 24\nduration: 4\ncurve: {type: orbit, center: [0, 0, 2], radius: 6}\n"
      "camera:\n  look: {curve: {type: interpolate, points: [[0,0,0], [1,1,1], [0,2,0]], "
      "times: [0, 1, 4]}}\n");
  ASSERT_TRUE(path.camera.target);
  const path::SampledPath sampled = path::samplePath(path);
  for (const path::CameraFrame& frame : sampled.frames) {
    ASSERT_TRUE(frame.target);
    const glm::dvec3 expected = glm::normalize(*frame.target - frame.position);
    EXPECT_LT(glm::length(frame.gaze - expected), 1e-12) << "frame " << frame.frame;
  }
  // The target is at its own waypoints at its own times.
  EXPECT_LT(glm::length(*sampled.frames[24].target - glm::dvec3(1, 1, 1)), 1e-12);
  // A closed orbit looking at a target that does not loop: the target's end is held.
  EXPECT_LT(glm::length(*sampled.frames[95].target - glm::dvec3(0, 2, 0)), 0.05);
}

TEST(MovingTarget, ReachingTheTargetFallsBackToTheVelocityAndIsListed) {
  const path::CameraPath path = parse(
      "fps: 2\nframes: 3\ncurve: {type: bezier, points: [[0,0,0], [10,0,0]]}\n"
      "camera:\n  look: {curve: {type: bezier, points: [[10,0,0], [0,0,0]]}}\n");
  const path::SampledPath sampled = path::samplePath(path);
  EXPECT_EQ(sampled.summary.targetReachedFrames, std::vector<int>{1});
  EXPECT_TRUE(sampled.frames[1].targetReached);
  EXPECT_LT(glm::length(sampled.frames[1].gaze - glm::dvec3(1, 0, 0)), 1e-15);
  EXPECT_LT(glm::length(sampled.frames[0].gaze - glm::dvec3(1, 0, 0)), 1e-15);
  EXPECT_LT(glm::length(sampled.frames[2].gaze - glm::dvec3(-1, 0, 0)), 1e-15);
}

}  // namespace
}  // namespace flypath::parse

namespace flypath::parse {
namespace {

// The remaining new errors, each with its whole text.
TEST(AuthoredPathErrors, EveryOtherNewErrorIsLocatedAndSaysWhatIsAllowed) {
  const std::string head = "fps: 24\nframes: 9\n";
  const std::string line = "curve: {type: bezier, points: [[0,0,0],[1,0,0]]}\n";
  const std::pair<std::string, std::string> cases[] = {
      {"curve: {type: bspline, closed: true, order: 3, knots: [0,0,0,1,2,2,2], points: "
       "[[0,0,0],[1,0,0],[1,1,0],[0,1,0]]}\n",
       "x.yaml:3:32: error: curve.closed with explicit knots: the curve must end where it "
       "starts, but it starts at [0, 0, 0] and ends at [0, 1, 0]"},
      {"curve: {type: bspline, order: 2, points: [[0,0,0],[1,0,0],[1,1,0]], waypoint_params: "
       "[0, 0.5, 1]}\n",
       "x.yaml:3:95: error: curve.waypoint_params[2] is 1; waypoint parameters increase from "
       "the start of the domain, 0, to its end, 2"},
      {"curve: {type: bspline, order: 2, points: [[0,0,0],[1,0,0],[1,1,0]], times: [0, 1, 2]}\n",
       "x.yaml:3:76: error: curve.times needs curve.waypoint_params on a 'bspline' curve: the "
       "parameters the times belong to"},
      {"curve: {type: bspline, closed: true, points: [[0,0,0],[1,0,0]], order: 2}\n",
       "x.yaml:3:46: error: a closed curve needs at least 3 control points, got 2"},
      {"curve: {type: orbit, center: [0,0,0], radius: 1, axis: [0,0,0]}\n",
       "x.yaml:3:56: error: curve.axis is the zero vector; give the direction the orbit turns "
       "about, e.g. [0, 0, 1]"},
      {"curve: {type: orbit, center: [0,0,0], radius: 1, turns: 0}\n",
       "x.yaml:3:57: error: curve.turns 0 is out of range; give a non-zero number of turns "
       "(negative turns clockwise), at most 1000"},
      {"curve: {type: interpolate, points: [[0,0,0],[1,0,0]], tangents: [1,0,0]}\n",
       "x.yaml:3:65: error: curve.tangents must be a mapping from point index to a vector, e.g. "
       "{0: [1, 0, 0]}"},
      {line + "camera: {fov: []}\n",
       "x.yaml:4:15: error: camera.fov has no keys; give a number or at least one {time, value}"},
      {line + "camera: {fov: {time: 0}}\n",
       "x.yaml:4:15: error: camera.fov must be a number or a list of keys [{time: 0, value: "
       "...}, ...]"},
      {line + "camera: {look: {at: [1,2,3], curve: {type: bezier, points: [[0,0,0],[1,0,0]]}}}\n",
       "x.yaml:4:37: error: give camera.look either 'at' (a fixed point) or 'curve' (a moving "
       "target), not both"},
  };
  for (const auto& [body, expected] : cases) EXPECT_EQ(errorOf(head + body), expected) << body;
}

}  // namespace
}  // namespace flypath::parse
