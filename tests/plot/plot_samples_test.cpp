#include "plot/plot_samples.h"

#include <cmath>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "plot_test_support.h"

namespace flypath::plot {
namespace {

using testing::makePath;

TEST(PlotSamples, DenseFromFirstToLastFrameThroughEveryFrame) {
  const path::CameraPath p = makePath(testing::bendCurve(), 25, path::Easing::InOut);
  const path::SampledPath sampled = path::samplePath(p);
  const std::vector<CurveSample> samples = sampleForPlot(p, sampled, 500);
  ASSERT_GE(samples.size(), 500u);
  EXPECT_EQ(samples.front().position, sampled.frames.front().position);
  EXPECT_EQ(samples.back().position, sampled.frames.back().position);
  EXPECT_DOUBLE_EQ(samples.back().timeSeconds, sampled.frames.back().timeSeconds);
  // Every frame is one of the samples, with its own speed.
  size_t k = 0;
  for (const path::CameraFrame& f : sampled.frames) {
    while (k < samples.size() && samples[k].timeSeconds < f.timeSeconds - 1e-12) ++k;
    ASSERT_LT(k, samples.size());
    EXPECT_EQ(samples[k].position, f.position) << "frame " << f.frame;
    EXPECT_DOUBLE_EQ(samples[k].speed, f.speed) << "frame " << f.frame;
  }
  for (size_t j = 1; j < samples.size(); ++j) {
    EXPECT_GE(samples[j].timeSeconds, samples[j - 1].timeSeconds);
    EXPECT_GE(samples[j].t, samples[j - 1].t);
    // On the curve (Bernstein form, independently).
    EXPECT_LT(glm::length(samples[j].position - testing::bendPoint(samples[j].t)), 1e-12);
  }
}

TEST(PlotSamples, SpeedBetweenFramesIsTheTimeDerivativeOfArcLength) {
  // Three frames only: between them the samples still follow the eased timing exactly. The
  // speed must match the central difference of the arc length in time, measured
  // independently by a dense polyline of the Bernstein form.
  for (const path::Timing timing : {path::Timing::ArcLength, path::Timing::Parameter}) {
    path::CameraPath p = testing::makePath(testing::bendCurve(), 3, path::Easing::InOut);
    p.timing = timing;
    const path::SampledPath sampled = path::samplePath(p);
    const std::vector<CurveSample> samples = sampleForPlot(p, sampled, 400);
    auto arcLengthTo = [](double t) {
      double s = 0.0;
      glm::dvec3 previous = testing::bendPoint(0.0);
      for (int k = 1; k <= 20000; ++k) {
        const glm::dvec3 q = testing::bendPoint(t * k / 20000.0);
        s += glm::length(q - previous);
        previous = q;
      }
      return s;
    };
    for (size_t k = 20; k + 20 < samples.size(); k += 37) {
      const CurveSample& a = samples[k - 1];
      const CurveSample& b = samples[k + 1];
      const double speed = (arcLengthTo(b.t) - arcLengthTo(a.t)) / (b.timeSeconds - a.timeSeconds);
      EXPECT_NEAR(samples[k].speed, speed, 2e-3 * std::max(1.0, speed))
          << path::timingName(timing) << " at time " << samples[k].timeSeconds;
    }
  }
}

TEST(PlotSamples, CurvatureOfACircleIsOneOverItsRadius) {
  // The rational quadratic quarter circle of radius 3 about the origin (weights 1, 1/sqrt 2, 1).
  spline::NurbsCurve arc;
  arc.order = 3;
  arc.knots = {0, 0, 0, 1, 1, 1};
  arc.points = {{3.0, 0.0, 0.0}, {3.0, 3.0, 0.0}, {0.0, 3.0, 0.0}};
  arc.weights = {1.0, std::sqrt(0.5), 1.0};
  const path::CameraPath p = makePath(path::PathCurve(arc), 13);
  const path::SampledPath sampled = path::samplePath(p);
  for (const CurveSample& s : sampleForPlot(p, sampled, 200))
    EXPECT_NEAR(s.curvature, 1.0 / 3.0, 1e-9) << "t " << s.t;
}

TEST(PlotSamples, CurvatureOfAStraightLineIsZero) {
  const path::CameraPath p = makePath(path::PathCurve(
      spline::BezierCurve{{{0.0, 0.0, 0.0}, {1.0, 2.0, 3.0}, {3.0, 6.0, 9.0}, {4.0, 8.0, 12.0}}}));
  for (const CurveSample& s : sampleForPlot(p, path::samplePath(p), 100))
    EXPECT_NEAR(s.curvature, 0.0, 1e-12);
}

TEST(PlotSamples, CurvatureOfAParabolaAtItsVertexAndAway) {
  // The bend is the parabola p(t) = (16t - 8t^2, 8t^2, 0); its curvature by the closed form
  // |x'y'' - y'x''| / (x'^2 + y'^2)^(3/2).
  const path::CameraPath p = makePath(testing::bendCurve());
  for (const CurveSample& s : sampleForPlot(p, path::samplePath(p), 100)) {
    const double xd = 16.0 - 16.0 * s.t, yd = 16.0 * s.t, xdd = -16.0, ydd = 16.0;
    const double expected = std::abs(xd * ydd - yd * xdd) / std::pow(xd * xd + yd * yd, 1.5);
    EXPECT_NEAR(s.curvature, expected, 1e-12 * std::max(1.0, expected)) << "t " << s.t;
  }
}

TEST(PlotSamples, KnotPositionsAreTheInteriorBreakpoints) {
  spline::BSplineCurve b;
  b.order = 4;
  b.points = {{0, 0, 0}, {1, 2, 0}, {3, 3, 1}, {5, 1, 0}, {7, 2, 2}, {9, 0, 0}};
  b.knots = spline::standardKnots(6, 4);  // 0 0 0 0 1 2 3 3 3 3: interior 1 and 2
  const path::PathCurve curve(b);
  const std::vector<glm::dvec3> knots = knotPositions(curve);
  ASSERT_EQ(knots.size(), 2u);
  EXPECT_EQ(knots[0], curve.evaluate(1.0, 0).position);
  EXPECT_EQ(knots[1], curve.evaluate(2.0, 0).position);
  EXPECT_TRUE(knotPositions(testing::bendCurve()).empty()) << "a Bezier curve has no knots";
}

}  // namespace
}  // namespace flypath::plot
