#include "spline/bspline_curve.h"

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <gtest/gtest.h>

#include "naive_cox_de_boor.h"
#include "spline/basis.h"
#include "spline/bezier.h"
#include "spline_test_support.h"

namespace flypath::spline {
namespace {

using testing::naiveBasis;
using testing::naiveBasisRightLimit;
using testing::text;

// The smallest non-zero knot gap randomKnots makes; derivatives scale with its inverse.
constexpr double kMinGap = 0.1;

// P(t) = sum_k P_k N_{k,m}(t) from the seed's recursion, with flypath's left-end rule.
glm::dvec3 definition(const BSplineCurve& curve, double t) {
  const bool leftEnd = t == curve.knots[curve.order - 1];
  glm::dvec3 sum(0.0);
  for (size_t k = 0; k < curve.points.size(); ++k) {
    const int i = static_cast<int>(k);
    sum += (leftEnd ? naiveBasisRightLimit(curve.knots, i, curve.order, t)
                    : naiveBasis(curve.knots, i, curve.order, t)) *
           curve.points[k];
  }
  return sum;
}

BSplineCurve randomCurve(std::mt19937& rng, int maxMultiplicity, bool clamped) {
  return testing::randomCurve(rng, 1, 6, {clamped, maxMultiplicity, 0.3});
}

// Boehm's knot insertion (The NURBS Book, A5.1, one knot): the same curve over a knot
// vector with tau added.
BSplineCurve insertKnot(const BSplineCurve& curve, double tau) {
  const int p = curve.order - 1;
  // The span k with t_k <= tau < t_{k+1}.
  const int k = static_cast<int>(std::upper_bound(curve.knots.begin(), curve.knots.end(), tau) -
                                 curve.knots.begin()) -
                1;
  BSplineCurve result{curve.order, curve.knots, {}};
  result.knots.insert(result.knots.begin() + k + 1, tau);
  const int L = static_cast<int>(curve.points.size()) - 1;
  for (int i = 0; i <= L + 1; ++i) {
    if (i <= k - p) {
      result.points.push_back(curve.points[i]);
    } else if (i >= k + 1) {
      result.points.push_back(curve.points[i - 1]);
    } else {
      const double alpha = (tau - curve.knots[i]) / (curve.knots[i + p] - curve.knots[i]);
      result.points.push_back(alpha * curve.points[i] + (1.0 - alpha) * curve.points[i - 1]);
    }
  }
  return result;
}

// d^j/dt^j at t - delta of the polynomial whose derivatives at t are `derivatives`
// (all of them: the list ends at the degree).
std::vector<glm::dvec3> taylorShift(const std::vector<glm::dvec3>& derivatives, double delta) {
  const size_t n = derivatives.size();
  std::vector<glm::dvec3> shifted(n, glm::dvec3(0.0));
  for (size_t j = 0; j < n; ++j) {
    double factor = 1.0;
    for (size_t i = j; i < n; ++i) {
      shifted[j] += factor * derivatives[i];
      factor *= -delta / static_cast<double>(i - j + 1);
    }
  }
  return shifted;
}

// --- The seed's results ---------------------------------------------------------------------

// An open B-spline with m = L+1 (standard knots, all zeros then ones) is the Bezier curve of
// the same points.
TEST(BSplineCurve, OrderLPlus1OnStandardKnotsIsTheBezierCurve) {
  std::mt19937 rng(testing::kSeed);
  for (int L = 0; L <= 10; ++L) {
    const std::vector<glm::dvec3> points = testing::randomPoints(rng, L + 1);
    const BSplineCurve curve{L + 1, standardKnots(L + 1, L + 1), points};
    const BezierCurve bezier{points};
    const double scale = testing::maxNorm(points);
    for (int j = 0; j <= 50; ++j) {
      const double t = j / 50.0;
      const CurveDerivatives a = evaluateDerivatives(curve, t);
      const CurveDerivatives b = evaluateDerivatives(bezier, t);
      EXPECT_LE(glm::length(a.position - b.position), 1e-13 * scale) << "L=" << L << " t=" << t;
      EXPECT_LE(glm::length(a.first - b.first), 1e-12 * scale * (L + 1)) << "L=" << L << " t=" << t;
      EXPECT_LE(glm::length(a.second - b.second), 1e-11 * scale * (L + 1) * (L + 1))
          << "L=" << L << " t=" << t;
    }
  }
}

// The seed: with the standard knot vector the first and last points are interpolated.
TEST(BSplineCurve, StandardKnotsInterpolateFirstAndLastPoints) {
  std::mt19937 rng(testing::kSeed + 1);
  for (int order = 1; order <= 8; ++order)
    for (int pointCount = order; pointCount <= order + 6; ++pointCount) {
      const BSplineCurve curve{order, standardKnots(pointCount, order),
                               testing::randomPoints(rng, pointCount)};
      const double scale = testing::maxNorm(curve.points);
      const ParamRange domain = curve.domain();
      EXPECT_LE(glm::length(evaluate(curve, domain.begin) - curve.points.front()), 1e-15 * scale)
          << "order=" << order << " pointCount=" << pointCount;
      EXPECT_LE(glm::length(evaluate(curve, domain.end) - curve.points.back()), 1e-15 * scale)
          << "order=" << order << " pointCount=" << pointCount;
    }
  // The seed's example: 8 points, m = 4, T = (0,0,0,0,1,2,3,4,5,5,5,5).
  const std::vector<glm::dvec3> points = testing::randomPoints(rng, 8);
  const BSplineCurve seed{4, {0, 0, 0, 0, 1, 2, 3, 4, 5, 5, 5, 5}, points};
  EXPECT_LE(glm::length(evaluate(seed, 0.0) - points[0]), 1e-14);
  EXPECT_LE(glm::length(evaluate(seed, 5.0) - points[7]), 1e-14);
}

TEST(BSplineCurve, EqualsTheDefinitionWithTheSeedRecursion) {
  std::mt19937 rng(testing::kSeed + 2);
  for (int trial = 0; trial < 500; ++trial) {
    const BSplineCurve curve = randomCurve(rng, 6, trial % 2 == 0);
    const double scale = testing::maxNorm(curve.points);
    for (double t : testing::testParameters(rng, curve.knots, curve.order, 10)) {
      EXPECT_LE(glm::length(evaluate(curve, t) - definition(curve, t)), 1e-13 * scale)
          << "t=" << t << " " << text(curve);
    }
  }
}

// The seed: the curve lies in the convex hull of its control points; more strongly, in span
// k it lies in the hull of the m points P_{k-m+1} ... P_k.
TEST(BSplineCurve, StaysInConvexHullOfEachSpansPoints) {
  std::mt19937 rng(testing::kSeed + 3);
  for (int trial = 0; trial < 300; ++trial) {
    const BSplineCurve curve = randomCurve(rng, 6, trial % 2 == 0);
    const double scale = testing::maxNorm(curve.points);
    for (double t : testing::testParameters(rng, curve.knots, curve.order, 10)) {
      const int span = findSpan(curve.knots, curve.order, t);
      const std::span<const glm::dvec3> active(curve.points.data() + span - curve.order + 1,
                                               static_cast<size_t>(curve.order));
      const glm::dvec3 p = evaluate(curve, t);
      EXPECT_LE(testing::distanceToHull(p, active), 1e-13 * scale)
          << "t=" << t << " " << text(curve);
      EXPECT_LE(testing::distanceToHull(p, curve.points), 1e-13 * scale)
          << "t=" << t << " " << text(curve);
    }
  }
}

// The seed: B-splines are affine invariant.
TEST(BSplineCurve, AffineInvariance) {
  std::mt19937 rng(testing::kSeed + 4);
  for (int trial = 0; trial < 300; ++trial) {
    const BSplineCurve curve = randomCurve(rng, 3, trial % 2 == 0);
    const testing::Affine map = testing::randomAffine(rng);
    BSplineCurve transformed = curve;
    for (glm::dvec3& p : transformed.points) p = map(p);
    const double scale = 10.0 * testing::maxNorm(curve.points);
    for (double t : testing::testParameters(rng, curve.knots, curve.order, 5)) {
      const CurveDerivatives a = evaluateDerivatives(curve, t);
      const CurveDerivatives b = evaluateDerivatives(transformed, t);
      EXPECT_LE(glm::length(b.position - map(a.position)), 1e-13 * scale)
          << "t=" << t << " " << text(curve);
      // Velocities and accelerations transform by the linear part alone.
      EXPECT_LE(glm::length(b.first - map.linear * a.first), 1e-12 * scale / kMinGap)
          << "t=" << t << " " << text(curve);
      EXPECT_LE(glm::length(b.second - map.linear * a.second), 1e-11 * scale / (kMinGap * kMinGap))
          << "t=" << t << " " << text(curve);
    }
  }
}

// Linear precision: with control points at the Greville abscissae
// g_k = (t_{k+1} + ... + t_{k+m-1}) / (m-1) on a line, the curve is that line, traversed at
// unit parameter speed.
TEST(BSplineCurve, GrevillePointsReproduceTheLine) {
  std::mt19937 rng(testing::kSeed + 5);
  const glm::dvec3 direction(1.0, 2.0, -0.5);
  const glm::dvec3 origin(0.25, -1.0, 3.0);
  for (int trial = 0; trial < 300; ++trial) {
    BSplineCurve curve = testing::randomCurve(rng, 2, 6, {trial % 2 == 0, 5, 0.3});
    for (size_t k = 0; k < curve.points.size(); ++k) {
      double g = 0.0;
      for (int j = 1; j < curve.order; ++j) g += curve.knots[k + j];
      g /= curve.order - 1;
      curve.points[k] = origin + g * direction;
    }
    for (double t : testing::testParameters(rng, curve.knots, curve.order, 10)) {
      const CurveDerivatives d = evaluateDerivatives(curve, t);
      EXPECT_LE(glm::length(d.position - (origin + t * direction)), 1e-13)
          << "t=" << t << " " << text(curve);
      EXPECT_LE(glm::length(d.first - direction), 1e-12) << "t=" << t << " " << text(curve);
      EXPECT_LE(glm::length(d.second), 1e-10) << "t=" << t << " " << text(curve);
    }
  }
}

// Inserting a knot (Boehm) changes the representation, not the curve.
TEST(BSplineCurve, KnotInsertionLeavesTheCurveUnchanged) {
  std::mt19937 rng(testing::kSeed + 6);
  for (int trial = 0; trial < 300; ++trial) {
    const BSplineCurve curve = randomCurve(rng, 2, trial % 2 == 0);
    const ParamRange domain = curve.domain();
    // A random parameter, or an existing interior knot whose multiplicity stays <= m.
    double tau = testing::uniform(rng, domain.begin, domain.end);
    if (trial % 3 == 0) {
      for (double knot : curve.knots)
        if (knot > domain.begin && knot < domain.end &&
            std::count(curve.knots.begin(), curve.knots.end(), knot) < curve.order)
          tau = knot;
    }
    const BSplineCurve refined = insertKnot(curve, tau);
    ASSERT_FALSE(curveProblem(refined)) << *curveProblem(refined) << " tau=" << tau;
    const double scale = testing::maxNorm(curve.points);
    std::vector<double> ts = testing::testParameters(rng, refined.knots, refined.order, 20);
    for (double t : ts) {
      const CurveDerivatives a = evaluateDerivatives(curve, t);
      const CurveDerivatives b = evaluateDerivatives(refined, t);
      EXPECT_LE(glm::length(a.position - b.position), 1e-13 * scale)
          << "t=" << t << " tau=" << tau << " " << text(curve);
      // Derivatives agree wherever they are continuous in the refined curve, i.e. unless the
      // insertion raised a knot at t to multiplicity m-1 or m; compare away from tau.
      if (t != tau) {
        EXPECT_LE(glm::length(a.first - b.first), 1e-11 * scale / kMinGap)
            << "t=" << t << " tau=" << tau << " " << text(curve);
        EXPECT_LE(glm::length(a.second - b.second), 1e-9 * scale / (kMinGap * kMinGap))
            << "t=" << t << " tau=" << tau << " " << text(curve);
      }
    }
  }
}

// --- Derivatives ------------------------------------------------------------------------------

TEST(BSplineCurveDerivatives, MatchCentralDifferences) {
  std::mt19937 rng(testing::kSeed + 7);
  for (int trial = 0; trial < 500; ++trial) {
    const BSplineCurve curve = randomCurve(rng, 6, trial % 2 == 0);
    const double scale = testing::maxNorm(curve.points);
    auto position = [&](double x) { return evaluate(curve, x); };
    for (int span : testing::nonEmptySpans(curve.knots, curve.order)) {
      const double width = curve.knots[span + 1] - curve.knots[span];
      for (int j = 0; j < 3; ++j) {
        const double t = testing::randomInSpan(rng, curve.knots, span, 0.01);
        const double h = 2e-3 * width;
        const CurveDerivatives d = evaluateDerivatives(curve, t);
        EXPECT_LE(glm::length(d.first - testing::centralFirst(position, t, h)),
                  1e-8 * scale / kMinGap)
            << "t=" << t << " " << text(curve);
        EXPECT_LE(glm::length(d.second - testing::centralSecond(position, t, h)),
                  1e-6 * scale / (kMinGap * kMinGap))
            << "t=" << t << " " << text(curve);
      }
    }
  }
}

// evaluateDerivatives (fixed-order kernels for m = 2 ... 5) and derivativesUpTo (general
// kernel) agree; derivatives of order >= m vanish; the third derivative matches central
// differences of the second.
TEST(BSplineCurveDerivatives, DerivativesUpToAgreesAndGoesHigher) {
  std::mt19937 rng(testing::kSeed + 8);
  for (int trial = 0; trial < 400; ++trial) {
    const BSplineCurve curve = randomCurve(rng, 6, trial % 2 == 0);
    const double scale = testing::maxNorm(curve.points);
    for (double t : testing::testParameters(rng, curve.knots, curve.order, 5)) {
      const CurveDerivatives d = evaluateDerivatives(curve, t);
      const std::vector<glm::dvec3> all = derivativesUpTo(curve, t, curve.order + 1);
      ASSERT_EQ(all.size(), static_cast<size_t>(curve.order + 2));
      EXPECT_LE(glm::length(all[0] - d.position), 1e-14 * scale) << "t=" << t << text(curve);
      EXPECT_LE(glm::length(all[1] - d.first), 1e-13 * scale / kMinGap) << "t=" << t << text(curve);
      EXPECT_LE(glm::length(all[2] - d.second), 1e-12 * scale / (kMinGap * kMinGap))
          << "t=" << t << text(curve);
      for (int j = curve.order; j <= curve.order + 1; ++j)
        EXPECT_EQ(all[j], glm::dvec3(0.0)) << "j=" << j << " t=" << t << " " << text(curve);
    }
    for (int span : testing::nonEmptySpans(curve.knots, curve.order)) {
      const double t = testing::randomInSpan(rng, curve.knots, span, 0.05);
      const double h = 1e-3 * (curve.knots[span + 1] - curve.knots[span]);
      auto second = [&](double x) { return evaluateDerivatives(curve, x).second; };
      const glm::dvec3 third = derivativesUpTo(curve, t, 3)[3];
      EXPECT_LE(glm::length(third - testing::centralFirst(second, t, h)),
                1e-6 * scale / (kMinGap * kMinGap * kMinGap))
          << "t=" << t << " " << text(curve);
    }
  }
}

// The seed: B-splines of order m are m-2 smooth at simple knots; in general a knot of
// multiplicity mu leaves m-1-mu continuous derivatives and, for generic control points, a jump
// in the next one. The right limit at a knot comes from the Taylor expansion of the piece on
// the right, the left limit from evaluation at the knot (the seed's convention).
TEST(BSplineCurveDerivatives, SmoothnessAtKnotsIsMMinus1MinusMultiplicity) {
  std::mt19937 rng(testing::kSeed + 9);
  int jumpsSeen = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const BSplineCurve curve = randomCurve(rng, 6, trial % 2 == 0);
    const ParamRange domain = curve.domain();
    const double scale = testing::maxNorm(curve.points);
    for (double knot : domainBreakpoints(curve.knots, curve.order)) {
      if (knot == domain.begin || knot == domain.end) continue;
      const int mu = static_cast<int>(std::count(curve.knots.begin(), curve.knots.end(), knot));
      const int rightSpan = findSpan(curve.knots, curve.order, std::nextafter(knot, domain.end));
      const double delta = 0.5 * (curve.knots[rightSpan + 1] - knot);
      const std::vector<glm::dvec3> right =
          taylorShift(derivativesUpTo(curve, knot + delta, curve.order - 1), delta);
      const std::vector<glm::dvec3> left = derivativesUpTo(curve, knot, curve.order - 1);
      for (int j = 0; j < curve.order; ++j) {
        const double tolerance = 1e-10 * scale / std::pow(kMinGap, j + 1);
        const double jump = glm::length(left[j] - right[j]);
        if (j <= curve.order - 1 - mu) {
          EXPECT_LE(jump, tolerance) << "derivative " << j << " at knot " << knot
                                     << " (multiplicity " << mu << ") " << text(curve);
        } else if (j == curve.order - mu) {
          EXPECT_GT(jump, 1e3 * tolerance) << "derivative " << j << " at knot " << knot
                                           << " (multiplicity " << mu << ") " << text(curve);
          ++jumpsSeen;
        }
      }
    }
  }
  EXPECT_GT(jumpsSeen, 100);
}

// At the ends of a clamped curve: P'(t_{m-1}) = (m-1)/(t_m - t_1) (P_1 - P_0) and
// P'(t_{L+1}) = (m-1)/(t_{L+m-1} - t_L) (P_L - P_{L-1}).
TEST(BSplineCurveDerivatives, EndTangentsOfClampedCurves) {
  std::mt19937 rng(testing::kSeed + 10);
  for (int trial = 0; trial < 300; ++trial) {
    const BSplineCurve curve = testing::randomCurve(rng, 2, 6, {true, 3, 0.3});
    const int m = curve.order;
    const int L = static_cast<int>(curve.points.size()) - 1;
    const auto& t = curve.knots;
    const auto& p = curve.points;
    const ParamRange domain = curve.domain();
    const glm::dvec3 start = (m - 1) / (t[m] - t[1]) * (p[1] - p[0]);
    const glm::dvec3 end = (m - 1) / (t[L + m - 1] - t[L]) * (p[L] - p[L - 1]);
    const double scale = testing::maxNorm(curve.points) / kMinGap;
    EXPECT_LE(glm::length(evaluateDerivatives(curve, domain.begin).first - start), 1e-13 * scale)
        << text(curve);
    EXPECT_LE(glm::length(evaluateDerivatives(curve, domain.end).first - end), 1e-13 * scale)
        << text(curve);
  }
}

TEST(BSplineCurveDerivatives, DerivCountLimitsWhatIsComputed) {
  std::mt19937 rng(testing::kSeed + 11);
  const BSplineCurve curve{4, standardKnots(6, 4), testing::randomPoints(rng, 6)};
  const CurveDerivatives none = evaluateDerivatives(curve, 1.3, 0);
  EXPECT_EQ(none.position, evaluate(curve, 1.3));
  EXPECT_EQ(none.first, glm::dvec3(0.0));
  EXPECT_EQ(none.second, glm::dvec3(0.0));
  const CurveDerivatives one = evaluateDerivatives(curve, 1.3, 1);
  EXPECT_NE(one.first, glm::dvec3(0.0));
  EXPECT_EQ(one.second, glm::dvec3(0.0));
  const CurveDerivatives two = evaluateDerivatives(curve, 1.3, 2);
  EXPECT_NE(two.second, glm::dvec3(0.0));
  // Out-of-range counts are clamped to 0 ... 2.
  EXPECT_EQ(evaluateDerivatives(curve, 1.3, 7).second, two.second);
  EXPECT_EQ(evaluateDerivatives(curve, 1.3, -1).first, glm::dvec3(0.0));
  // A linear curve has no second derivative, a constant one no first.
  const BSplineCurve line{2, standardKnots(3, 2), testing::randomPoints(rng, 3)};
  EXPECT_EQ(evaluateDerivatives(line, 0.5).second, glm::dvec3(0.0));
  const BSplineCurve steps{1, uniformKnots(3, 1), testing::randomPoints(rng, 3)};
  EXPECT_EQ(evaluateDerivatives(steps, 0.5).first, glm::dvec3(0.0));
}

// derivCount 0, 1 and 2 take different kernels (value only, value and first derivative, the
// general derivative triangle); they agree wherever they overlap.
TEST(BSplineCurveDerivatives, DerivCountPathsAgree) {
  std::mt19937 rng(testing::kSeed + 17);
  for (int trial = 0; trial < 500; ++trial) {
    const BSplineCurve curve = randomCurve(rng, 6, trial % 2 == 0);
    const double scale = testing::maxNorm(curve.points);
    for (double t : testing::testParameters(rng, curve.knots, curve.order, 10)) {
      const CurveDerivatives zero = evaluateDerivatives(curve, t, 0);
      const CurveDerivatives one = evaluateDerivatives(curve, t, 1);
      const CurveDerivatives two = evaluateDerivatives(curve, t, 2);
      EXPECT_LE(glm::length(zero.position - two.position), 1e-14 * scale)
          << "t=" << t << " " << text(curve);
      EXPECT_LE(glm::length(one.position - two.position), 1e-14 * scale)
          << "t=" << t << " " << text(curve);
      EXPECT_LE(glm::length(one.first - two.first), 1e-13 * scale / kMinGap)
          << "t=" << t << " " << text(curve);
    }
  }
}

// The span hint changes nothing but the speed, and receives the span.
TEST(BSplineCurveDerivatives, SpanHintGivesTheSameResults) {
  std::mt19937 rng(testing::kSeed + 12);
  for (int trial = 0; trial < 300; ++trial) {
    const BSplineCurve curve = randomCurve(rng, 6, trial % 2 == 0);
    int hint = -1;
    for (double t : testing::testParameters(rng, curve.knots, curve.order, 30)) {
      const CurveDerivatives a = evaluateDerivatives(curve, t, 2, &hint);
      const CurveDerivatives b = evaluateDerivatives(curve, t, 2);
      EXPECT_EQ(hint, findSpan(curve.knots, curve.order, t)) << "t=" << t << " " << text(curve);
      EXPECT_EQ(a.position, b.position) << "t=" << t << " " << text(curve);
      EXPECT_EQ(a.first, b.first) << "t=" << t << " " << text(curve);
      EXPECT_EQ(a.second, b.second) << "t=" << t << " " << text(curve);
    }
  }
}

// --- Domain and conventions -------------------------------------------------------------------

TEST(BSplineCurve, ClampsParametersToTheDomain) {
  std::mt19937 rng(testing::kSeed + 13);
  for (int trial = 0; trial < 100; ++trial) {
    const BSplineCurve curve = randomCurve(rng, 3, trial % 2 == 0);
    const ParamRange domain = curve.domain();
    for (double outside : {1e-9, 0.5, 100.0}) {
      EXPECT_EQ(evaluate(curve, domain.begin - outside), evaluate(curve, domain.begin))
          << text(curve);
      EXPECT_EQ(evaluate(curve, domain.end + outside), evaluate(curve, domain.end)) << text(curve);
      EXPECT_EQ(evaluateDerivatives(curve, domain.end + outside).first,
                evaluateDerivatives(curve, domain.end).first)
          << text(curve);
    }
  }
}

// The value at the left end of the domain is the right limit, at the right end the left
// limit, also for unclamped knot vectors with repeated knots at the ends.
TEST(BSplineConventions, DomainEndsAreLimitsFromInside) {
  std::mt19937 rng(testing::kSeed + 14);
  for (int trial = 0; trial < 500; ++trial) {
    const BSplineCurve curve = randomCurve(rng, 6, trial % 3 == 0);
    const ParamRange domain = curve.domain();
    const double scale = testing::maxNorm(curve.points);
    const double inside = 1e-12 * domain.length();
    const glm::dvec3 begin = evaluate(curve, domain.begin);
    const glm::dvec3 end = evaluate(curve, domain.end);
    EXPECT_LE(glm::length(begin - evaluate(curve, domain.begin + inside)), 1e-7 * scale)
        << text(curve);
    EXPECT_LE(glm::length(end - evaluate(curve, domain.end - inside)), 1e-7 * scale) << text(curve);
    EXPECT_LE(glm::length(begin - definition(curve, domain.begin)), 1e-13 * scale) << text(curve);
  }
}

// At an interior knot of multiplicity m the curve jumps; the value there is the left limit.
TEST(BSplineConventions, InteriorKnotOfMultiplicityMTakesTheLeftLimit) {
  // m = 3 with knot 1 of multiplicity 3: P(1) = P_2 (end of the first piece), and just after
  // 1 the curve starts at P_3.
  const std::vector<glm::dvec3> points{{0, 0, 0}, {1, 2, 0}, {2, 0, 1},
                                       {5, 5, 5}, {6, 4, 5}, {7, 5, 6}};
  const BSplineCurve curve{3, {0, 0, 0, 1, 1, 1, 2, 2, 2}, points};
  ASSERT_FALSE(curveProblem(curve));
  EXPECT_LE(glm::length(evaluate(curve, 1.0) - points[2]), 1e-15);
  EXPECT_LE(glm::length(evaluate(curve, std::nextafter(1.0, 2.0)) - points[3]), 1e-14);
  EXPECT_LE(glm::length(evaluate(curve, std::nextafter(1.0, 0.0)) - points[2]), 1e-14);
  // The derivative at the knot is the left one too: 2 (P_2 - P_1).
  EXPECT_LE(glm::length(evaluateDerivatives(curve, 1.0).first - 2.0 * (points[2] - points[1])),
            1e-14);

  // Random curves: at every interior knot of multiplicity m, value = left limit.
  std::mt19937 rng(testing::kSeed + 15);
  int discontinuities = 0;
  for (int trial = 0; trial < 500; ++trial) {
    const BSplineCurve c = testing::randomCurve(rng, 1, 6, {trial % 2 == 0, 6, 0.5});
    const ParamRange domain = c.domain();
    const double scale = testing::maxNorm(c.points);
    for (double knot : domainBreakpoints(c.knots, c.order)) {
      if (knot == domain.begin || knot == domain.end) continue;
      if (std::count(c.knots.begin(), c.knots.end(), knot) != c.order) continue;
      ++discontinuities;
      const double delta = 1e-12;
      const glm::dvec3 at = evaluate(c, knot);
      EXPECT_LE(glm::length(at - evaluate(c, knot - delta)), 1e-9 * scale)
          << "knot=" << knot << " " << text(c);
      // The jump is to a different control point: the left limit is the last point of the
      // left piece, the right limit the first of the right piece.
      const int span = findSpan(c.knots, c.order, knot);
      EXPECT_LE(glm::length(at - c.points[span]), 1e-13 * scale)
          << "knot=" << knot << " " << text(c);
      EXPECT_LE(glm::length(evaluate(c, knot + delta) - c.points[span + 1]), 1e-9 * scale)
          << "knot=" << knot << " " << text(c);
    }
  }
  EXPECT_GT(discontinuities, 50);
}

// A knot of multiplicity m-1 makes the curve pass through a control point there.
TEST(BSplineConventions, KnotOfMultiplicityMMinus1InterpolatesAControlPoint) {
  std::mt19937 rng(testing::kSeed + 16);
  const std::vector<glm::dvec3> points = testing::randomPoints(rng, 7);
  const BSplineCurve curve{4, {0, 0, 0, 0, 1, 1, 1, 2, 2, 2, 2}, points};
  ASSERT_FALSE(curveProblem(curve));
  EXPECT_LE(glm::length(evaluate(curve, 1.0) - points[3]), 1e-14);
  EXPECT_LE(glm::length(evaluate(curve, std::nextafter(1.0, 2.0)) - points[3]), 1e-13);
}

// Order 1: P(t) = P_k on (t_k, t_{k+1}], and P_{m-1} at the left end.
TEST(BSplineConventions, OrderOneIsPiecewiseConstantOnHalfOpenSpans) {
  const std::vector<glm::dvec3> points{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}};
  const BSplineCurve curve{1, {0, 1, 2, 3, 4}, points};
  EXPECT_EQ(evaluate(curve, 0.0), points[0]);
  EXPECT_EQ(evaluate(curve, 0.5), points[0]);
  EXPECT_EQ(evaluate(curve, 1.0), points[0]);
  EXPECT_EQ(evaluate(curve, std::nextafter(1.0, 2.0)), points[1]);
  EXPECT_EQ(evaluate(curve, 2.0), points[1]);
  EXPECT_EQ(evaluate(curve, 3.5), points[3]);
  EXPECT_EQ(evaluate(curve, 4.0), points[3]);
}

// --- Validation -------------------------------------------------------------------------------

TEST(CurveProblem, AcceptsValidCurve) {
  const BSplineCurve curve{3, standardKnots(5, 3), std::vector<glm::dvec3>(5, glm::dvec3(1.0))};
  EXPECT_FALSE(curveProblem(curve));
}

TEST(CurveProblem, ReportsKnotProblems) {
  const BSplineCurve wrongCount{3, {0, 0, 0, 1, 1, 1}, std::vector<glm::dvec3>(4, glm::dvec3(0))};
  EXPECT_EQ(curveProblem(wrongCount).value_or(""),
            "order 3 with 4 control points needs L+m+1 = 7 knots, got 6");
  const BSplineCurve noPoints{4, {}, {}};
  EXPECT_EQ(curveProblem(noPoints).value_or(""), "a B-spline needs at least one control point");
  const BSplineCurve tooFew{4, standardKnots(3, 3), std::vector<glm::dvec3>(3, glm::dvec3(0))};
  EXPECT_EQ(curveProblem(tooFew).value_or(""), "order 4 needs at least 4 control points, got 3");
}

TEST(CurveProblem, RejectsNonFiniteControlPoint) {
  std::vector<glm::dvec3> points(5, glm::dvec3(1.0));
  points[2].y = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(curveProblem(BSplineCurve{3, standardKnots(5, 3), points}).value_or(""),
            "control point 2 is not finite; coordinates must be numbers");
  points[2].y = 0.0;
  points[4].z = -std::numeric_limits<double>::infinity();
  EXPECT_EQ(curveProblem(BSplineCurve{3, standardKnots(5, 3), points}).value_or(""),
            "control point 4 is not finite; coordinates must be numbers");
}

}  // namespace
}  // namespace flypath::spline
