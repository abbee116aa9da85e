#include "spline/basis.h"

#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "naive_cox_de_boor.h"
#include "spline/bezier.h"
#include "spline_test_support.h"

namespace flypath::spline {
namespace {

using testing::naiveBasis;
using testing::naiveBasisRightLimit;
using testing::text;

// The seed's N_{0,3} on uniform knots 0, 1, 2, ...
double seedQuadratic(double t) {
  if (t <= 0.0 || t > 3.0) return 0.0;
  if (t <= 1.0) return 0.5 * t * t;
  if (t <= 2.0) return 0.75 - (t - 1.5) * (t - 1.5);
  return 0.5 * (3.0 - t) * (3.0 - t);
}

double seedQuadraticDerivative(double t) {
  if (t <= 0.0 || t > 3.0) return 0.0;
  if (t <= 1.0) return t;
  if (t <= 2.0) return -2.0 * (t - 1.5);
  return -(3.0 - t);
}

// The seed's N_{0,4} = u(1-t), v(2-t), v(t-2), u(t-3) on [0,1], [1,2], [2,3], [3,4].
double seedU(double t) {
  return (1.0 - t) * (1.0 - t) * (1.0 - t) / 6.0;
}
double seedV(double t) {
  return (3.0 * t * t * t - 6.0 * t * t + 4.0) / 6.0;
}
double seedCubic(double t) {
  if (t <= 0.0 || t > 4.0) return 0.0;
  if (t <= 1.0) return seedU(1.0 - t);
  if (t <= 2.0) return seedV(2.0 - t);
  if (t <= 3.0) return seedV(t - 2.0);
  return seedU(t - 3.0);
}

// The basis value flypath defines: the seed's (left limits), except the right limit at the
// left end of the domain.
double expectedBasis(std::span<const double> knots, int k, int order, double t) {
  return t == knots[order - 1] ? naiveBasisRightLimit(knots, k, order, t)
                               : naiveBasis(knots, k, order, t);
}

// --- The seed's closed forms -------------------------------------------------------------

TEST(BasisFunction, SeedQuadraticOnUniformKnots) {
  const KnotVector knots = uniformKnots(6, 3);  // 0, 1, ..., 8
  for (int j = 0; j <= 800; ++j) {
    const double t = j / 100.0;
    EXPECT_NEAR(basisFunction(knots, 0, 3, t), seedQuadratic(t), 1e-15) << "t=" << t;
    EXPECT_NEAR(basisFunctionDerivative(knots, 0, 3, t), seedQuadraticDerivative(t), 1e-14)
        << "t=" << t;
  }
  // The joints: g(1) = 1/2, g(1.5) = 3/4, g(2) = 1/2.
  EXPECT_EQ(basisFunction(knots, 0, 3, 1.0), 0.5);
  EXPECT_EQ(basisFunction(knots, 0, 3, 1.5), 0.75);
  EXPECT_EQ(basisFunction(knots, 0, 3, 2.0), 0.5);
}

TEST(BasisFunction, SeedQuadraticIsTranslationInvariant) {
  // On uniform knots N_{k,3}(t) = N_{0,3}(t - k).
  const KnotVector knots = uniformKnots(6, 3);
  for (int k = 0; k < 6; ++k)
    for (int j = 0; j <= 300; ++j) {
      const double t = k + j / 100.0;
      EXPECT_NEAR(basisFunction(knots, k, 3, t), seedQuadratic(t - k), 1e-14)
          << "k=" << k << " t=" << t;
    }
}

TEST(BasisFunction, SeedCubicUVForm) {
  const KnotVector knots = uniformKnots(8, 4);  // 0, 1, ..., 11
  for (int j = 0; j <= 500; ++j) {
    const double t = j / 100.0;
    EXPECT_NEAR(basisFunction(knots, 0, 4, t), seedCubic(t), 1e-15) << "t=" << t;
  }
  // Symmetric about t = 2, with N(2) = 2/3 and N(1) = N(3) = 1/6.
  EXPECT_NEAR(basisFunction(knots, 0, 4, 2.0), 2.0 / 3.0, 1e-16);
  EXPECT_NEAR(basisFunction(knots, 0, 4, 1.0), 1.0 / 6.0, 1e-16);
  EXPECT_NEAR(basisFunction(knots, 0, 4, 3.0), 1.0 / 6.0, 1e-16);
  for (int j = 0; j <= 200; ++j) {
    const double d = j / 100.0;
    EXPECT_NEAR(basisFunction(knots, 0, 4, 2.0 - d), basisFunction(knots, 0, 4, 2.0 + d), 1e-15)
        << "d=" << d;
  }
}

// The test oracle itself reproduces the seed's closed forms.
TEST(NaiveCoxDeBoor, ReproducesTheSeedClosedForms) {
  const KnotVector knots = uniformKnots(8, 4);
  for (int j = 0; j <= 500; ++j) {
    const double t = j / 100.0;
    EXPECT_NEAR(naiveBasis(knots, 0, 3, t), seedQuadratic(t), 1e-15) << "t=" << t;
    EXPECT_NEAR(naiveBasis(knots, 0, 4, t), seedCubic(t), 1e-15) << "t=" << t;
  }
  // Order 1 is the seed's indicator of (t_k, t_{k+1}].
  EXPECT_EQ(naiveBasis(knots, 2, 1, 2.0), 0.0);
  EXPECT_EQ(naiveBasis(knots, 2, 1, 2.5), 1.0);
  EXPECT_EQ(naiveBasis(knots, 2, 1, 3.0), 1.0);
  EXPECT_EQ(naiveBasisRightLimit(knots, 2, 1, 2.0), 1.0);
  EXPECT_EQ(naiveBasisRightLimit(knots, 2, 1, 3.0), 0.0);
}

// The seed: with m = L+1 and the standard knot vector, N_{k,L+1}(t) = B_k^L(t).
TEST(BasisFunction, OpenBasisOfOrderLPlus1IsBernstein) {
  for (int L = 0; L <= 10; ++L) {
    const KnotVector knots = standardKnots(L + 1, L + 1);
    for (int j = 0; j <= 100; ++j) {
      const double t = j / 100.0;
      for (int k = 0; k <= L; ++k)
        EXPECT_NEAR(basisFunction(knots, k, L + 1, t), bernstein(L, k, t), 1e-14)
            << "L=" << L << " k=" << k << " t=" << t;
    }
  }
}

// --- Properties over random knot vectors ----------------------------------------------------

struct RandomKnotCase {
  int order;
  int pointCount;
  KnotVector knots;
};

// Orders 1..6, clamped and unclamped, interior multiplicities up to m.
std::vector<RandomKnotCase> randomKnotCases(int count) {
  std::mt19937 rng(testing::kSeed);
  std::vector<RandomKnotCase> cases;
  for (int j = 0; j < count; ++j) {
    const int order = 1 + j % 6;
    const int pointCount = order + testing::uniformInt(rng, 0, 6);
    const bool clamped = (j / 6) % 2 == 0;
    cases.push_back(
        {order, pointCount, testing::randomKnots(rng, pointCount, order, {clamped, order, 0.35})});
  }
  return cases;
}

TEST(BasisFunctions, PartitionOfUnityAndNonNegative) {
  std::mt19937 rng(testing::kSeed + 1);
  for (const RandomKnotCase& c : randomKnotCases(600)) {
    for (double t : testing::testParameters(rng, c.knots, c.order, 20)) {
      const int span = findSpan(c.knots, c.order, t);
      double values[kMaxOrder];
      basisFunctions(c.knots, span, c.order, t, values);
      double sum = 0.0;
      for (int i = 0; i < c.order; ++i) {
        EXPECT_GE(values[i], 0.0) << "i=" << i << " t=" << t << " knots=" << text(c.knots);
        sum += values[i];
      }
      EXPECT_NEAR(sum, 1.0, 1e-14)
          << "t=" << t << " order=" << c.order << " knots=" << text(c.knots);
      // The same with the one-function evaluator, over all k.
      double total = 0.0;
      for (int k = 0; k < c.pointCount; ++k) total += basisFunction(c.knots, k, c.order, t);
      EXPECT_NEAR(total, 1.0, 1e-14)
          << "t=" << t << " order=" << c.order << " knots=" << text(c.knots);
    }
  }
}

TEST(BasisFunctions, SpanKernelEqualsNaiveCoxDeBoor) {
  std::mt19937 rng(testing::kSeed + 2);
  for (const RandomKnotCase& c : randomKnotCases(600)) {
    for (double t : testing::testParameters(rng, c.knots, c.order, 20)) {
      const int span = findSpan(c.knots, c.order, t);
      double values[kMaxOrder];
      basisFunctions(c.knots, span, c.order, t, values);
      const int first = span - c.order + 1;
      for (int k = 0; k < c.pointCount; ++k) {
        const double kernel = (k >= first && k <= span) ? values[k - first] : 0.0;
        EXPECT_NEAR(kernel, expectedBasis(c.knots, k, c.order, t), 1e-14)
            << "k=" << k << " t=" << t << " span=" << span << " order=" << c.order
            << " knots=" << text(c.knots);
      }
    }
  }
}

// The compile-time-order instantiations give the same values as the run-time one.
TEST(BasisFunctions, FixedOrderKernelsEqualGeneralKernel) {
  std::mt19937 rng(testing::kSeed + 3);
  for (const RandomKnotCase& c : randomKnotCases(300)) {
    for (double t : testing::testParameters(rng, c.knots, c.order, 10)) {
      const int span = findSpan(c.knots, c.order, t);
      double general[kMaxOrder];
      double fixed[kMaxOrder];
      basisFunctions(c.knots, span, c.order, t, general);
      switch (c.order) {
        case 2:
          basisFunctions<2>(c.knots, span, c.order, t, fixed);
          break;
        case 3:
          basisFunctions<3>(c.knots, span, c.order, t, fixed);
          break;
        case 4:
          basisFunctions<4>(c.knots, span, c.order, t, fixed);
          break;
        case 5:
          basisFunctions<5>(c.knots, span, c.order, t, fixed);
          break;
        default:
          basisFunctions<0>(c.knots, span, c.order, t, fixed);
          break;
      }
      for (int i = 0; i < c.order; ++i)
        EXPECT_EQ(general[i], fixed[i]) << "i=" << i << " t=" << t << " knots=" << text(c.knots);
    }
  }
}

TEST(BasisFunction, EqualsNaiveCoxDeBoorOnTheWholeKnotRange) {
  std::mt19937 rng(testing::kSeed + 4);
  for (const RandomKnotCase& c : randomKnotCases(400)) {
    // Parameters over [t_0, t_{L+m}], not only the domain, and at every knot.
    std::vector<double> ts(c.knots.begin(), c.knots.end());
    for (int j = 0; j < 20; ++j)
      ts.push_back(testing::uniform(rng, c.knots.front(), c.knots.back()));
    for (double t : ts)
      for (int k = 0; k < c.pointCount; ++k)
        EXPECT_NEAR(basisFunction(c.knots, k, c.order, t), expectedBasis(c.knots, k, c.order, t),
                    1e-14)
            << "k=" << k << " t=" << t << " order=" << c.order << " knots=" << text(c.knots);
  }
}

// N_{k,m} vanishes outside its support [t_k, t_{k+m}].
TEST(BasisFunction, LocalSupport) {
  std::mt19937 rng(testing::kSeed + 5);
  for (const RandomKnotCase& c : randomKnotCases(300)) {
    for (int k = 0; k < c.pointCount; ++k) {
      const double lo = c.knots[k];
      const double hi = c.knots[k + c.order];
      for (int j = 0; j < 10; ++j) {
        const double before = testing::uniform(rng, c.knots.front() - 1.0, lo);
        const double after = std::nextafter(hi, hi + 1.0) + testing::uniform(rng, 0.0, 1.0);
        EXPECT_EQ(basisFunction(c.knots, k, c.order, before), 0.0)
            << "k=" << k << " t=" << before << " knots=" << text(c.knots);
        EXPECT_EQ(basisFunction(c.knots, k, c.order, after), 0.0)
            << "k=" << k << " t=" << after << " knots=" << text(c.knots);
      }
    }
  }
}

// --- Derivatives -----------------------------------------------------------------------------

TEST(BasisFunctionDerivatives, RowZeroIsTheBasis) {
  std::mt19937 rng(testing::kSeed + 6);
  for (const RandomKnotCase& c : randomKnotCases(300)) {
    for (double t : testing::testParameters(rng, c.knots, c.order, 10)) {
      const int span = findSpan(c.knots, c.order, t);
      double values[kMaxOrder];
      double ders[3 * kMaxOrder];
      basisFunctions(c.knots, span, c.order, t, values);
      basisFunctionDerivatives(c.knots, span, c.order, t, 2, ders);
      for (int i = 0; i < c.order; ++i)
        EXPECT_NEAR(ders[i], values[i], 1e-15)
            << "i=" << i << " t=" << t << " knots=" << text(c.knots);
    }
  }
}

// First and second derivatives against fourth-order central differences of the basis inside
// each span, and their sums (derivatives of the partition of unity) vanish.
TEST(BasisFunctionDerivatives, MatchCentralDifferences) {
  std::mt19937 rng(testing::kSeed + 7);
  for (const RandomKnotCase& c : randomKnotCases(600)) {
    for (int span : testing::nonEmptySpans(c.knots, c.order)) {
      const double width = c.knots[span + 1] - c.knots[span];
      for (int j = 0; j < 4; ++j) {
        const double t = testing::randomInSpan(rng, c.knots, span, 0.05);
        const double h = 1e-3 * width;
        double ders[3 * kMaxOrder];
        basisFunctionDerivatives(c.knots, span, c.order, t, 2, ders);
        double sum1 = 0.0;
        double sum2 = 0.0;
        for (int i = 0; i < c.order; ++i) {
          const int k = span - c.order + 1 + i;
          auto n = [&](double x) { return basisFunction(c.knots, k, c.order, x); };
          const double d1 = testing::centralFirst(n, t, h);
          const double d2 = testing::centralSecond(n, t, h);
          EXPECT_NEAR(ders[kMaxOrder + i], d1, 1e-7 * (1.0 + std::abs(d1)))
              << "k=" << k << " t=" << t << " order=" << c.order << " knots=" << text(c.knots);
          EXPECT_NEAR(ders[2 * kMaxOrder + i], d2, 1e-5 * (1.0 + std::abs(d2)))
              << "k=" << k << " t=" << t << " order=" << c.order << " knots=" << text(c.knots);
          EXPECT_NEAR(basisFunctionDerivative(c.knots, k, c.order, t), ders[kMaxOrder + i],
                      1e-12 * (1.0 + std::abs(d1)))
              << "k=" << k << " t=" << t << " knots=" << text(c.knots);
          sum1 += ders[kMaxOrder + i];
          sum2 += ders[2 * kMaxOrder + i];
        }
        EXPECT_NEAR(sum1, 0.0, 1e-11) << "t=" << t << " knots=" << text(c.knots);
        EXPECT_NEAR(sum2, 0.0, 1e-10) << "t=" << t << " knots=" << text(c.knots);
      }
    }
  }
}

// At knots (and the domain ends) the derivative takes the same one-sided limit as the value:
// the one from the span findSpan picks.
TEST(BasisFunctionDerivative, AtKnotsEqualsTheSpanKernel) {
  std::mt19937 rng(testing::kSeed + 8);
  for (const RandomKnotCase& c : randomKnotCases(300)) {
    for (double t : testing::testParameters(rng, c.knots, c.order, 5)) {
      const int span = findSpan(c.knots, c.order, t);
      double ders[2 * kMaxOrder];
      basisFunctionDerivatives(c.knots, span, c.order, t, 1, ders);
      for (int i = 0; i < c.order; ++i) {
        const int k = span - c.order + 1 + i;
        EXPECT_NEAR(basisFunctionDerivative(c.knots, k, c.order, t), ders[kMaxOrder + i],
                    1e-11 * (1.0 + std::abs(ders[kMaxOrder + i])))
            << "k=" << k << " t=" << t << " order=" << c.order << " knots=" << text(c.knots);
      }
    }
  }
}

// Derivatives of order >= m vanish (also asked for beyond the degree).
TEST(BasisFunctionDerivatives, DerivativesOfOrderMAndAboveAreZero) {
  const KnotVector knots{0, 0, 0, 0.5, 1.5, 2, 2, 2};  // m = 3, L = 4
  double ders[6 * kMaxOrder];
  for (double& d : ders) d = 99.0;
  basisFunctionDerivatives(knots, 3, 3, 0.7, 5, ders);
  for (int d = 3; d <= 5; ++d)
    for (int i = 0; i < 3; ++i) EXPECT_EQ(ders[d * kMaxOrder + i], 0.0) << "d=" << d << " i=" << i;
  // The second derivative of a quadratic is constant in the span and non-zero.
  double other[3 * kMaxOrder];
  basisFunctionDerivatives(knots, 3, 3, 1.2, 2, other);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(other[2 * kMaxOrder + i], ders[2 * kMaxOrder + i], 1e-13) << "i=" << i;
    EXPECT_NE(ders[2 * kMaxOrder + i], 0.0) << "i=" << i;
  }
  // Order 1: constant pieces, every derivative zero.
  const KnotVector steps{0, 1, 2, 3};
  double stepDers[3 * kMaxOrder];
  basisFunctionDerivatives(steps, 1, 1, 1.5, 2, stepDers);
  EXPECT_EQ(stepDers[0], 1.0);
  EXPECT_EQ(stepDers[kMaxOrder], 0.0);
  EXPECT_EQ(stepDers[2 * kMaxOrder], 0.0);
  EXPECT_EQ(basisFunctionDerivative(steps, 1, 1, 1.5), 0.0);
}

// The closed-form derivative of the clamped cubic end: N_{0,4}(t) = (1-t)^3 on standard knots
// of 4 points, so N' = -3 (1-t)^2 and N'' = 6 (1-t).
TEST(BasisFunctionDerivatives, BezierCubicClosedForm) {
  const KnotVector knots = standardKnots(4, 4);
  for (int j = 0; j <= 100; ++j) {
    const double t = j / 100.0;
    const int span = findSpan(knots, 4, t);
    ASSERT_EQ(span, 3) << "t=" << t;
    double ders[3 * kMaxOrder];
    basisFunctionDerivatives(knots, span, 4, t, 2, ders);
    const double s = 1.0 - t;
    const double expected[4][3] = {{s * s * s, -3 * s * s, 6 * s},
                                   {3 * s * s * t, 3 * s * s - 6 * s * t, -12 * s + 6 * t},
                                   {3 * s * t * t, 6 * s * t - 3 * t * t, 6 * s - 12 * t},
                                   {t * t * t, 3 * t * t, 6 * t}};
    for (int i = 0; i < 4; ++i)
      for (int d = 0; d < 3; ++d)
        EXPECT_NEAR(ders[d * kMaxOrder + i], expected[i][d], 1e-13)
            << "i=" << i << " d=" << d << " t=" << t;
  }
}

// --- Span search ------------------------------------------------------------------------------

TEST(FindSpan, SeedKnotVector) {
  const KnotVector knots = standardKnots(8, 4);  // 0,0,0,0,1,2,3,4,5,5,5,5
  EXPECT_EQ(findSpan(knots, 4, 0.0), 3);         // left end: first non-empty span
  EXPECT_EQ(findSpan(knots, 4, 0.5), 3);
  EXPECT_EQ(findSpan(knots, 4, 1.0), 3);  // t_3 < 1 <= t_4
  EXPECT_EQ(findSpan(knots, 4, std::nextafter(1.0, 2.0)), 4);
  EXPECT_EQ(findSpan(knots, 4, 2.0), 4);
  EXPECT_EQ(findSpan(knots, 4, 4.0), 6);
  EXPECT_EQ(findSpan(knots, 4, 4.5), 7);
  EXPECT_EQ(findSpan(knots, 4, 5.0), 7);   // right end: the last span
  EXPECT_EQ(findSpan(knots, 4, -1.0), 3);  // left of the domain
  EXPECT_EQ(findSpan(knots, 4, 7.0), 7);   // right of the domain
}

TEST(FindSpan, RepeatedKnotsAtTheLeftEndOfTheDomain) {
  // m = 3, L = 5, domain [t_2, t_6] = [1, 3]: t_2 = t_3 = t_4 = 1, so the first non-empty
  // span of the domain is 4.
  const KnotVector knots{0, 0.5, 1, 1, 1, 2, 3, 4, 4};
  EXPECT_EQ(findSpan(knots, 3, 1.0), 4);
  EXPECT_EQ(findSpan(knots, 3, 0.7), 4);
  EXPECT_EQ(findSpan(knots, 3, 1.5), 4);
  EXPECT_EQ(findSpan(knots, 3, 2.0), 4);
  EXPECT_EQ(findSpan(knots, 3, 2.5), 5);
}

TEST(FindSpan, EqualsLinearScanIncludingKnotsAndRepeatedKnots) {
  std::mt19937 rng(testing::kSeed + 9);
  for (const RandomKnotCase& c : randomKnotCases(1000)) {
    std::vector<double> ts = testing::testParameters(rng, c.knots, c.order, 20);
    const ParamRange domain = bsplineDomain(c.knots, c.order);
    ts.push_back(domain.begin - 0.5);
    ts.push_back(domain.end + 0.5);
    for (double t : ts) {
      const int span = findSpan(c.knots, c.order, t);
      const double clamped = std::clamp(t, domain.begin, domain.end);
      EXPECT_EQ(span, testing::spanByScan(c.knots, c.order, clamped))
          << "t=" << t << " order=" << c.order << " knots=" << text(c.knots);
      // A span of the domain, and non-empty.
      EXPECT_GE(span, c.order - 1) << "t=" << t << " knots=" << text(c.knots);
      EXPECT_LE(span, c.pointCount - 1) << "t=" << t << " knots=" << text(c.knots);
      EXPECT_LT(c.knots[span], c.knots[span + 1]) << "t=" << t << " knots=" << text(c.knots);
    }
  }
}

TEST(FindSpanNear, AgreesWithFindSpanForSequentialParameters) {
  std::mt19937 rng(testing::kSeed + 10);
  for (const RandomKnotCase& c : randomKnotCases(1000)) {
    // Increasing parameters, as a path samples them, with every knot among them.
    const std::vector<double> ts = testing::testParameters(rng, c.knots, c.order, 50);
    int hint = -1;
    for (double t : ts) {
      hint = findSpanNear(c.knots, c.order, t, hint);
      EXPECT_EQ(hint, findSpan(c.knots, c.order, t))
          << "t=" << t << " order=" << c.order << " knots=" << text(c.knots);
    }
    // And decreasing.
    for (auto it = ts.rbegin(); it != ts.rend(); ++it) {
      hint = findSpanNear(c.knots, c.order, *it, hint);
      EXPECT_EQ(hint, findSpan(c.knots, c.order, *it))
          << "t=" << *it << " order=" << c.order << " knots=" << text(c.knots);
    }
  }
}

TEST(FindSpanNear, AgreesWithFindSpanForRandomParametersAndHints) {
  std::mt19937 rng(testing::kSeed + 11);
  for (const RandomKnotCase& c : randomKnotCases(1000)) {
    std::vector<double> ts = testing::testParameters(rng, c.knots, c.order, 20);
    std::shuffle(ts.begin(), ts.end(), rng);
    const int L = c.pointCount - 1;
    for (double t : ts) {
      // Any hint, valid or not: out of range below and above, every span, empty spans too.
      for (int hint = -2; hint <= L + 2; ++hint)
        EXPECT_EQ(findSpanNear(c.knots, c.order, t, hint), findSpan(c.knots, c.order, t))
            << "t=" << t << " hint=" << hint << " order=" << c.order << " knots=" << text(c.knots);
    }
  }
}

// --- Conventions at knots ----------------------------------------------------------------------

// At the left end of the domain the basis is the right limit, at the right end the left limit.
TEST(BasisConventions, DomainEndsTakeTheLimitFromInside) {
  std::mt19937 rng(testing::kSeed + 12);
  for (const RandomKnotCase& c : randomKnotCases(600)) {
    const ParamRange domain = bsplineDomain(c.knots, c.order);
    const double inside = 1e-12 * domain.length();
    for (int k = 0; k < c.pointCount; ++k) {
      const double atBegin = basisFunction(c.knots, k, c.order, domain.begin);
      EXPECT_NEAR(atBegin, naiveBasisRightLimit(c.knots, k, c.order, domain.begin), 1e-14)
          << "k=" << k << " knots=" << text(c.knots);
      EXPECT_NEAR(atBegin, basisFunction(c.knots, k, c.order, domain.begin + inside), 1e-9)
          << "k=" << k << " order=" << c.order << " knots=" << text(c.knots);
      const double atEnd = basisFunction(c.knots, k, c.order, domain.end);
      EXPECT_NEAR(atEnd, naiveBasis(c.knots, k, c.order, domain.end), 1e-14)
          << "k=" << k << " knots=" << text(c.knots);
      EXPECT_NEAR(atEnd, basisFunction(c.knots, k, c.order, domain.end - inside), 1e-9)
          << "k=" << k << " order=" << c.order << " knots=" << text(c.knots);
    }
  }
}

// With the standard knot vector N_{0,m}(t_{m-1}) = 1 and N_{L,m}(t_{L+1}) = 1: the first and
// last points are interpolated.
TEST(BasisConventions, StandardKnotsGiveOneAtTheEnds) {
  for (int order = 1; order <= 7; ++order)
    for (int pointCount = order; pointCount <= order + 4; ++pointCount) {
      const KnotVector knots = standardKnots(pointCount, order);
      const ParamRange domain = bsplineDomain(knots, order);
      for (int k = 0; k < pointCount; ++k) {
        EXPECT_EQ(basisFunction(knots, k, order, domain.begin), k == 0 ? 1.0 : 0.0)
            << "k=" << k << " order=" << order << " pointCount=" << pointCount;
        EXPECT_EQ(basisFunction(knots, k, order, domain.end), k == pointCount - 1 ? 1.0 : 0.0)
            << "k=" << k << " order=" << order << " pointCount=" << pointCount;
      }
    }
}

// At an interior knot of multiplicity m the basis jumps; there it takes the left limit
// (the seed's half-open spans t_k < t <= t_{k+1}).
TEST(BasisConventions, InteriorKnotOfMultiplicityMTakesTheLeftLimit) {
  // m = 2, L = 3: knot 1 has multiplicity 2, so the piecewise-linear basis jumps there.
  const KnotVector knots{0, 0, 1, 1, 2, 2};
  EXPECT_EQ(findSpan(knots, 2, 1.0), 1);
  EXPECT_EQ(basisFunction(knots, 1, 2, 1.0), 1.0);
  EXPECT_EQ(basisFunction(knots, 2, 2, 1.0), 0.0);
  const double after = std::nextafter(1.0, 2.0);
  EXPECT_EQ(findSpan(knots, 2, after), 3);
  EXPECT_NEAR(basisFunction(knots, 1, 2, after), 0.0, 1e-15);
  EXPECT_NEAR(basisFunction(knots, 2, 2, after), 1.0, 1e-15);

  // m = 3 with multiplicity 3 at 1.5: N_{2,3} -> 1 from the left, N_{3,3} -> 1 from the right.
  const KnotVector quadratic{0, 0, 0, 1.5, 1.5, 1.5, 3, 3, 3};
  double values[kMaxOrder];
  const int span = findSpan(quadratic, 3, 1.5);
  EXPECT_EQ(span, 2);
  basisFunctions(quadratic, span, 3, 1.5, values);
  EXPECT_EQ(values[0], 0.0);
  EXPECT_EQ(values[1], 0.0);
  EXPECT_EQ(values[2], 1.0);
  EXPECT_EQ(basisFunction(quadratic, 2, 3, 1.5), 1.0);
  EXPECT_EQ(basisFunction(quadratic, 3, 3, 1.5), 0.0);
}

// At a simple knot the basis (order >= 2) is continuous: the left-limit convention is
// invisible there.
TEST(BasisConventions, ContinuousAtSimpleKnots) {
  const KnotVector knots{0, 0, 0, 0, 0.5, 1.75, 2, 3, 3, 3, 3};  // m = 4, simple interior knots
  for (double knot : {0.5, 1.75, 2.0}) {
    for (int k = 0; k < 7; ++k) {
      const double left = basisFunction(knots, k, 4, knot - 1e-10);
      const double right = basisFunction(knots, k, 4, knot + 1e-10);
      const double at = basisFunction(knots, k, 4, knot);
      EXPECT_NEAR(at, left, 1e-9) << "k=" << k << " knot=" << knot;
      EXPECT_NEAR(at, right, 1e-9) << "k=" << k << " knot=" << knot;
    }
  }
}

}  // namespace
}  // namespace flypath::spline
