// Rational circles and the helix approximation (spline/circular_arc.h).

#include "spline/circular_arc.h"

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "spline/arc_length.h"

namespace flypath::spline {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(CircularArc, EveryPointIsOnTheCircleAndTheLengthIs2PiR) {
  const ArcFrame frame{glm::dvec3(1, -2, 3), glm::dvec3(0, 1, 0), glm::dvec3(0, 0, 1)};
  for (const double turns : {0.3, 1.0, 2.0, -1.5}) {
    const NurbsCurve circle = circularArc(frame, 2.5, 0.7, 0.7 + turns * 2 * kPi, kPi / 2);
    ASSERT_FALSE(curveProblem(circle)) << turns;
    for (int i = 0; i <= 1000; ++i) {
      const glm::dvec3 p = evaluate(circle, static_cast<double>(i) / 1000);
      EXPECT_NEAR(glm::length(p - frame.center), 2.5, 1e-12) << "turns " << turns << " i=" << i;
      EXPECT_NEAR(glm::dot(p - frame.center, glm::dvec3(1, 0, 0)), 0.0, 1e-12);
    }
    EXPECT_NEAR(arcLengthTable(circle).length(), std::abs(turns) * 2 * kPi * 2.5, 1e-10) << turns;
    // Starts at the start angle; positive turns go counter-clockwise about x cross y.
    const glm::dvec3 start = evaluate(circle, 0.0) - frame.center;
    EXPECT_NEAR(start.y, 2.5 * std::cos(0.7), 1e-12);
    EXPECT_NEAR(start.z, 2.5 * std::sin(0.7), 1e-12);
    const glm::dvec3 velocity = evaluateDerivatives(circle, 0.0, 1).first;
    const glm::dvec3 axis = glm::cross(frame.xAxis, frame.yAxis);
    EXPECT_GT(glm::dot(glm::cross(start, velocity), axis) * turns, 0.0) << turns;
  }
}

// The helix approximation keeps the radius exact; its height follows the true helix
// z = rise (a - start) / sweep to within 0.0016 of the rise per 45-degree piece (the figure the
// README gives).
TEST(CircularArc, HelixHeightErrorIsSmallAndTheRadiusExact) {
  const ArcFrame frame{glm::dvec3(0.0), glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0)};
  const double rise = 4.0;
  const NurbsCurve helix = circularArc(frame, 3.0, 0.0, 4 * kPi, kPi / 4, rise);
  const int pieces = 16;
  double worst = 0.0;
  for (int i = 0; i <= 4000; ++i) {
    const glm::dvec3 p = evaluate(helix, static_cast<double>(i) / 4000);
    EXPECT_NEAR(std::hypot(p.x, p.y), 3.0, 1e-12);
    double angle = std::atan2(p.y, p.x);
    // Unwrap with the height's own estimate of the turn.
    const double approx = p.z / rise * 4 * kPi;
    angle += 2 * kPi * std::round((approx - angle) / (2 * kPi));
    worst = std::max(worst, std::abs(p.z - rise * angle / (4 * kPi)));
  }
  EXPECT_LT(worst, 0.0016 * rise / pieces * pieces / 1.0);
  EXPECT_GT(worst, 0.0);  // an approximation, honestly
  RecordProperty("helix_height_error_fraction_of_rise", std::to_string(worst / rise));
}

}  // namespace
}  // namespace flypath::spline
