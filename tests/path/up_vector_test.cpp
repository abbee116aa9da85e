// path/up_vector.h: carrying up by the smallest rotation, levelling against world up, the
// first frame's up, and roll. References: quaternion rotations from GLM (not Rodrigues'
// formula as in the code), closed forms, and fixed-seed random property tests.

#include "path/up_vector.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>

#include "path_test_support.h"

namespace flypath::path {
namespace {

using testing::angleDegrees;
using testing::text;

constexpr double kPi = std::numbers::pi;

glm::dvec3 randomUnit(std::mt19937& rng) {
  std::normal_distribution<double> normal;
  for (;;) {
    const glm::dvec3 v(normal(rng), normal(rng), normal(rng));
    if (glm::length(v) > 1e-3) return glm::normalize(v);
  }
}

glm::dvec3 randomOrthogonalUnit(std::mt19937& rng, const glm::dvec3& to) {
  for (;;) {
    const glm::dvec3 v = randomUnit(rng);
    const glm::dvec3 w = v - glm::dot(v, to) * to;
    if (glm::length(w) > 1e-3) return glm::normalize(w);
  }
}

// The unit vector at `elevationDegrees` above the horizontal plane z = 0, in azimuth
// `azimuthDegrees` from +x.
glm::dvec3 direction(double elevationDegrees, double azimuthDegrees) {
  const double e = elevationDegrees * kPi / 180.0;
  const double a = azimuthDegrees * kPi / 180.0;
  return {std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e)};
}

const glm::dvec3 kZ(0, 0, 1);

// --- carryUp --------------------------------------------------------------------------------

TEST(CarryUp, IsTheSmallestRotationTakingOneGazeToTheOther) {
  std::mt19937 rng(testing::kSeed);
  for (int i = 0; i < 1000; ++i) {
    const glm::dvec3 from = randomUnit(rng);
    const glm::dvec3 to = randomUnit(rng);
    const glm::dvec3 up = randomOrthogonalUnit(rng, from);
    const glm::dvec3 carried = carryUp(from, up, to);
    // The rotation about from x to by the angle between them, as a quaternion.
    const glm::dvec3 axis = glm::normalize(glm::cross(from, to));
    const double angle = std::acos(std::clamp(glm::dot(from, to), -1.0, 1.0));
    const glm::dquat rotation = glm::angleAxis(angle, axis);
    ASSERT_LT(glm::length(rotation * from - to), 1e-9);
    const glm::dvec3 expected = rotation * up;
    EXPECT_LT(glm::length(carried - expected), 1e-9)
        << "from " << text(from) << " up " << text(up) << " to " << text(to) << " got "
        << text(carried) << " expected " << text(expected);
    EXPECT_NEAR(glm::length(carried), 1.0, 1e-14);
    EXPECT_NEAR(glm::dot(carried, to), 0.0, 1e-14);
  }
}

TEST(CarryUp, KeepsUpForTheSameGazeAndAnExactReversal) {
  const glm::dvec3 gaze = glm::normalize(glm::dvec3(1, 2, 0.5));
  const glm::dvec3 up = glm::normalize(kZ - glm::dot(kZ, gaze) * gaze);
  EXPECT_LT(glm::length(carryUp(gaze, up, gaze) - up), 1e-15);
  // Reversal: the half turn about up keeps up.
  EXPECT_LT(glm::length(carryUp(gaze, up, -gaze) - up), 1e-15) << text(carryUp(gaze, up, -gaze));
}

TEST(CarryUp, PitchingUpTiltsUpBackward) {
  // Flying +x with up +z, pitching to straight up: up becomes -x (it leans back).
  const glm::dvec3 carried = carryUp({1, 0, 0}, kZ, kZ);
  EXPECT_LT(glm::length(carried - glm::dvec3(-1, 0, 0)), 1e-15) << text(carried);
  // Yawing to +y keeps up +z.
  EXPECT_LT(glm::length(carryUp({1, 0, 0}, kZ, {0, 1, 0}) - kZ), 1e-15);
  // A small step carries up by at most the step.
  const glm::dvec3 g0 = direction(10, 0);
  const glm::dvec3 g1 = direction(11, 3);
  const glm::dvec3 u0 = glm::normalize(kZ - g0.z * g0);
  EXPECT_LE(angleDegrees(carryUp(g0, u0, g1), u0), angleDegrees(g0, g1) + 1e-12);
}

TEST(CarryUp, ParallelTransportAroundAClosedPlanarLoopReturnsUp) {
  // Gaze around a great circle in the xz-plane, in 1000 steps: up stays in the plane,
  // orthogonal to the gaze, and comes back to where it started.
  glm::dvec3 gaze(1, 0, 0);
  glm::dvec3 up = kZ;
  for (int j = 1; j <= 1000; ++j) {
    const double a = 2 * kPi * j / 1000;
    const glm::dvec3 next(std::cos(a), 0, std::sin(a));
    up = carryUp(gaze, up, next);
    gaze = next;
    ASSERT_NEAR(up.y, 0.0, 1e-12) << "step " << j << " up " << text(up);
    ASSERT_LT(glm::length(up - glm::dvec3(-std::sin(a), 0, std::cos(a))), 1e-9)
        << "step " << j << " up " << text(up);
  }
  EXPECT_LT(glm::length(up - kZ), 1e-9) << text(up);
}

// --- levelUp --------------------------------------------------------------------------------

TEST(LevelUp, PullsFullyOntoTheLevelUpAwayFromVertical) {
  // Gaze 40 degrees up; the carried up is 20 degrees off the level one.
  const glm::dvec3 gaze = direction(40, 25);
  const glm::dvec3 level = glm::normalize(kZ - gaze.z * gaze);
  const glm::dvec3 side = glm::cross(gaze, level);
  const double off = 20 * kPi / 180;
  const LevelledUp result = levelUp(gaze, std::cos(off) * level + std::sin(off) * side, kZ);
  EXPECT_TRUE(result.levelled);
  EXPECT_LT(glm::length(result.up - level), 1e-15) << text(result.up);
}

TEST(LevelUp, KeepsAnInvertedUpInverted) {
  // The top of a loop: flying -x upside down.
  const LevelledUp result = levelUp({-1, 0, 0}, glm::normalize(glm::dvec3(0.01, 0.1, -1)), kZ);
  EXPECT_TRUE(result.levelled);
  EXPECT_LT(glm::length(result.up - glm::dvec3(0, 0, -1)), 1e-15) << text(result.up);
}

TEST(LevelUp, LeavesUpCarriedWhenTheGazeIsVertical) {
  for (const glm::dvec3& gaze : {kZ, -kZ, direction(89.99999, 10), direction(-85, 200)}) {
    const glm::dvec3 carried = glm::normalize(glm::cross(gaze, glm::dvec3(0.3, 1, 0)));
    const LevelledUp result = levelUp(gaze, carried, kZ);
    EXPECT_FALSE(result.levelled) << text(gaze);
    EXPECT_LT(glm::length(result.up - carried), 1e-12) << text(gaze) << " " << text(result.up);
  }
}

TEST(LevelUp, TurnsTowardTheNearerLevelSideByAtMostTheGivenAngle) {
  // Flying +x with the carried up rolled `off` degrees toward -y (right): levelling turns it
  // back toward the nearer of +z and -z, by at most 3 degrees.
  const glm::dvec3 gaze(1, 0, 0);
  const double limit = 3 * kPi / 180;
  for (double off : {2.0, 30.0, 61.0, 89.0, 91.0, 150.0}) {
    const double a = off * kPi / 180;
    const glm::dvec3 carried(0, -std::sin(a), std::cos(a));
    const LevelledUp result = levelUp(gaze, carried, kZ, limit);
    const glm::dvec3 nearer = off < 90 ? kZ : -kZ;
    const double before = angleDegrees(carried, nearer);
    const double after = angleDegrees(result.up, nearer);
    EXPECT_NEAR(after, std::max(0.0, before - 3.0), 1e-9) << off << " " << text(result.up);
    EXPECT_NEAR(angleDegrees(result.up, carried), std::min(before, 3.0), 1e-9) << off;
    EXPECT_NEAR(glm::dot(result.up, gaze), 0.0, 1e-15) << off;
    EXPECT_EQ(result.levelled, before <= 3.0) << off;
  }
  // Without a limit the up lands on level at once, whatever the disagreement.
  const LevelledUp sideways = levelUp(gaze, {0, -1, 0.001}, kZ);
  EXPECT_TRUE(sideways.levelled);
  EXPECT_LT(glm::length(sideways.up - kZ), 1e-15) << text(sideways.up);
}

TEST(LevelUp, LimitedTurnNearVerticalIsAlsoFaded) {
  // 20 degrees from vertical the pull is partial: the turn is the pull times the angle, and
  // never more than the limit.
  const glm::dvec3 gaze = direction(70, 0);
  const glm::dvec3 level = glm::normalize(kZ - gaze.z * gaze);
  const glm::dvec3 side = glm::cross(gaze, level);
  const double a = 40 * kPi / 180;
  const glm::dvec3 carried = std::cos(a) * level + std::sin(a) * side;
  const LevelledUp free = levelUp(gaze, carried, kZ);
  const double freeTurn = angleDegrees(free.up, carried);
  EXPECT_GT(freeTurn, 1.0);
  EXPECT_LT(freeTurn, 39.0);
  EXPECT_FALSE(free.levelled);
  const LevelledUp limited = levelUp(gaze, carried, kZ, 0.5 * kPi / 180);
  EXPECT_NEAR(angleDegrees(limited.up, carried), 0.5, 1e-9);
}

TEST(LevelUp, FadesSmoothlyAndMonotonicallyTowardVertical) {
  // Elevation sweep from 45 to 90 degrees with an up carried 15 degrees off level: the
  // correction falls from full to none without a jump.
  double previousOff = 0.0;
  glm::dvec3 previousUp(0.0);
  for (int j = 0; j <= 4500; ++j) {
    const double elevation = 45.0 + j * 0.01;
    const glm::dvec3 gaze = direction(elevation, 0);
    const glm::dvec3 level = glm::normalize(kZ - gaze.z * gaze);
    const glm::dvec3 side = glm::cross(gaze, level);
    const double a = 15 * kPi / 180;
    const glm::dvec3 carried = std::cos(a) * level + std::sin(a) * side;
    const LevelledUp result = levelUp(gaze, carried, kZ);
    ASSERT_NEAR(glm::length(result.up), 1.0, 1e-14);
    ASSERT_NEAR(glm::dot(result.up, gaze), 0.0, 1e-14);
    const double off = angleDegrees(result.up, level);
    if (elevation <= 60.0) {  // full pull
      EXPECT_LT(off, 1e-6) << elevation;
    }
    if (elevation >= 80.0) {  // no pull
      EXPECT_NEAR(off, 15.0, 1e-6) << elevation;
    }
    EXPECT_GE(off, previousOff - 1e-9) << elevation;
    if (j > 0) {
      EXPECT_LT(angleDegrees(result.up, previousUp), 0.05) << elevation;
    }
    if (elevation <= 60.0) {
      EXPECT_TRUE(result.levelled) << elevation;
    }
    if (elevation >= 60.1) {
      EXPECT_FALSE(result.levelled) << elevation;
    }
    previousOff = off;
    previousUp = result.up;
  }
}

TEST(LevelUp, ResultIsUnitAndOrthogonalToTheGaze) {
  std::mt19937 rng(testing::kSeed + 1);
  for (int i = 0; i < 1000; ++i) {
    const glm::dvec3 gaze = randomUnit(rng);
    const glm::dvec3 carried = randomOrthogonalUnit(rng, gaze);
    const glm::dvec3 worldUp = randomUnit(rng);
    const LevelledUp result = levelUp(gaze, carried, worldUp);
    EXPECT_NEAR(glm::length(result.up), 1.0, 1e-14) << text(gaze) << text(carried);
    EXPECT_NEAR(glm::dot(result.up, gaze), 0.0, 1e-14) << text(gaze) << text(carried);
    // Levelling never turns up by more than the carried up's distance from the level line.
    const glm::dvec3 projected = worldUp - glm::dot(worldUp, gaze) * gaze;
    if (glm::length(projected) > 1e-9) {
      const glm::dvec3 level = glm::normalize(projected);
      const double toLine = std::min(angleDegrees(carried, level), angleDegrees(carried, -level));
      EXPECT_LE(angleDegrees(result.up, carried), toLine + 1e-9) << text(gaze) << text(carried);
    }
  }
}

// --- initialUp ------------------------------------------------------------------------------

TEST(InitialUp, IsWorldUpMadeOrthogonalToTheGaze) {
  const glm::dvec3 gaze = direction(-30, 70);
  const glm::dvec3 up = initialUp(gaze, kZ);
  EXPECT_LT(glm::length(up - glm::normalize(kZ - gaze.z * gaze)), 1e-15) << text(up);
  EXPECT_GT(up.z, 0.0);
}

TEST(InitialUp, IsAUnitOrthogonalVectorForAVerticalGaze) {
  for (const glm::dvec3& worldUp : {kZ, glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0)})
    for (double sign : {1.0, -1.0}) {
      const glm::dvec3 gaze = sign * worldUp;
      const glm::dvec3 up = initialUp(gaze, worldUp);
      EXPECT_NEAR(glm::length(up), 1.0, 1e-15) << text(gaze);
      EXPECT_NEAR(glm::dot(up, gaze), 0.0, 1e-15) << text(gaze) << " " << text(up);
    }
  // Straight up in a z-up world: the documented choice, world x.
  EXPECT_LT(glm::length(initialUp(kZ, kZ) - glm::dvec3(1, 0, 0)), 1e-15);
}

// --- applyRoll ------------------------------------------------------------------------------

TEST(ApplyRoll, TurnsUpAboutTheGazeTowardRight) {
  const glm::dvec3 gaze(1, 0, 0);
  const glm::dvec3 up = kZ;
  const glm::dvec3 right = glm::cross(gaze, up);  // -y
  EXPECT_EQ(applyRoll(gaze, up, 0.0), up);
  EXPECT_LT(glm::length(applyRoll(gaze, up, 90.0) - right), 1e-15);
  EXPECT_LT(glm::length(applyRoll(gaze, up, -90.0) + right), 1e-15);
  EXPECT_LT(glm::length(applyRoll(gaze, up, 180.0) + up), 1e-15);
  EXPECT_LT(glm::length(applyRoll(gaze, up, 360.0) - up), 1e-15);
  std::mt19937 rng(testing::kSeed + 2);
  std::uniform_real_distribution<double> degrees(-360.0, 360.0);
  for (int i = 0; i < 1000; ++i) {
    const glm::dvec3 g = randomUnit(rng);
    const glm::dvec3 u = randomOrthogonalUnit(rng, g);
    const double d = degrees(rng);
    const glm::dvec3 rolled = applyRoll(g, u, d);
    // The right-hand rotation about the gaze, as a quaternion.
    const glm::dvec3 expected = glm::angleAxis(d * kPi / 180, g) * u;
    EXPECT_LT(glm::length(rolled - expected), 1e-12)
        << "gaze " << text(g) << " up " << text(u) << " roll " << d;
  }
}

}  // namespace
}  // namespace flypath::path
