#include "spline/bezier.h"

#include <cmath>
#include <random>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <gtest/gtest.h>

#include "spline_test_support.h"

namespace flypath::spline {
namespace {

using testing::text;

double binomial(int n, int k) {
  double result = 1.0;
  for (int i = 1; i <= k; ++i) result = result * (n - k + i) / i;
  return result;
}

// The seed's P(t) = sum_k B_k^L(t) P_k with B_k^L = C(L,k) (1-t)^(L-k) t^k, written out.
glm::dvec3 bernsteinForm(const std::vector<glm::dvec3>& points, double t) {
  const int L = static_cast<int>(points.size()) - 1;
  glm::dvec3 sum(0.0);
  for (int k = 0; k <= L; ++k)
    sum += binomial(L, k) * std::pow(1.0 - t, L - k) * std::pow(t, k) * points[k];
  return sum;
}

BezierCurve randomBezier(std::mt19937& rng, int degree) {
  return {testing::randomPoints(rng, degree + 1)};
}

TEST(Bernstein, SeedCubicPolynomials) {
  for (int j = 0; j <= 100; ++j) {
    const double t = j / 100.0;
    const double s = 1.0 - t;
    EXPECT_NEAR(bernstein(3, 0, t), s * s * s, 1e-16) << "t=" << t;
    EXPECT_NEAR(bernstein(3, 1, t), 3 * s * s * t, 1e-15) << "t=" << t;
    EXPECT_NEAR(bernstein(3, 2, t), 3 * s * t * t, 1e-15) << "t=" << t;
    EXPECT_NEAR(bernstein(3, 3, t), t * t * t, 1e-16) << "t=" << t;
  }
}

TEST(Bernstein, EqualsBinomialFormula) {
  for (int L = 0; L <= 20; ++L)
    for (int j = 0; j <= 50; ++j) {
      const double t = j / 50.0;
      const std::vector<double> all = bernsteinAll(L, t);
      ASSERT_EQ(all.size(), static_cast<size_t>(L + 1));
      for (int k = 0; k <= L; ++k) {
        const double expected = binomial(L, k) * std::pow(1.0 - t, L - k) * std::pow(t, k);
        EXPECT_NEAR(bernstein(L, k, t), expected, 1e-14) << "L=" << L << " k=" << k << " t=" << t;
        EXPECT_EQ(all[k], bernstein(L, k, t)) << "L=" << L << " k=" << k << " t=" << t;
      }
    }
}

// The seed: Bernstein polynomials sum to one on [0, 1]; they are non-negative there.
TEST(Bernstein, SumToOneAndNonNegative) {
  std::mt19937 rng(testing::kSeed);
  for (int L = 0; L <= 30; ++L)
    for (int j = 0; j < 100; ++j) {
      const double t = j == 0 ? 0.0 : (j == 1 ? 1.0 : testing::uniform(rng, 0.0, 1.0));
      double sum = 0.0;
      for (double b : bernsteinAll(L, t)) {
        EXPECT_GE(b, 0.0) << "L=" << L << " t=" << t;
        sum += b;
      }
      EXPECT_NEAR(sum, 1.0, 1e-14) << "L=" << L << " t=" << t;
    }
}

TEST(Bernstein, ZeroForIndicesOutsideZeroToL) {
  EXPECT_EQ(bernstein(3, -1, 0.5), 0.0);
  EXPECT_EQ(bernstein(3, 4, 0.5), 0.0);
  EXPECT_EQ(bernstein(0, 0, 0.3), 1.0);
}

// The seed's construction with three points: A(t), B(t), then P = (1-t) A + t B.
TEST(BezierEvaluate, QuadraticEqualsSeedConstruction) {
  std::mt19937 rng(testing::kSeed + 1);
  for (int trial = 0; trial < 200; ++trial) {
    const BezierCurve curve = randomBezier(rng, 2);
    const glm::dvec3 &p0 = curve.points[0], &p1 = curve.points[1], &p2 = curve.points[2];
    for (int j = 0; j <= 20; ++j) {
      const double t = j / 20.0;
      const glm::dvec3 a = (1 - t) * p0 + t * p1;
      const glm::dvec3 b = (1 - t) * p1 + t * p2;
      const glm::dvec3 expected = (1 - t) * a + t * b;
      const glm::dvec3 closed = (1 - t) * (1 - t) * p0 + 2 * (1 - t) * t * p1 + t * t * p2;
      EXPECT_LE(glm::length(evaluate(curve, t) - expected), 1e-14) << "t=" << t;
      EXPECT_LE(glm::length(evaluate(curve, t) - closed), 1e-13) << "t=" << t;
    }
  }
}

TEST(BezierEvaluate, EqualsBernsteinFormForAnyDegree) {
  std::mt19937 rng(testing::kSeed + 2);
  for (int trial = 0; trial < 300; ++trial) {
    const BezierCurve curve = randomBezier(rng, trial % 12);
    for (int j = 0; j < 20; ++j) {
      const double t = testing::uniform(rng, 0.0, 1.0);
      EXPECT_LE(glm::length(evaluate(curve, t) - bernsteinForm(curve.points, t)), 1e-12)
          << "t=" << t << " points=" << text(curve.points);
    }
  }
}

// The seed: the first and last control points are always interpolated.
TEST(BezierEvaluate, InterpolatesFirstAndLastPoints) {
  std::mt19937 rng(testing::kSeed + 3);
  for (int degree = 0; degree <= 15; ++degree) {
    const BezierCurve curve = randomBezier(rng, degree);
    EXPECT_EQ(evaluate(curve, 0.0), curve.points.front()) << "degree=" << degree;
    EXPECT_EQ(evaluate(curve, 1.0), curve.points.back()) << "degree=" << degree;
  }
}

// The seed: Bezier curves are affine invariant: transforming the control points transforms
// the curve.
TEST(BezierEvaluate, AffineInvariance) {
  std::mt19937 rng(testing::kSeed + 4);
  for (int trial = 0; trial < 300; ++trial) {
    BezierCurve curve = randomBezier(rng, trial % 9);
    const testing::Affine map = testing::randomAffine(rng);
    BezierCurve transformed = curve;
    for (glm::dvec3& p : transformed.points) p = map(p);
    for (int j = 0; j < 10; ++j) {
      const double t = testing::uniform(rng, 0.0, 1.0);
      const glm::dvec3 expected = map(evaluate(curve, t));
      EXPECT_LE(glm::length(evaluate(transformed, t) - expected), 1e-12)
          << "t=" << t << " points=" << text(curve.points);
    }
  }
}

// The seed: the curve lies in the convex hull of its control points.
TEST(BezierEvaluate, StaysInConvexHull) {
  std::mt19937 rng(testing::kSeed + 5);
  for (int trial = 0; trial < 200; ++trial) {
    const BezierCurve curve = randomBezier(rng, 1 + trial % 8);
    for (int j = 0; j < 10; ++j) {
      const double t = testing::uniform(rng, 0.0, 1.0);
      EXPECT_LE(testing::distanceToHull(evaluate(curve, t), curve.points), 1e-12)
          << "t=" << t << " points=" << text(curve.points);
    }
  }
}

// The hull distance used by these tests is exact: zero inside, the true distance outside.
TEST(BezierEvaluate, ConvexHullDistanceIsExact) {
  const std::vector<glm::dvec3> square{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  EXPECT_LE(testing::distanceToHull(glm::dvec3(0.5, 0.5, 0.0), square), 1e-16);
  EXPECT_NEAR(testing::distanceToHull(glm::dvec3(0.5, 0.5, 1e-6), square), 1e-6, 1e-20);
  EXPECT_NEAR(testing::distanceToHull(glm::dvec3(1.01, 0.5, 0.0), square), 0.01, 1e-16);
  EXPECT_NEAR(testing::distanceToHull(glm::dvec3(2, 2, 0), square), std::sqrt(2.0), 1e-15);
  const std::vector<glm::dvec3> tetrahedron{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  EXPECT_LE(testing::distanceToHull(glm::dvec3(0.2, 0.2, 0.2), tetrahedron), 1e-16);
  // Beyond the face x + y + z = 1, at distance (1.5 - 1) / sqrt(3).
  EXPECT_NEAR(testing::distanceToHull(glm::dvec3(0.5, 0.5, 0.5), tetrahedron), 0.5 / std::sqrt(3.0),
              1e-15);
  const std::vector<glm::dvec3> segment{{0, 0, 0}, {2, 0, 0}};
  EXPECT_NEAR(testing::distanceToHull(glm::dvec3(1, 1e-9, 0), segment), 1e-9, 1e-22);
}

// Outside [0, 1] the curve extrapolates the same polynomial.
TEST(BezierEvaluate, ExtrapolatesOutsideZeroOne) {
  std::mt19937 rng(testing::kSeed + 6);
  const BezierCurve curve = randomBezier(rng, 4);
  for (double t : {-0.5, -0.1, 1.2, 1.7})
    EXPECT_LE(glm::length(evaluate(curve, t) - bernsteinForm(curve.points, t)), 1e-11) << "t=" << t;
}

// --- Derivatives --------------------------------------------------------------------------

TEST(BezierDerivatives, EndTangentsAreScaledFirstAndLastLegs) {
  std::mt19937 rng(testing::kSeed + 7);
  for (int degree = 1; degree <= 10; ++degree) {
    const BezierCurve curve = randomBezier(rng, degree);
    const auto& p = curve.points;
    const CurveDerivatives start = evaluateDerivatives(curve, 0.0);
    const CurveDerivatives end = evaluateDerivatives(curve, 1.0);
    EXPECT_LE(glm::length(start.first - double(degree) * (p[1] - p[0])), 1e-12)
        << "degree=" << degree;
    EXPECT_LE(glm::length(end.first - double(degree) * (p[degree] - p[degree - 1])), 1e-12)
        << "degree=" << degree;
    if (degree >= 2) {
      const glm::dvec3 expected = double(degree * (degree - 1)) * (p[2] - 2.0 * p[1] + p[0]);
      EXPECT_LE(glm::length(start.second - expected), 1e-11) << "degree=" << degree;
    }
  }
}

// The seed's hodograph P'(t) = L sum B_k^(L-1) dP_k, written out, and central differences.
TEST(BezierDerivatives, MatchHodographAndCentralDifferences) {
  std::mt19937 rng(testing::kSeed + 8);
  for (int trial = 0; trial < 300; ++trial) {
    const BezierCurve curve = randomBezier(rng, trial % 10);
    const int L = curve.degree();
    std::vector<glm::dvec3> differences;
    for (int k = 0; k < L; ++k) differences.push_back(curve.points[k + 1] - curve.points[k]);
    const double scale = testing::maxNorm(curve.points);
    for (int j = 0; j < 10; ++j) {
      const double t = testing::uniform(rng, 0.0, 1.0);
      const CurveDerivatives d = evaluateDerivatives(curve, t);
      EXPECT_LE(glm::length(d.position - evaluate(curve, t)), 1e-14 * scale) << "t=" << t;
      const glm::dvec3 hodograph =
          L == 0 ? glm::dvec3(0.0) : double(L) * bernsteinForm(differences, t);
      EXPECT_LE(glm::length(d.first - hodograph), 1e-11 * scale) << "t=" << t << " L=" << L;
      auto position = [&](double x) { return evaluate(curve, x); };
      const double h = 1e-3;
      const double bound1 = 1e-7 * scale * (1 + L * L);
      const double bound2 = 1e-6 * scale * (1 + L * L * L * L);
      EXPECT_LE(glm::length(d.first - testing::centralFirst(position, t, h)), bound1)
          << "t=" << t << " points=" << text(curve.points);
      EXPECT_LE(glm::length(d.second - testing::centralSecond(position, t, h)), bound2)
          << "t=" << t << " points=" << text(curve.points);
    }
  }
}

TEST(BezierDerivatives, DerivCountLimitsWhatIsComputed) {
  std::mt19937 rng(testing::kSeed + 9);
  const BezierCurve curve = randomBezier(rng, 5);
  const CurveDerivatives none = evaluateDerivatives(curve, 0.3, 0);
  EXPECT_EQ(none.position, evaluate(curve, 0.3));
  EXPECT_EQ(none.first, glm::dvec3(0.0));
  EXPECT_EQ(none.second, glm::dvec3(0.0));
  const CurveDerivatives one = evaluateDerivatives(curve, 0.3, 1);
  EXPECT_NE(one.first, glm::dvec3(0.0));
  EXPECT_EQ(one.second, glm::dvec3(0.0));
  const CurveDerivatives two = evaluateDerivatives(curve, 0.3, 2);
  EXPECT_EQ(two.first, one.first);
  EXPECT_NE(two.second, glm::dvec3(0.0));
}

TEST(BezierDerivatives, LowDegrees) {
  // Degree 0: a point, no motion.
  const BezierCurve point{{glm::dvec3(1, 2, 3)}};
  const CurveDerivatives p = evaluateDerivatives(point, 0.4);
  EXPECT_EQ(p.position, glm::dvec3(1, 2, 3));
  EXPECT_EQ(p.first, glm::dvec3(0.0));
  EXPECT_EQ(p.second, glm::dvec3(0.0));
  // Degree 1: constant velocity, no acceleration.
  const BezierCurve line{{glm::dvec3(1, 2, 3), glm::dvec3(2, 0, 7)}};
  const CurveDerivatives l = evaluateDerivatives(line, 0.25);
  EXPECT_EQ(l.position, glm::dvec3(1.25, 1.5, 4.0));
  EXPECT_EQ(l.first, glm::dvec3(1, -2, 4));
  EXPECT_EQ(l.second, glm::dvec3(0.0));
}

}  // namespace
}  // namespace flypath::spline
