// NURBS curves: spline/bspline_curve.h with weights (the seed, "Rational Splines").

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <gtest/gtest.h>

#include "naive_cox_de_boor.h"
#include "spline/basis.h"
#include "spline/bspline_curve.h"
#include "spline_test_support.h"

namespace flypath::spline {
namespace {

using testing::naiveBasis;
using testing::naiveBasisRightLimit;
using testing::text;

constexpr double kMinGap = 0.1;

// The seed's P(t) = sum_k w_k P_k N_k(t) / sum_j w_j N_j(t), from the seed's recursion (with
// flypath's left-end rule).
glm::dvec3 definition(const NurbsCurve& curve, double t) {
  const bool leftEnd = t == curve.knots[curve.order - 1];
  glm::dvec3 numerator(0.0);
  double denominator = 0.0;
  for (size_t k = 0; k < curve.points.size(); ++k) {
    const int i = static_cast<int>(k);
    const double n = leftEnd ? naiveBasisRightLimit(curve.knots, i, curve.order, t)
                             : naiveBasis(curve.knots, i, curve.order, t);
    numerator += curve.weights[k] * n * curve.points[k];
    denominator += curve.weights[k] * n;
  }
  return numerator / denominator;
}

NurbsCurve randomNurbs(std::mt19937& rng, int maxMultiplicity, bool clamped) {
  return testing::randomNurbsCurve(rng, 1, 6, {clamped, maxMultiplicity, 0.3});
}

// Rational derivatives grow with the weight ratio (at most 16 here) as well as 1/gap.
double derivativeScale(const NurbsCurve& curve, int order) {
  return 16.0 * testing::maxNorm(curve.points) / std::pow(kMinGap, order);
}

// The seed: if all weights are equal the curve is the non-rational B-spline.
TEST(NurbsCurve, EqualWeightsGiveTheNonRationalCurve) {
  std::mt19937 rng(testing::kSeed);
  for (int trial = 0; trial < 400; ++trial) {
    const BSplineCurve curve = testing::randomCurve(rng, 1, 6, {trial % 2 == 0, 6, 0.3});
    const double weight = trial % 4 == 0 ? 1.0 : testing::uniform(rng, 0.1, 10.0);
    const NurbsCurve rational{curve.order, curve.knots, curve.points,
                              std::vector<double>(curve.points.size(), weight)};
    const double scale = testing::maxNorm(curve.points);
    for (double t : testing::testParameters(rng, curve.knots, curve.order, 10)) {
      const CurveDerivatives a = evaluateDerivatives(curve, t);
      const CurveDerivatives b = evaluateDerivatives(rational, t);
      EXPECT_LE(glm::length(a.position - b.position), 1e-13 * scale)
          << "t=" << t << " w=" << weight << " " << text(curve);
      EXPECT_LE(glm::length(a.first - b.first), 1e-12 * scale / kMinGap)
          << "t=" << t << " w=" << weight << " " << text(curve);
      EXPECT_LE(glm::length(a.second - b.second), 1e-11 * scale / (kMinGap * kMinGap))
          << "t=" << t << " w=" << weight << " " << text(curve);
    }
  }
}

TEST(NurbsCurve, ToNurbsIsTheSameCurve) {
  std::mt19937 rng(testing::kSeed + 1);
  for (int trial = 0; trial < 100; ++trial) {
    const BSplineCurve curve = testing::randomCurve(rng, 1, 6, {trial % 2 == 0, 3, 0.3});
    const NurbsCurve rational = toNurbs(curve);
    EXPECT_EQ(rational.order, curve.order);
    EXPECT_EQ(rational.knots, curve.knots);
    EXPECT_EQ(rational.points, curve.points);
    EXPECT_EQ(rational.weights, std::vector<double>(curve.points.size(), 1.0));
    const double scale = testing::maxNorm(curve.points);
    for (double t : testing::testParameters(rng, curve.knots, curve.order, 5))
      EXPECT_LE(glm::length(evaluate(rational, t) - evaluate(curve, t)), 1e-14 * scale)
          << "t=" << t << " " << text(curve);
  }
}

TEST(NurbsCurve, EqualsTheDefinitionWithTheSeedRecursion) {
  std::mt19937 rng(testing::kSeed + 2);
  for (int trial = 0; trial < 500; ++trial) {
    const NurbsCurve curve = randomNurbs(rng, 6, trial % 2 == 0);
    const double scale = testing::maxNorm(curve.points);
    for (double t : testing::testParameters(rng, curve.knots, curve.order, 10))
      EXPECT_LE(glm::length(evaluate(curve, t) - definition(curve, t)), 1e-13 * scale)
          << "t=" << t << " " << text(curve);
  }
}

// Scaling every weight by the same factor leaves the curve alone.
TEST(NurbsCurve, InvariantUnderCommonWeightScaling) {
  std::mt19937 rng(testing::kSeed + 3);
  for (int trial = 0; trial < 200; ++trial) {
    const NurbsCurve curve = randomNurbs(rng, 3, trial % 2 == 0);
    NurbsCurve scaled = curve;
    const double factor = testing::uniform(rng, 0.01, 100.0);
    for (double& w : scaled.weights) w *= factor;
    for (double t : testing::testParameters(rng, curve.knots, curve.order, 5)) {
      const CurveDerivatives a = evaluateDerivatives(curve, t);
      const CurveDerivatives b = evaluateDerivatives(scaled, t);
      EXPECT_LE(glm::length(a.position - b.position), 1e-13 * derivativeScale(curve, 0))
          << "t=" << t << " factor=" << factor << " " << text(curve);
      EXPECT_LE(glm::length(a.first - b.first), 1e-12 * derivativeScale(curve, 1))
          << "t=" << t << " factor=" << factor << " " << text(curve);
      EXPECT_LE(glm::length(a.second - b.second), 1e-11 * derivativeScale(curve, 2))
          << "t=" << t << " factor=" << factor << " " << text(curve);
    }
  }
}

TEST(NurbsCurve, StandardKnotsInterpolateFirstAndLastPoints) {
  std::mt19937 rng(testing::kSeed + 4);
  for (int order = 1; order <= 7; ++order)
    for (int pointCount = order; pointCount <= order + 5; ++pointCount) {
      const NurbsCurve curve{order, standardKnots(pointCount, order),
                             testing::randomPoints(rng, pointCount),
                             testing::randomWeights(rng, pointCount)};
      const double scale = testing::maxNorm(curve.points);
      const ParamRange domain = curve.domain();
      EXPECT_LE(glm::length(evaluate(curve, domain.begin) - curve.points.front()), 1e-15 * scale)
          << text(curve);
      EXPECT_LE(glm::length(evaluate(curve, domain.end) - curve.points.back()), 1e-15 * scale)
          << text(curve);
    }
}

// Positive weights make every point a convex combination of the span's control points.
TEST(NurbsCurve, StaysInConvexHullOfEachSpansPoints) {
  std::mt19937 rng(testing::kSeed + 5);
  for (int trial = 0; trial < 300; ++trial) {
    const NurbsCurve curve = randomNurbs(rng, 6, trial % 2 == 0);
    const double scale = testing::maxNorm(curve.points);
    for (double t : testing::testParameters(rng, curve.knots, curve.order, 10)) {
      const int span = findSpan(curve.knots, curve.order, t);
      const std::span<const glm::dvec3> active(curve.points.data() + span - curve.order + 1,
                                               static_cast<size_t>(curve.order));
      EXPECT_LE(testing::distanceToHull(evaluate(curve, t), active), 1e-13 * scale)
          << "t=" << t << " " << text(curve);
    }
  }
}

TEST(NurbsCurve, AffineInvariance) {
  std::mt19937 rng(testing::kSeed + 6);
  for (int trial = 0; trial < 300; ++trial) {
    const NurbsCurve curve = randomNurbs(rng, 3, trial % 2 == 0);
    const testing::Affine map = testing::randomAffine(rng);
    NurbsCurve transformed = curve;
    for (glm::dvec3& p : transformed.points) p = map(p);
    for (double t : testing::testParameters(rng, curve.knots, curve.order, 5)) {
      const CurveDerivatives a = evaluateDerivatives(curve, t);
      const CurveDerivatives b = evaluateDerivatives(transformed, t);
      EXPECT_LE(glm::length(b.position - map(a.position)), 1e-13 * 10.0 * derivativeScale(curve, 0))
          << "t=" << t << " " << text(curve);
      EXPECT_LE(glm::length(b.first - map.linear * a.first),
                1e-12 * 10.0 * derivativeScale(curve, 1))
          << "t=" << t << " " << text(curve);
      EXPECT_LE(glm::length(b.second - map.linear * a.second),
                1e-11 * 10.0 * derivativeScale(curve, 2))
          << "t=" << t << " " << text(curve);
    }
  }
}

// --- Rational derivatives ---------------------------------------------------------------------

TEST(NurbsCurveDerivatives, MatchCentralDifferences) {
  std::mt19937 rng(testing::kSeed + 7);
  for (int trial = 0; trial < 500; ++trial) {
    const NurbsCurve curve = randomNurbs(rng, 6, trial % 2 == 0);
    auto position = [&](double x) { return evaluate(curve, x); };
    for (int span : testing::nonEmptySpans(curve.knots, curve.order)) {
      const double width = curve.knots[span + 1] - curve.knots[span];
      for (int j = 0; j < 3; ++j) {
        const double t = testing::randomInSpan(rng, curve.knots, span, 0.01);
        const double h = 2e-4 * width;  // rational: larger high derivatives
        const CurveDerivatives d = evaluateDerivatives(curve, t);
        EXPECT_LE(glm::length(d.first - testing::centralFirst(position, t, h)),
                  1e-8 * derivativeScale(curve, 1))
            << "t=" << t << " " << text(curve);
        EXPECT_LE(glm::length(d.second - testing::centralSecond(position, t, h)),
                  1e-6 * derivativeScale(curve, 2))
            << "t=" << t << " " << text(curve);
      }
    }
  }
}

// derivativesUpTo (general quotient rule) agrees with evaluateDerivatives (fixed-order
// kernels), and its higher derivatives, which do not vanish for a rational curve, match
// central differences of the lower ones.
TEST(NurbsCurveDerivatives, DerivativesUpToAgreesAndGoesHigher) {
  std::mt19937 rng(testing::kSeed + 8);
  for (int trial = 0; trial < 400; ++trial) {
    const NurbsCurve curve = randomNurbs(rng, 6, trial % 2 == 0);
    for (double t : testing::testParameters(rng, curve.knots, curve.order, 5)) {
      const CurveDerivatives d = evaluateDerivatives(curve, t);
      const std::vector<glm::dvec3> all = derivativesUpTo(curve, t, 2);
      ASSERT_EQ(all.size(), 3u);
      EXPECT_LE(glm::length(all[0] - d.position), 1e-14 * derivativeScale(curve, 0))
          << "t=" << t << " " << text(curve);
      EXPECT_LE(glm::length(all[1] - d.first), 1e-13 * derivativeScale(curve, 1))
          << "t=" << t << " " << text(curve);
      EXPECT_LE(glm::length(all[2] - d.second), 1e-12 * derivativeScale(curve, 2))
          << "t=" << t << " " << text(curve);
    }
    // Beyond the degree for orders up to 3; higher derivatives of a rational function defeat
    // finite differences.
    const int count = std::min(curve.order + 1, 4);
    for (int span : testing::nonEmptySpans(curve.knots, curve.order)) {
      const double t = testing::randomInSpan(rng, curve.knots, span, 0.05);
      const double h = 1e-3 * (curve.knots[span + 1] - curve.knots[span]);
      const std::vector<glm::dvec3> all = derivativesUpTo(curve, t, count);
      for (int j = 1; j <= count; ++j) {
        auto lower = [&](double x) { return derivativesUpTo(curve, x, j - 1)[j - 1]; };
        EXPECT_LE(glm::length(all[j] - testing::centralFirst(lower, t, h)),
                  1e-7 * derivativeScale(curve, j) * std::tgamma(j + 1.0))
            << "j=" << j << " t=" << t << " " << text(curve);
      }
    }
  }
}

// derivCount 0, 1 and 2 take different kernels; they agree wherever they overlap.
TEST(NurbsCurveDerivatives, DerivCountPathsAgree) {
  std::mt19937 rng(testing::kSeed + 9);
  for (int trial = 0; trial < 500; ++trial) {
    const NurbsCurve curve = randomNurbs(rng, 6, trial % 2 == 0);
    for (double t : testing::testParameters(rng, curve.knots, curve.order, 10)) {
      const CurveDerivatives zero = evaluateDerivatives(curve, t, 0);
      const CurveDerivatives one = evaluateDerivatives(curve, t, 1);
      const CurveDerivatives two = evaluateDerivatives(curve, t, 2);
      EXPECT_LE(glm::length(zero.position - two.position), 1e-14 * derivativeScale(curve, 0))
          << "t=" << t << " " << text(curve);
      EXPECT_LE(glm::length(one.position - two.position), 1e-14 * derivativeScale(curve, 0))
          << "t=" << t << " " << text(curve);
      EXPECT_LE(glm::length(one.first - two.first), 1e-13 * derivativeScale(curve, 1))
          << "t=" << t << " " << text(curve);
    }
  }
}

// A rational segment of order 2 is a straight line traversed at varying speed, so it has a
// second derivative although its degree is 1: C(t) = P0 + s(t) (P1 - P0) with
// s = t w1 / D, D = w0 + t (w1 - w0), s' = w0 w1 / D^2, s'' = -2 w0 w1 (w1 - w0) / D^3.
TEST(NurbsCurveDerivatives, RationalLinearSegmentHasSecondDerivative) {
  const glm::dvec3 p0(1, 2, 3), p1(-2, 0, 5);
  const double w0 = 0.5, w1 = 3.0;
  const NurbsCurve segment{2, {0, 0, 1, 1}, {p0, p1}, {w0, w1}};
  for (int j = 0; j <= 20; ++j) {
    const double t = j / 20.0;
    const double d = w0 + t * (w1 - w0);
    const double s = t * w1 / d;
    const double s1 = w0 * w1 / (d * d);
    const double s2 = -2.0 * w0 * w1 * (w1 - w0) / (d * d * d);
    const CurveDerivatives c = evaluateDerivatives(segment, t);
    EXPECT_LE(glm::length(c.position - (p0 + s * (p1 - p0))), 1e-14) << "t=" << t;
    EXPECT_LE(glm::length(c.first - s1 * (p1 - p0)), 1e-13) << "t=" << t;
    EXPECT_LE(glm::length(c.second - s2 * (p1 - p0)), 1e-12) << "t=" << t;
    const std::vector<glm::dvec3> all = derivativesUpTo(segment, t, 2);
    EXPECT_LE(glm::length(all[2] - s2 * (p1 - p0)), 1e-12) << "t=" << t;
  }
  // Order 1 (piecewise constant): no motion at all.
  const NurbsCurve steps{1, {0, 1, 2}, {p0, p1}, {w0, w1}};
  EXPECT_EQ(evaluateDerivatives(steps, 0.5).first, glm::dvec3(0.0));
  EXPECT_EQ(evaluateDerivatives(steps, 0.5).second, glm::dvec3(0.0));
}

// --- Exact conics -----------------------------------------------------------------------------

// The rational quadratic quarter circle lies on the unit circle, with the tangent
// perpendicular to the radius and curvature 1.
TEST(NurbsConics, QuarterCircleLiesOnTheUnitCircle) {
  const NurbsCurve circle = testing::quarterCircle();
  ASSERT_FALSE(curveProblem(circle));
  for (int j = 0; j <= 1000; ++j) {
    const double t = j / 1000.0;
    const CurveDerivatives d = evaluateDerivatives(circle, t);
    EXPECT_NEAR(glm::length(d.position), 1.0, 1e-14) << "t=" << t;
    EXPECT_EQ(d.position.z, 0.0) << "t=" << t;
    EXPECT_GE(d.position.x, 0.0) << "t=" << t;
    EXPECT_GE(d.position.y, 0.0) << "t=" << t;
    EXPECT_NEAR(glm::dot(d.position, d.first), 0.0, 1e-14 * glm::length(d.first)) << "t=" << t;
    const double speed = glm::length(d.first);
    const double curvature = glm::length(glm::cross(d.first, d.second)) / (speed * speed * speed);
    EXPECT_NEAR(curvature, 1.0, 1e-13) << "t=" << t;
    // Counter-clockwise: the tangent turns left.
    EXPECT_GT(glm::cross(d.position, d.first).z, 0.0) << "t=" << t;
  }
  EXPECT_EQ(evaluate(circle, 0.0), glm::dvec3(1, 0, 0));
  EXPECT_EQ(evaluate(circle, 1.0), glm::dvec3(0, 1, 0));
  // By symmetry the midpoint is at 45 degrees.
  const glm::dvec3 mid = evaluate(circle, 0.5);
  EXPECT_NEAR(mid.x, std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(mid.y, std::sqrt(0.5), 1e-15);
}

// The nine-point full circle, for several radii, centres and knot scalings.
TEST(NurbsConics, FullCircleLiesOnTheCircle) {
  struct Case {
    glm::dvec3 center;
    double radius, knotScale, knotOffset;
  };
  const Case cases[] = {{glm::dvec3(0.0), 1.0, 1.0, 0.0},
                        {glm::dvec3(0.0), 1.0, 0.25, 0.0},
                        {glm::dvec3(3.0, -2.0, 7.5), 2.5, std::numbers::pi / 2, -1.0},
                        {glm::dvec3(-100.0, 40.0, 1.0), 1e3, 10.0, 5.0},
                        {glm::dvec3(0.5, 0.5, 0.5), 1e-3, 1e-2, 3.0}};
  for (const Case& c : cases) {
    const NurbsCurve circle = testing::fullCircle(c.center, c.radius, c.knotScale, c.knotOffset);
    ASSERT_FALSE(curveProblem(circle));
    const ParamRange domain = circle.domain();
    EXPECT_EQ(domain.begin, c.knotOffset);
    EXPECT_EQ(domain.end, c.knotOffset + 4.0 * c.knotScale);
    double previousAngle = -1.0;
    for (int j = 0; j <= 4000; ++j) {
      const double t = domain.begin + domain.length() * j / 4000.0;
      const CurveDerivatives d = evaluateDerivatives(circle, t);
      const glm::dvec3 r = d.position - c.center;
      EXPECT_NEAR(glm::length(r), c.radius, 1e-14 * c.radius + 1e-15 * glm::length(c.center))
          << "t=" << t << " radius=" << c.radius;
      EXPECT_NEAR(r.z, 0.0, 1e-15 * glm::length(c.center)) << "t=" << t;
      EXPECT_NEAR(glm::dot(r, d.first), 0.0,
                  1e-13 * c.radius * glm::length(d.first) + 1e-15 * glm::length(c.center))
          << "t=" << t;
      // Counter-clockwise and monotone in angle.
      double angle = std::atan2(r.y, r.x);
      if (angle < 0 || (j == 4000 && angle < 1.0)) angle += 2.0 * std::numbers::pi;
      EXPECT_GE(angle, previousAngle) << "t=" << t;
      previousAngle = angle;
    }
    // The knots are at the quadrant points.
    for (int q = 0; q <= 4; ++q) {
      const double angle = q * std::numbers::pi / 2;
      const glm::dvec3 expected =
          c.center + c.radius * glm::dvec3(std::cos(angle), std::sin(angle), 0.0);
      EXPECT_LE(glm::length(evaluate(circle, c.knotOffset + q * c.knotScale) - expected),
                1e-15 * (c.radius + glm::length(c.center)))
          << "q=" << q;
    }
  }
}

// --- Validation -------------------------------------------------------------------------------

NurbsCurve validNurbs() {
  return {3, standardKnots(4, 3), std::vector<glm::dvec3>(4, glm::dvec3(1.0)),
          std::vector<double>{1.0, 0.5, 2.0, 1.0}};
}

TEST(NurbsCurveProblem, AcceptsValidCurve) {
  EXPECT_FALSE(curveProblem(validNurbs()));
}

TEST(NurbsCurveProblem, ReportsKnotProblemsFirst) {
  NurbsCurve curve = validNurbs();
  curve.knots.pop_back();
  curve.weights.clear();
  EXPECT_EQ(curveProblem(curve).value_or(""),
            "order 3 with 4 control points needs L+m+1 = 7 knots, got 6");
}

TEST(NurbsCurveProblem, ReportsPointProblemsBeforeWeightProblems) {
  NurbsCurve curve = validNurbs();
  curve.points[1].x = std::numeric_limits<double>::infinity();
  curve.weights[0] = -1.0;
  EXPECT_EQ(curveProblem(curve).value_or(""),
            "control point 1 is not finite; coordinates must be numbers");
}

TEST(NurbsCurveProblem, RejectsWrongWeightCount) {
  NurbsCurve curve = validNurbs();
  curve.weights.pop_back();
  EXPECT_EQ(curveProblem(curve).value_or(""),
            "a NURBS curve needs one weight per control point: 4 points, 3 weights");
  curve.weights.clear();
  EXPECT_EQ(curveProblem(curve).value_or(""),
            "a NURBS curve needs one weight per control point: 4 points, 0 weights");
}

TEST(NurbsCurveProblem, RejectsZeroWeight) {
  NurbsCurve curve = validNurbs();
  curve.weights[1] = 0.0;
  EXPECT_EQ(curveProblem(curve).value_or(""),
            "weight 1 is 0; weights must be finite and greater than 0");
}

TEST(NurbsCurveProblem, RejectsNegativeWeight) {
  NurbsCurve curve = validNurbs();
  curve.weights[2] = -0.5;
  EXPECT_EQ(curveProblem(curve).value_or(""),
            "weight 2 is -0.5; weights must be finite and greater than 0");
}

TEST(NurbsCurveProblem, RejectsNonFiniteWeights) {
  NurbsCurve curve = validNurbs();
  curve.weights[3] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(curveProblem(curve).value_or(""),
            "weight 3 is inf; weights must be finite and greater than 0");
  curve.weights[3] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(curveProblem(curve).value_or(""),
            "weight 3 is nan; weights must be finite and greater than 0");
}

}  // namespace
}  // namespace flypath::spline
