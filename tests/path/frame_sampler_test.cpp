// path::samplePath: timing (arc length, parameter, easing), positions, gaze along the velocity
// or toward a point, the frame basis, speed, the velocity-vanishing fallback, roll, the summary
// and the errors for degenerate paths. The references are independent of the code under test:
// Bernstein sums and the recursive Cox-de Boor definition for positions, dense polylines for
// arc length, finite differences for velocity and speed.

#include "path/frame_sampler.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <gtest/gtest.h>

#include "core/error.h"
#include "path/camera_frame.h"
#include "path/up_vector.h"
#include "path_test_support.h"

namespace flypath::path {
namespace {

using testing::angleDegrees;
using testing::isFinite;
using testing::makePath;
using testing::polylineLength;
using testing::referencePoint;
using testing::text;

// Every frame: finite values, unit gaze and up, up orthogonal to gaze, right = gaze x up, and
// (right, up, -gaze) a right-handed orthonormal basis.
void expectOrthonormalFrames(const SampledPath& sampled, const std::string& what) {
  for (const CameraFrame& f : sampled.frames) {
    SCOPED_TRACE(what + ": " + text(f));
    ASSERT_TRUE(isFinite(f.position) && isFinite(f.gaze) && isFinite(f.up) && isFinite(f.right));
    ASSERT_TRUE(std::isfinite(f.t) && std::isfinite(f.s) && std::isfinite(f.speed));
    EXPECT_NEAR(glm::length(f.gaze), 1.0, 1e-12);
    EXPECT_NEAR(glm::length(f.up), 1.0, 1e-12);
    EXPECT_NEAR(glm::length(f.right), 1.0, 1e-12);
    EXPECT_NEAR(glm::dot(f.gaze, f.up), 0.0, 1e-12);
    EXPECT_NEAR(glm::dot(f.gaze, f.right), 0.0, 1e-12);
    EXPECT_NEAR(glm::dot(f.up, f.right), 0.0, 1e-12);
    EXPECT_LT(glm::length(f.right - glm::cross(f.gaze, f.up)), 1e-12);
    // Camera x, y, z = right, up, -gaze: right x up must be -gaze.
    EXPECT_NEAR(glm::dot(glm::cross(f.right, f.up), -f.gaze), 1.0, 1e-12);
  }
}

// The curves every property test runs on, with names for messages.
struct NamedCurve {
  std::string name;
  PathCurve curve;
};

std::vector<NamedCurve> propertyCurves() {
  std::vector<NamedCurve> curves{{"flythrough", testing::flythroughCurve()},
                                 {"vertical loop", testing::verticalLoopCurve()},
                                 {"bezier arc", testing::bezierArcCurve()},
                                 {"orbit circle", testing::orbitCurve()}};
  std::mt19937 rng(testing::kSeed);
  for (int j = 0; j < 12; ++j)
    curves.push_back({"random bspline " + std::to_string(j), testing::randomOpenBSpline(rng)});
  return curves;
}

TEST(FrameSampler, FramesAreFiniteOrthonormalAndRightHanded) {
  for (const NamedCurve& c : propertyCurves())
    for (Timing timing : {Timing::ArcLength, Timing::Parameter}) {
      const SampledPath sampled = samplePath(makePath(c.curve, 97, 24.0, timing));
      expectOrthonormalFrames(sampled, c.name + " " + timingName(timing) + " " + text(c.curve));
    }
}

TEST(FrameSampler, PositionIsTheCurvePointAtT) {
  for (const NamedCurve& c : propertyCurves()) {
    const SampledPath sampled = samplePath(makePath(c.curve, 61));
    for (const CameraFrame& f : sampled.frames) {
      const glm::dvec3 expected = referencePoint(c.curve, f.t);
      EXPECT_LT(glm::length(f.position - expected), 1e-11 * (1.0 + glm::length(expected)))
          << c.name << " " << text(f) << " reference " << text(expected);
    }
  }
}

TEST(FrameSampler, GazeIsUnitAndAlongTheVelocity) {
  for (const NamedCurve& c : propertyCurves()) {
    if (c.name.rfind("random", 0) == 0) continue;  // random control polygons may have cusps
    const spline::ParamRange domain = c.curve.domain();
    const SampledPath sampled = samplePath(makePath(c.curve, 401, 24.0, Timing::Parameter));
    const std::vector<CameraFrame>& frames = sampled.frames;
    for (size_t j = 0; j < frames.size(); ++j) {
      const CameraFrame& f = frames[j];
      EXPECT_NEAR(glm::length(f.gaze), 1.0, 1e-14) << c.name << " " << text(f);
      // Against a central difference of the reference curve at t (one-sided at the ends).
      const double h = 1e-6 * domain.length();
      const double a = std::max(domain.begin, f.t - h);
      const double b = std::min(domain.end, f.t + h);
      const glm::dvec3 velocity = referencePoint(c.curve, b) - referencePoint(c.curve, a);
      EXPECT_LT(angleDegrees(f.gaze, velocity), 1e-3)
          << c.name << " " << text(f) << " finite-difference velocity " << text(velocity);
      // Against the central difference of the neighbouring frames' positions (equal steps in t).
      if (j > 0 && j + 1 < frames.size()) {
        const glm::dvec3 chord = frames[j + 1].position - frames[j - 1].position;
        EXPECT_LT(angleDegrees(f.gaze, chord), 0.05)
            << c.name << " " << text(f) << " chord of neighbours " << text(chord);
        EXPECT_GT(glm::dot(f.gaze, chord), 0.0) << c.name << " " << text(f);
      }
    }
  }
}

TEST(FrameSampler, ArcLengthTimingSpacesFramesEquallyByAnIndependentMeasure) {
  for (const NamedCurve& c : propertyCurves()) {
    const int frameCount = 49;
    const SampledPath sampled = samplePath(makePath(c.curve, frameCount));
    const std::vector<CameraFrame>& frames = sampled.frames;
    const double total =
        polylineLength(c.curve, c.curve.domain().begin, c.curve.domain().end, 4000);
    EXPECT_NEAR(sampled.summary.length, total, 1e-7 * total) << c.name << " " << text(c.curve);
    const double step = total / (frameCount - 1);
    double walked = 0.0;
    for (size_t j = 1; j < frames.size(); ++j) {
      // The length of the curve between consecutive frames, by a dense polyline through
      // reference points between their parameters.
      const double between = polylineLength(c.curve, frames[j - 1].t, frames[j].t, 400);
      walked += between;
      EXPECT_NEAR(between, step, 1e-6 * step)
          << c.name << " between frames " << j - 1 << " and " << j << ": " << text(frames[j]);
      EXPECT_NEAR(frames[j].s, walked, 1e-6 * step) << c.name << " " << text(frames[j]);
      EXPECT_NEAR(frames[j].s, j * sampled.summary.length / (frameCount - 1),
                  1e-12 * sampled.summary.length)
          << c.name << " " << text(frames[j]);
    }
  }
}

TEST(FrameSampler, ParameterTimingMovesTUniformlyInTime) {
  for (const NamedCurve& c : propertyCurves()) {
    const spline::ParamRange domain = c.curve.domain();
    const int frameCount = 33;
    const SampledPath sampled = samplePath(makePath(c.curve, frameCount, 30.0, Timing::Parameter));
    for (const CameraFrame& f : sampled.frames) {
      const double expected = domain.begin + domain.length() * f.frame / (frameCount - 1);
      EXPECT_NEAR(f.t, expected, 1e-14 * (1.0 + std::abs(expected))) << c.name << " " << text(f);
      // s is the arc length from the start to t, by an independent polyline.
      const double s = polylineLength(c.curve, domain.begin, f.t, 2000);
      EXPECT_NEAR(f.s, s, 1e-7 * (1.0 + sampled.summary.length)) << c.name << " " << text(f);
    }
    EXPECT_EQ(sampled.frames.back().t, domain.end) << c.name;
  }
}

TEST(FrameSampler, TimeIsFrameOverFps) {
  const SampledPath sampled = samplePath(makePath(testing::flythroughCurve(), 145, 24.0));
  ASSERT_EQ(sampled.frames.size(), 145u);
  for (const CameraFrame& f : sampled.frames) {
    EXPECT_EQ(f.frame, &f - sampled.frames.data());
    EXPECT_DOUBLE_EQ(f.timeSeconds, f.frame / 24.0) << text(f);
  }
  EXPECT_DOUBLE_EQ(sampled.frames.back().timeSeconds, 6.0);
  EXPECT_DOUBLE_EQ(sampled.summary.durationSeconds, 6.0);
}

TEST(FrameSampler, StandardKnotsInterpolateTheEndPoints) {
  const std::vector<NamedCurve> curves{
      {"flythrough", testing::flythroughCurve()},
      {"vertical loop", testing::verticalLoopCurve()},
      {"bezier arc", testing::bezierArcCurve()},
      {"orbit circle", testing::orbitCurve()},
      {"quadratic",
       testing::openBSpline({{0, 0, 0}, {5, 1, 2}, {7, 7, 0}, {1, 9, -3}, {-2, 4, 1}}, 3)}};
  for (const NamedCurve& c : curves)
    for (Timing timing : {Timing::ArcLength, Timing::Parameter}) {
      const SampledPath sampled = samplePath(makePath(c.curve, 10, 24.0, timing));
      const std::vector<glm::dvec3>& points = c.curve.controlPoints();
      const CameraFrame& first = sampled.frames.front();
      const CameraFrame& last = sampled.frames.back();
      EXPECT_LT(glm::length(first.position - points.front()),
                1e-12 * glm::length(points.front()) + 1e-14)
          << c.name << " " << text(first);
      EXPECT_LT(glm::length(last.position - points.back()),
                1e-12 * glm::length(points.back()) + 1e-14)
          << c.name << " " << text(last);
      EXPECT_EQ(first.t, c.curve.domain().begin) << c.name;
      EXPECT_EQ(last.t, c.curve.domain().end) << c.name;
      EXPECT_EQ(first.s, 0.0) << c.name;
      EXPECT_EQ(last.s, sampled.summary.length) << c.name;
    }
}

TEST(FrameSampler, ArcLengthTimingHasConstantSpeed) {
  for (const NamedCurve& c : propertyCurves()) {
    const SampledPath sampled = samplePath(makePath(c.curve, 121, 30.0));
    const double expected = sampled.summary.length / 4.0;  // 120 frames at 30 fps
    for (const CameraFrame& f : sampled.frames)
      EXPECT_NEAR(f.speed, expected, 1e-12 * expected) << c.name << " " << text(f);
    EXPECT_NEAR(sampled.summary.minSpeed, expected, 1e-12 * expected);
    EXPECT_NEAR(sampled.summary.maxSpeed, expected, 1e-12 * expected);
  }
}

// The speed column against |dp/dtime| from central differences of the frame positions over
// time (one-sided at the ends), for every timing and easing.
TEST(FrameSampler, SpeedIsThePositionDerivativeInTime) {
  const Easing easings[] = {Easing::None, Easing::In, Easing::Out, Easing::InOut};
  const std::vector<NamedCurve> curves{{"flythrough", testing::flythroughCurve()},
                                       {"bezier arc", testing::bezierArcCurve()},
                                       {"vertical loop", testing::verticalLoopCurve()}};
  for (const NamedCurve& c : curves)
    for (Timing timing : {Timing::ArcLength, Timing::Parameter})
      for (Easing easing : easings) {
        const double fps = 200.0;
        const SampledPath sampled = samplePath(makePath(c.curve, 2001, fps, timing, easing));
        const std::vector<CameraFrame>& frames = sampled.frames;
        const double typical = sampled.summary.length / sampled.summary.durationSeconds;
        for (size_t j = 1; j + 1 < frames.size(); ++j) {
          const double difference =
              glm::length(frames[j + 1].position - frames[j - 1].position) / (2.0 / fps);
          EXPECT_NEAR(frames[j].speed, difference, 1e-4 * typical)
              << c.name << " " << timingName(timing) << " easing " << easingName(easing) << " "
              << text(frames[j]);
        }
        // The ends: second-order one-sided differences.
        const glm::dvec3 startVelocity =
            (-3.0 * frames[0].position + 4.0 * frames[1].position - frames[2].position) * fps / 2.0;
        EXPECT_NEAR(frames[0].speed, glm::length(startVelocity), 1e-4 * typical)
            << c.name << " " << timingName(timing) << " easing " << easingName(easing);
        const size_t n = frames.size() - 1;
        const glm::dvec3 endVelocity =
            (3.0 * frames[n].position - 4.0 * frames[n - 1].position + frames[n - 2].position) *
            fps / 2.0;
        EXPECT_NEAR(frames[n].speed, glm::length(endVelocity), 1e-4 * typical)
            << c.name << " " << timingName(timing) << " easing " << easingName(easing);
      }
}

TEST(FrameSampler, InOutEasingStartsAndEndsAtRestWithMonotoneS) {
  for (Timing timing : {Timing::ArcLength, Timing::Parameter}) {
    const SampledPath sampled =
        samplePath(makePath(testing::flythroughCurve(), 145, 24.0, timing, Easing::InOut));
    const std::vector<CameraFrame>& frames = sampled.frames;
    EXPECT_EQ(frames.front().speed, 0.0) << timingName(timing);
    EXPECT_EQ(frames.back().speed, 0.0) << timingName(timing);
    EXPECT_EQ(sampled.summary.minSpeed, 0.0);
    for (size_t j = 1; j < frames.size(); ++j) {
      EXPECT_GT(frames[j].s, frames[j - 1].s) << timingName(timing) << " " << text(frames[j]);
      EXPECT_GT(frames[j].t, frames[j - 1].t) << timingName(timing) << " " << text(frames[j]);
    }
    // Slow at both ends, fastest in the middle.
    EXPECT_LT(frames[1].speed, 0.1 * sampled.summary.maxSpeed);
    EXPECT_LT(frames[143].speed, 0.1 * sampled.summary.maxSpeed);
  }
  // Arc-length timing: s = smoothstep(x) * length exactly, peak speed 1.5 length / duration.
  const SampledPath sampled =
      samplePath(makePath(testing::flythroughCurve(), 145, 24.0, Timing::ArcLength, Easing::InOut));
  const double length = sampled.summary.length;
  for (const CameraFrame& f : sampled.frames) {
    const double x = f.frame / 144.0;
    EXPECT_NEAR(f.s, x * x * (3 - 2 * x) * length, 1e-12 * length) << text(f);
    EXPECT_NEAR(f.speed, 6 * x * (1 - x) * length / 6.0, 1e-12 * length) << text(f);
  }
  EXPECT_NEAR(sampled.summary.maxSpeed, 1.5 * length / 6.0, 1e-12 * length);
}

TEST(FrameSampler, EaseInAndOutRestAtOneEndOnly) {
  const SampledPath in =
      samplePath(makePath(testing::flythroughCurve(), 97, 24.0, Timing::ArcLength, Easing::In));
  const SampledPath out =
      samplePath(makePath(testing::flythroughCurve(), 97, 24.0, Timing::ArcLength, Easing::Out));
  const double cruise = in.summary.length / 4.0;  // 96 frames at 24 fps
  EXPECT_EQ(in.frames.front().speed, 0.0);
  EXPECT_NEAR(in.frames.back().speed, cruise, 1e-12 * cruise);
  EXPECT_NEAR(out.frames.front().speed, cruise, 1e-12 * cruise);
  EXPECT_EQ(out.frames.back().speed, 0.0);
  for (size_t j = 1; j < in.frames.size(); ++j) {
    EXPECT_GT(in.frames[j].s, in.frames[j - 1].s) << text(in.frames[j]);
    EXPECT_GT(out.frames[j].s, out.frames[j - 1].s) << text(out.frames[j]);
    // Ease-in lags behind uniform progress, ease-out runs ahead.
    const double uniform = in.summary.length * j / 96.0;
    if (j < 96) {
      EXPECT_LT(in.frames[j].s, uniform) << text(in.frames[j]);
      EXPECT_GT(out.frames[j].s, uniform) << text(out.frames[j]);
    }
  }
}

TEST(FrameSampler, SummaryDescribesThePath) {
  const SampledPath sampled =
      samplePath(makePath(testing::bezierArcCurve(), 96, 24.0, Timing::Parameter));
  const PathSummary& s = sampled.summary;
  EXPECT_EQ(s.frameCount, 96);
  EXPECT_EQ(sampled.frames.size(), 96u);
  EXPECT_DOUBLE_EQ(s.fps, 24.0);
  EXPECT_DOUBLE_EQ(s.durationSeconds, 95.0 / 24.0);
  const double length = polylineLength(testing::bezierArcCurve(), 0.0, 1.0, 20000);
  EXPECT_NEAR(s.length, length, 1e-9 * length);
  double lo = INFINITY;
  double hi = 0.0;
  for (const CameraFrame& f : sampled.frames) {
    lo = std::min(lo, f.speed);
    hi = std::max(hi, f.speed);
  }
  EXPECT_EQ(s.minSpeed, lo);
  EXPECT_EQ(s.maxSpeed, hi);
  EXPECT_LT(s.minSpeed, s.maxSpeed);  // parameter timing of an uneven control polygon
  EXPECT_TRUE(s.velocityFallbackFrames.empty());
  // The Bezier's speed in time is |P'(t)| (1 / duration) with P'(t) from the hodograph.
  const std::vector<glm::dvec3> p = testing::bezierArcCurve().controlPoints();
  for (const CameraFrame& f : sampled.frames) {
    const double t = f.t;
    const glm::dvec3 velocity = 3.0 * ((1 - t) * (1 - t) * (p[1] - p[0]) +
                                       2 * (1 - t) * t * (p[2] - p[1]) + t * t * (p[3] - p[2]));
    EXPECT_NEAR(f.speed, glm::length(velocity) / s.durationSeconds, 1e-12 * s.maxSpeed) << text(f);
  }
}

// --- Gaze toward a point: the orbit --------------------------------------------------------

TEST(FrameSampler, OrbitLooksAtItsPointWithConstantSpeedAndLength2PiR) {
  CameraPath path = makePath(testing::orbitCurve(), 193, 24.0);  // paths/orbit.yaml
  const glm::dvec3 at(0, 0, 1);
  const glm::dvec3 center(0, 0, 4);
  path.camera.lookAt = at;
  const SampledPath sampled = samplePath(path);
  const double length = 2 * std::numbers::pi * 12;
  EXPECT_NEAR(sampled.summary.length, length, 1e-10 * length);
  EXPECT_NEAR(sampled.summary.minSpeed, length / 8.0, 1e-9);
  EXPECT_NEAR(sampled.summary.maxSpeed, length / 8.0, 1e-9);
  EXPECT_TRUE(sampled.summary.velocityFallbackFrames.empty());
  EXPECT_TRUE(sampled.summary.nearVerticalFrames.empty());
  expectOrthonormalFrames(sampled, "orbit");
  for (const CameraFrame& f : sampled.frames) {
    EXPECT_NEAR(glm::length(f.position - center), 12.0, 1e-12) << text(f);
    EXPECT_NEAR(f.position.z, 4.0, 1e-12) << text(f);
    const glm::dvec3 expected = glm::normalize(at - f.position);
    EXPECT_LT(glm::length(f.gaze - expected), 1e-14) << text(f);
    // Level: up is world up made orthogonal to the gaze, on the upper side.
    const glm::dvec3 level = glm::normalize(glm::dvec3(0, 0, 1) - expected.z * expected);
    EXPECT_LT(glm::length(f.up - level), 1e-12) << text(f);
    EXPECT_GT(f.up.z, 0.0);
    // Counter-clockwise seen from above, at angle 2 pi s / length.
    const double angle = 2 * std::numbers::pi * f.s / length;
    EXPECT_LT(glm::length(f.position -
                          (center + 12.0 * glm::dvec3(std::cos(angle), std::sin(angle), 0.0))),
              1e-9)
        << text(f);
  }
  // Equal angles between frames: 360 degrees / 192.
  for (size_t j = 1; j < sampled.frames.size(); ++j)
    EXPECT_NEAR(
        angleDegrees(sampled.frames[j].position - center, sampled.frames[j - 1].position - center),
        360.0 / 192.0, 1e-8)
        << text(sampled.frames[j]);
}

TEST(FrameSampler, LookAtOnTheCameraPositionIsAnError) {
  CameraPath path = makePath(testing::flythroughCurve(), 20);
  path.camera.lookAt = glm::dvec3(-5, -1, 3);  // the last control point, reached at frame 19
  try {
    samplePath(path);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "x.yaml:12:13: error: camera.look.at is on the path: the camera reaches it at frame "
              "19 (t = 4); the look-at point must stay away from the camera");
  }
}

TEST(FrameSampler, ZeroLengthCurveIsAnError) {
  const CameraPath path =
      makePath(testing::openBSpline({{1, 2, 3}, {1, 2, 3}, {1, 2, 3}, {1, 2, 3}}), 20);
  try {
    samplePath(path);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "x.yaml:7:11: error: the curve has zero length (its control points coincide); a "
              "camera path must move");
  }
  const CameraPath bezier = makePath(PathCurve(spline::BezierCurve{{{5, 5, 5}, {5, 5, 5}}}), 2);
  EXPECT_THROW(samplePath(bezier), Error);
}

// --- The velocity-vanishing fallback -------------------------------------------------------

// Checks frame `f` of `sampled`: a fallback frame with a finite unit gaze along `expected`
// (within `toleranceDegrees`) and within `jumpDegrees` of the gaze of frame `neighbour`, whose
// up differs by no more than levelling turns it in one frame (at 24 fps).
void expectFallback(const SampledPath& sampled, int f, const glm::dvec3& expected,
                    double toleranceDegrees, int neighbour, double jumpDegrees,
                    const std::string& what) {
  ASSERT_LT(static_cast<size_t>(f), sampled.frames.size()) << what;
  const CameraFrame& frame = sampled.frames[f];
  SCOPED_TRACE(what + ": " + text(frame));
  EXPECT_TRUE(frame.velocityFallback);
  ASSERT_TRUE(isFinite(frame.gaze) && isFinite(frame.up) && isFinite(frame.right));
  EXPECT_NEAR(glm::length(frame.gaze), 1.0, 1e-14);
  EXPECT_LT(angleDegrees(frame.gaze, expected), toleranceDegrees) << "expected " << text(expected);
  const CameraFrame& next = sampled.frames[neighbour];
  EXPECT_LT(angleDegrees(frame.gaze, next.gaze), jumpDegrees) << "neighbour " << text(next);
  EXPECT_LE(angleDegrees(frame.up, next.up), jumpDegrees + kLevellingDegreesPerSecond / 24.0 + 1e-9)
      << "neighbour " << text(next);
  const std::vector<int>& listed = sampled.summary.velocityFallbackFrames;
  EXPECT_NE(std::find(listed.begin(), listed.end(), f), listed.end());
  expectOrthonormalFrames(sampled, what);
}

TEST(FrameSampler, FallbackWhenTheFirstThreeBSplinePointsCoincide) {
  // P(t) = P0 + N_3(t) (P3 - P0) on the first piece: a straight start toward P3, at rest at t=0.
  const PathCurve curve =
      testing::openBSpline({{1, 1, 1}, {1, 1, 1}, {1, 1, 1}, {5, 3, 2}, {9, -2, 4}, {12, 0, 6}});
  const glm::dvec3 expected = glm::normalize(glm::dvec3(4, 2, 1));
  for (Timing timing : {Timing::ArcLength, Timing::Parameter}) {
    const SampledPath sampled = samplePath(makePath(curve, 60, 24.0, timing));
    const std::string what = std::string("first three points coincide, ") + timingName(timing);
    expectFallback(sampled, 0, expected, 1e-9, 1, 1e-6, what);
    EXPECT_EQ(sampled.summary.velocityFallbackFrames, std::vector<int>{0}) << what;
    EXPECT_EQ(sampled.frames[0].position, glm::dvec3(1, 1, 1)) << what;
    if (timing == Timing::Parameter) {
      EXPECT_EQ(sampled.frames[0].speed, 0.0) << what;
    }
  }
}

TEST(FrameSampler, FallbackForABezierWithP0EqualToP1) {
  // P'(0) = 0, P''(0) = 6 (P2 - P0): the camera leaves toward P2.
  const PathCurve curve =
      PathCurve(spline::BezierCurve{{{0, 0, 0}, {0, 0, 0}, {6, 4, 1}, {10, 0, 2}}});
  const SampledPath sampled = samplePath(makePath(curve, 200, 24.0, Timing::Parameter));
  expectFallback(sampled, 0, glm::normalize(glm::dvec3(6, 4, 1)), 1e-9, 1, 1.0, "bezier P0 = P1");
  EXPECT_EQ(sampled.summary.velocityFallbackFrames, std::vector<int>{0});
}

TEST(FrameSampler, FallbackForABezierThatStopsAtItsEnd) {
  // P'(1) = 0, P''(1) = 6 (P1 - P3): the camera arrives along P3 - P1.
  const PathCurve curve =
      PathCurve(spline::BezierCurve{{{0, 0, 0}, {4, 6, 1}, {10, 2, 3}, {10, 2, 3}}});
  const SampledPath sampled = samplePath(makePath(curve, 200, 24.0, Timing::Parameter));
  expectFallback(sampled, 199, glm::normalize(glm::dvec3(6, -4, 2)), 1e-9, 198, 1.0,
                 "bezier P2 = P3");
  EXPECT_EQ(sampled.summary.velocityFallbackFrames, std::vector<int>{199});
}

TEST(FrameSampler, FallbackAtACornerInTheMiddle) {
  // A triple control point C at t = 2 of [0, 4]: the curve stops at C and leaves along D - C
  // (on [2, 3] it is C + N_5(t) (D - C), a straight line).
  const glm::dvec3 c(5, 0, 2);
  const glm::dvec3 d(5, 6, 3);
  const PathCurve curve = testing::openBSpline({{0, 0, 0}, {3, -1, 1}, c, c, c, d, {9, 9, 4}});
  const SampledPath sampled = samplePath(makePath(curve, 41, 24.0, Timing::Parameter));
  ASSERT_EQ(sampled.frames[20].t, 2.0);
  EXPECT_LT(glm::length(sampled.frames[20].position - c), 1e-12);
  EXPECT_EQ(sampled.frames[20].speed, 0.0);
  expectFallback(sampled, 20, glm::normalize(d - c), 1e-9, 21, 1e-6, "corner");
  EXPECT_EQ(sampled.summary.velocityFallbackFrames, std::vector<int>{20});
}

TEST(FrameSampler, FallbackAtACuspWhereTheMotionReverses) {
  // The camera flies along +x to C, stops, and flies back and to the side: the limit
  // direction is the one it leaves along.
  const glm::dvec3 c(10, 0, 0);
  const glm::dvec3 d(2, 4, 0);
  const PathCurve curve = testing::openBSpline({{0, 0, 0}, {5, 0, 0}, c, c, c, d, {0, 8, 0}});
  const SampledPath sampled = samplePath(makePath(curve, 41, 24.0, Timing::Parameter));
  expectFallback(sampled, 20, glm::normalize(d - c), 1e-9, 21, 1e-6, "cusp");
  EXPECT_GT(angleDegrees(sampled.frames[19].gaze, sampled.frames[20].gaze), 90.0);
  EXPECT_EQ(sampled.summary.velocityFallbackFrames, std::vector<int>{20});
}

TEST(FrameSampler, FallbackWhenTheCurveStandsStillOverAWholePiece) {
  // The first four points coincide: the first piece is a single point.
  const PathCurve curve = testing::openBSpline(
      {{1, 1, 1}, {1, 1, 1}, {1, 1, 1}, {1, 1, 1}, {4, 5, 1}, {8, 5, 3}, {9, 9, 9}});
  for (Timing timing : {Timing::ArcLength, Timing::Parameter}) {
    const SampledPath sampled = samplePath(makePath(curve, 81, 24.0, timing));
    const std::string what = std::string("first piece stands still, ") + timingName(timing);
    // On [1, 2] the curve is P0 + N_4(t) (P4 - P0): it first moves toward P4.
    expectFallback(sampled, 0, glm::normalize(glm::dvec3(3, 4, 0)), 1e-6, 1, 1.0, what);
  }
}

TEST(FrameSampler, NoFallbackWithALookAtPoint) {
  CameraPath path =
      makePath(testing::openBSpline({{1, 1, 1}, {1, 1, 1}, {1, 1, 1}, {5, 3, 2}, {9, -2, 4}}), 30);
  path.camera.lookAt = glm::dvec3(0, 10, 0);
  const SampledPath sampled = samplePath(path);
  EXPECT_TRUE(sampled.summary.velocityFallbackFrames.empty());
  EXPECT_LT(glm::length(sampled.frames[0].gaze - glm::normalize(glm::dvec3(-1, 9, -1))), 1e-14);
}

// --- Up, roll and the camera transform ------------------------------------------------------

TEST(FrameSampler, UpIsLevelWhereThePathIsNotSteep) {
  // The flythrough climbs at most a few degrees: up is world up made orthogonal to the gaze.
  for (const glm::dvec3& worldUp : {glm::dvec3(0, 0, 1), glm::dvec3(0, 0, 2)}) {
    CameraPath path = makePath(testing::flythroughCurve(), 145);
    path.camera.worldUp = glm::normalize(worldUp);
    const SampledPath sampled = samplePath(path);
    for (const CameraFrame& f : sampled.frames) {
      const glm::dvec3 level = glm::normalize(glm::dvec3(0, 0, 1) - f.gaze.z * f.gaze);
      EXPECT_LT(glm::length(f.up - level), 1e-12) << text(f);
    }
    EXPECT_TRUE(sampled.summary.nearVerticalFrames.empty());
  }
}

TEST(FrameSampler, UpFollowsAnotherWorldUp) {
  // A y-up world: the same path rotated so that z becomes y keeps the same camera.
  auto zToY = [](const glm::dvec3& p) { return glm::dvec3(p.x, p.z, -p.y); };
  const PathCurve flythrough = testing::flythroughCurve();
  std::vector<glm::dvec3> points;
  for (const glm::dvec3& p : flythrough.controlPoints()) points.push_back(zToY(p));
  CameraPath path = makePath(testing::openBSpline(points), 73);
  path.camera.worldUp = glm::dvec3(0, 1, 0);
  const SampledPath rotated = samplePath(path);
  const SampledPath original = samplePath(makePath(testing::flythroughCurve(), 73));
  for (size_t j = 0; j < rotated.frames.size(); ++j) {
    EXPECT_LT(glm::length(rotated.frames[j].gaze - zToY(original.frames[j].gaze)), 1e-12);
    EXPECT_LT(glm::length(rotated.frames[j].up - zToY(original.frames[j].up)), 1e-12)
        << text(rotated.frames[j]) << " vs " << text(original.frames[j]);
  }
}

TEST(FrameSampler, RollTurnsUpAboutTheGazeTowardRight) {
  for (double degrees : {30.0, -45.0, 90.0, 180.0}) {
    CameraPath path = makePath(testing::flythroughCurve(), 49);
    const SampledPath level = samplePath(path);
    path.camera.rollDegrees = degrees;
    const SampledPath rolled = samplePath(path);
    expectOrthonormalFrames(rolled, "roll " + std::to_string(degrees));
    const double radians = degrees * std::numbers::pi / 180.0;
    for (size_t j = 0; j < rolled.frames.size(); ++j) {
      const CameraFrame& a = level.frames[j];
      const CameraFrame& b = rolled.frames[j];
      EXPECT_EQ(b.gaze, a.gaze) << text(b);
      EXPECT_EQ(b.position, a.position) << text(b);
      // Positive roll banks right: up turns toward the unrolled right = gaze x up.
      const glm::dvec3 expected = std::cos(radians) * a.up + std::sin(radians) * a.right;
      EXPECT_LT(glm::length(b.up - expected), 1e-12) << "roll " << degrees << " " << text(b);
      EXPECT_NEAR(angleDegrees(a.up, b.up), std::abs(degrees), 1e-9) << text(b);
    }
  }
}

TEST(FrameSampler, PositiveRollLowersTheRightSide) {
  // Flying along +x with z up, right is -y; a 20 degree bank to the right lowers right's end.
  CameraPath path = makePath(testing::openBSpline({{0, 0, 0}, {10, 0, 0}}, 2), 5);
  path.camera.rollDegrees = 20.0;
  const SampledPath sampled = samplePath(path);
  for (const CameraFrame& f : sampled.frames) {
    EXPECT_LT(glm::length(f.gaze - glm::dvec3(1, 0, 0)), 1e-15);
    const double r = 20.0 * std::numbers::pi / 180.0;
    EXPECT_LT(glm::length(f.up - glm::dvec3(0, -std::sin(r), std::cos(r))), 1e-15) << text(f);
    EXPECT_LT(f.right.z, 0.0) << text(f);
  }
}

TEST(FrameSampler, WorldFromCameraMapsCameraAxesOntoTheFrame) {
  CameraPath path = makePath(testing::verticalLoopCurve(), 61);
  path.camera.rollDegrees = 12.5;
  const SampledPath sampled = samplePath(path);
  for (const CameraFrame& f : sampled.frames) {
    const glm::dmat4 m = worldFromCamera(f);
    const glm::dvec4 forward = m * glm::dvec4(0, 0, -1, 0);
    const glm::dvec4 up = m * glm::dvec4(0, 1, 0, 0);
    const glm::dvec4 right = m * glm::dvec4(1, 0, 0, 0);
    const glm::dvec4 origin = m * glm::dvec4(0, 0, 0, 1);
    EXPECT_LT(glm::length(glm::dvec3(forward) - f.gaze), 1e-15) << text(f);
    EXPECT_LT(glm::length(glm::dvec3(up) - f.up), 1e-15) << text(f);
    EXPECT_LT(glm::length(glm::dvec3(right) - f.right), 1e-15) << text(f);
    EXPECT_LT(glm::length(glm::dvec3(origin) - f.position), 1e-15) << text(f);
    EXPECT_EQ(origin.w, 1.0);
    EXPECT_NEAR(glm::determinant(m), 1.0, 1e-12) << text(f);
    // A point 3 units in front of the camera lies on its line of sight.
    const glm::dvec4 ahead = m * glm::dvec4(0, 0, -3, 1);
    EXPECT_LT(glm::length(glm::dvec3(ahead) - (f.position + 3.0 * f.gaze)), 1e-12) << text(f);
  }
}

}  // namespace
}  // namespace flypath::path
