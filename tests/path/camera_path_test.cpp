// path/camera_path.h: the easing curves, their slopes, the duration, and the names.

#include "path/camera_path.h"

#include <gtest/gtest.h>

#include "path_test_support.h"

namespace flypath::path {
namespace {

const Easing kEasings[] = {Easing::None, Easing::In, Easing::Out, Easing::InOut};

TEST(Easing, StartsAtZeroEndsAtOneAndIsMonotone) {
  for (Easing easing : kEasings) {
    EXPECT_EQ(ease(easing, 0.0), 0.0) << easingName(easing);
    EXPECT_EQ(ease(easing, 1.0), 1.0) << easingName(easing);
    double previous = 0.0;
    for (int j = 1; j <= 1000; ++j) {
      const double x = j / 1000.0;
      const double e = ease(easing, x);
      EXPECT_GT(e, previous) << easingName(easing) << " x=" << x;
      EXPECT_LE(e, 1.0) << easingName(easing) << " x=" << x;
      previous = e;
    }
    // Clamped outside [0, 1].
    EXPECT_EQ(ease(easing, -0.5), 0.0) << easingName(easing);
    EXPECT_EQ(ease(easing, 1.5), 1.0) << easingName(easing);
  }
}

TEST(Easing, SlopeIsTheDerivative) {
  for (Easing easing : kEasings)
    for (int j = 1; j < 100; ++j) {
      const double x = j / 100.0;
      const double h = 1e-6;
      const double difference = (ease(easing, x + h) - ease(easing, x - h)) / (2 * h);
      EXPECT_NEAR(easeSlope(easing, x), difference, 1e-8) << easingName(easing) << " x=" << x;
    }
}

TEST(Easing, RestsWhereItEases) {
  EXPECT_EQ(easeSlope(Easing::None, 0.0), 1.0);
  EXPECT_EQ(easeSlope(Easing::None, 1.0), 1.0);
  EXPECT_EQ(easeSlope(Easing::In, 0.0), 0.0);
  EXPECT_EQ(easeSlope(Easing::In, 1.0), 1.0);
  EXPECT_EQ(easeSlope(Easing::Out, 0.0), 1.0);
  EXPECT_EQ(easeSlope(Easing::Out, 1.0), 0.0);
  EXPECT_EQ(easeSlope(Easing::InOut, 0.0), 0.0);
  EXPECT_EQ(easeSlope(Easing::InOut, 1.0), 0.0);
  EXPECT_EQ(easeSlope(Easing::InOut, 0.5), 1.5);
  EXPECT_EQ(ease(Easing::InOut, 0.5), 0.5);  // symmetric
  EXPECT_DOUBLE_EQ(ease(Easing::InOut, 0.25), 0.15625);
  // In and out mirror each other: out(x) = 1 - in(1 - x).
  for (int j = 0; j <= 20; ++j) {
    const double x = j / 20.0;
    EXPECT_NEAR(ease(Easing::Out, x), 1.0 - ease(Easing::In, 1.0 - x), 1e-15) << "x=" << x;
  }
}

TEST(CameraPath, DurationIsTheTimeOfTheLastFrame) {
  CameraPath path = testing::makePath(testing::flythroughCurve(), 145, 24.0);
  EXPECT_DOUBLE_EQ(path.durationSeconds(), 6.0);
  path.frameCount = 2;
  path.fps = 0.5;
  EXPECT_DOUBLE_EQ(path.durationSeconds(), 2.0);
}

TEST(CameraPath, Names) {
  EXPECT_STREQ(timingName(Timing::ArcLength), "arclength");
  EXPECT_STREQ(timingName(Timing::Parameter), "parameter");
  EXPECT_STREQ(easingName(Easing::None), "none");
  EXPECT_STREQ(easingName(Easing::In), "in");
  EXPECT_STREQ(easingName(Easing::Out), "out");
  EXPECT_STREQ(easingName(Easing::InOut), "in_out");
}

}  // namespace
}  // namespace flypath::path
