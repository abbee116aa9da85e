#include "spline/knots.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "spline/number_text.h"
#include "spline_test_support.h"

namespace flypath::spline {
namespace {

using testing::text;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// The seed's example: 8 points, m = 4.
TEST(StandardKnots, SeedExample) {
  EXPECT_EQ(standardKnots(8, 4), (KnotVector{0, 0, 0, 0, 1, 2, 3, 4, 5, 5, 5, 5}));
}

// The seed's definition, for every order and point count up to 12: L+m+1 knots, the first m
// zero, then 1 ... L-m+1, the last m equal to L-m+2.
TEST(StandardKnots, FollowsTheSeedDefinition) {
  for (int order = 1; order <= 8; ++order) {
    for (int pointCount = order; pointCount <= 12; ++pointCount) {
      const int L = pointCount - 1;
      const int m = order;
      const KnotVector knots = standardKnots(pointCount, order);
      ASSERT_EQ(knots.size(), static_cast<size_t>(L + m + 1))
          << "order=" << order << " pointCount=" << pointCount;
      for (int k = 0; k <= L + m; ++k) {
        const double expected = k < m ? 0.0 : (k <= L ? k - m + 1.0 : L - m + 2.0);
        EXPECT_EQ(knots[k], expected)
            << "k=" << k << " order=" << order << " pointCount=" << pointCount;
      }
      EXPECT_FALSE(knotVectorProblem(knots, pointCount, order))
          << "order=" << order << " pointCount=" << pointCount;
      const ParamRange domain = bsplineDomain(knots, order);
      EXPECT_EQ(domain.begin, 0.0);
      EXPECT_EQ(domain.end, L - m + 2.0);
    }
  }
}

// With m = L+1 the standard knot vector is the Bezier one: m zeros and m ones.
TEST(StandardKnots, BezierCaseIsZerosThenOnes) {
  EXPECT_EQ(standardKnots(4, 4), (KnotVector{0, 0, 0, 0, 1, 1, 1, 1}));
  EXPECT_EQ(standardKnots(1, 1), (KnotVector{0, 1}));
}

TEST(UniformKnots, AreTheIntegersWithDomainMMinus1ToLPlus1) {
  for (int order = 1; order <= 6; ++order) {
    for (int pointCount = order; pointCount <= 9; ++pointCount) {
      const KnotVector knots = uniformKnots(pointCount, order);
      ASSERT_EQ(knots.size(), static_cast<size_t>(pointCount + order));
      for (size_t k = 0; k < knots.size(); ++k) EXPECT_EQ(knots[k], static_cast<double>(k));
      EXPECT_FALSE(knotVectorProblem(knots, pointCount, order));
      const ParamRange domain = bsplineDomain(knots, order);
      EXPECT_EQ(domain.begin, order - 1.0) << "order=" << order << " pointCount=" << pointCount;
      EXPECT_EQ(domain.end, static_cast<double>(pointCount))
          << "order=" << order << " pointCount=" << pointCount;
    }
  }
}

TEST(BsplineDomain, IsTmMinus1ToTLPlus1) {
  // m = 3, L = 4: domain [t_2, t_5].
  const KnotVector knots{-1, 0, 0.5, 0.75, 2, 3, 3.5, 4};
  const ParamRange domain = bsplineDomain(knots, 3);
  EXPECT_EQ(domain.begin, 0.5);
  EXPECT_EQ(domain.end, 3.0);
  EXPECT_EQ(domain.length(), 2.5);
}

TEST(DomainBreakpoints, AreTheDistinctKnotsInTheDomain) {
  // m = 3, L = 7: domain [t_2, t_8] = [0, 4]; repeated knots appear once, knots outside the
  // domain not at all.
  const KnotVector knots{-2, -1, 0, 1, 1, 2.5, 2.5, 2.5, 4, 5, 6};
  EXPECT_EQ(domainBreakpoints(knots, 3), (std::vector<double>{0, 1, 2.5, 4}));
  EXPECT_EQ(domainBreakpoints(standardKnots(8, 4), 4), (std::vector<double>{0, 1, 2, 3, 4, 5}));
  EXPECT_EQ(domainBreakpoints(standardKnots(4, 4), 4), (std::vector<double>{0, 1}));
  // Repeated knots at the left end of the domain.
  const KnotVector repeatedStart{0, 1, 1, 1, 2, 3, 3, 3};
  EXPECT_EQ(domainBreakpoints(repeatedStart, 3), (std::vector<double>{1, 2, 3}));
}

TEST(DomainBreakpoints, RandomKnotVectorsGiveIncreasingKnotsSpanningTheDomain) {
  std::mt19937 rng(testing::kSeed);
  for (int trial = 0; trial < 500; ++trial) {
    const int order = testing::uniformInt(rng, 1, 6);
    const int pointCount = order + testing::uniformInt(rng, 0, 6);
    const KnotVector knots =
        testing::randomKnots(rng, pointCount, order, {trial % 2 == 0, order, 0.4});
    const std::vector<double> breaks = domainBreakpoints(knots, order);
    const ParamRange domain = bsplineDomain(knots, order);
    ASSERT_GE(breaks.size(), 2u) << "knots=" << text(knots) << " order=" << order;
    EXPECT_EQ(breaks.front(), domain.begin) << "knots=" << text(knots);
    EXPECT_EQ(breaks.back(), domain.end) << "knots=" << text(knots);
    for (size_t j = 1; j < breaks.size(); ++j)
      EXPECT_LT(breaks[j - 1], breaks[j]) << "knots=" << text(knots);
    // Every knot in the domain is a breakpoint.
    for (double knot : knots) {
      if (knot < domain.begin || knot > domain.end) continue;
      EXPECT_TRUE(std::find(breaks.begin(), breaks.end(), knot) != breaks.end())
          << "knot " << knot << " missing; knots=" << text(knots);
    }
  }
}

// --- Validation messages -----------------------------------------------------------------

TEST(OrderProblem, AcceptsValidOrders) {
  EXPECT_FALSE(orderProblem(1, 1));
  EXPECT_FALSE(orderProblem(4, 4));
  EXPECT_FALSE(orderProblem(100, kMaxOrder));
}

TEST(OrderProblem, RejectsOrderZero) {
  EXPECT_EQ(orderProblem(4, 0).value_or(""), "order m must be between 1 and 24, got 0");
}

TEST(OrderProblem, RejectsNegativeOrder) {
  EXPECT_EQ(orderProblem(4, -3).value_or(""), "order m must be between 1 and 24, got -3");
}

TEST(OrderProblem, RejectsOrderAboveMaximum) {
  EXPECT_EQ(orderProblem(40, 25).value_or(""), "order m must be between 1 and 24, got 25");
}

TEST(OrderProblem, RejectsNoControlPoints) {
  EXPECT_EQ(orderProblem(0, 1).value_or(""), "a B-spline needs at least one control point");
  EXPECT_EQ(orderProblem(-2, 3).value_or(""), "a B-spline needs at least one control point");
}

TEST(OrderProblem, RejectsOrderAbovePointCount) {
  EXPECT_EQ(orderProblem(3, 4).value_or(""), "order 4 needs at least 4 control points, got 3");
}

TEST(OrderProblem, ChecksTheOrderBeforeThePointCount) {
  EXPECT_EQ(orderProblem(0, 0).value_or(""), "order m must be between 1 and 24, got 0");
}

TEST(KnotVectorProblem, AcceptsValidKnotVectors) {
  EXPECT_FALSE(knotVectorProblem(standardKnots(8, 4), 8, 4));
  EXPECT_FALSE(knotVectorProblem(uniformKnots(5, 3), 5, 3));
  // Interior multiplicity m (a discontinuous curve) is allowed.
  EXPECT_FALSE(knotVectorProblem(KnotVector{0, 0, 0, 1, 1, 1, 2, 2, 2}, 6, 3));
  // Order 1, one point.
  EXPECT_FALSE(knotVectorProblem(KnotVector{0, 1}, 1, 1));
}

TEST(KnotVectorProblem, ReportsOrderProblemsFirst) {
  EXPECT_EQ(knotVectorProblem(KnotVector{0, 1}, 1, 0).value_or(""),
            "order m must be between 1 and 24, got 0");
  EXPECT_EQ(knotVectorProblem(KnotVector{0, 0, 0, 1, 1}, 2, 3).value_or(""),
            "order 3 needs at least 3 control points, got 2");
}

TEST(KnotVectorProblem, RejectsWrongKnotCount) {
  EXPECT_EQ(knotVectorProblem(KnotVector{0, 0, 0, 1, 2, 2, 2}, 5, 3).value_or(""),
            "order 3 with 5 control points needs L+m+1 = 8 knots, got 7");
  EXPECT_EQ(knotVectorProblem(KnotVector{0, 0, 0, 0, 1, 1, 1, 1, 1}, 4, 4).value_or(""),
            "order 4 with 4 control points needs L+m+1 = 8 knots, got 9");
}

TEST(KnotVectorProblem, RejectsNaNKnot) {
  EXPECT_EQ(knotVectorProblem(KnotVector{0, 0, kNaN, 1, 2, 2}, 4, 2).value_or(""),
            "knot 2 is nan; knots must be finite numbers");
}

TEST(KnotVectorProblem, RejectsInfiniteKnots) {
  EXPECT_EQ(knotVectorProblem(KnotVector{0, 0, 1, 2, 2, kInf}, 4, 2).value_or(""),
            "knot 5 is inf; knots must be finite numbers");
  EXPECT_EQ(knotVectorProblem(KnotVector{-kInf, 0, 1, 2, 2, 2}, 4, 2).value_or(""),
            "knot 0 is -inf; knots must be finite numbers");
}

TEST(KnotVectorProblem, RejectsDecreasingKnots) {
  EXPECT_EQ(knotVectorProblem(KnotVector{0, 0, 1, 0.5, 2, 2}, 4, 2).value_or(""),
            "knots must be non-decreasing, but knot 3 (0.5) is less than knot 2 (1)");
}

TEST(KnotVectorProblem, PrintsKnotValuesInShortestRoundTripForm) {
  EXPECT_EQ(knotVectorProblem(KnotVector{0, 0, 0.30000000000000004, 0.1, 2, 2}, 4, 2).value_or(""),
            "knots must be non-decreasing, but knot 3 (0.1) is less than knot 2 "
            "(0.30000000000000004)");
}

TEST(KnotVectorProblem, RejectsMultiplicityAboveOrder) {
  EXPECT_EQ(knotVectorProblem(KnotVector{0, 0, 0, 1, 1, 1, 1, 2, 2, 2}, 7, 3).value_or(""),
            "knot value 1 appears 4 times (from knot 3); no knot may repeat more than m = 3 times");
  EXPECT_EQ(knotVectorProblem(KnotVector{0, 0, 0, 0, 1, 2, 3, 3, 3}, 6, 3).value_or(""),
            "knot value 0 appears 4 times (from knot 0); no knot may repeat more than m = 3 times");
  EXPECT_EQ(knotVectorProblem(KnotVector{-0.25, -0.25, 1}, 2, 1).value_or(""),
            "knot value -0.25 appears 2 times (from knot 0); no knot may repeat more than m = 1 "
            "times");
}

TEST(KnotVectorProblem, RejectsEmptyDomain) {
  // m = 2, L = 1: domain [t_1, t_2] = [1, 1].
  EXPECT_EQ(knotVectorProblem(KnotVector{0, 1, 1, 2}, 2, 2).value_or(""),
            "the domain [t_1, t_2] = [1, 1] is empty; t_(m-1) must be less than t_(L+1)");
}

// The checks run in the documented order: the first failing one is reported.
TEST(KnotVectorProblem, ReportsTheFirstProblemInDocumentedOrder) {
  // Non-finite before decreasing.
  EXPECT_EQ(knotVectorProblem(KnotVector{3, 2, 1, kNaN}, 2, 2).value_or(""),
            "knot 3 is nan; knots must be finite numbers");
  // Decreasing before multiplicity.
  EXPECT_EQ(knotVectorProblem(KnotVector{1, 1, 1, 1, 0, 2}, 3, 3).value_or(""),
            "knots must be non-decreasing, but knot 4 (0) is less than knot 3 (1)");
  // Multiplicity before empty domain.
  EXPECT_EQ(knotVectorProblem(KnotVector{1, 1, 1, 1}, 2, 2).value_or(""),
            "knot value 1 appears 4 times (from knot 0); no knot may repeat more than m = 2 times");
}

TEST(NumberText, UsesShortestRoundTripForm) {
  EXPECT_EQ(numberText(0.1), "0.1");
  EXPECT_EQ(numberText(1.0), "1");
  EXPECT_EQ(numberText(-2.5), "-2.5");
  EXPECT_EQ(numberText(1e-300), "1e-300");
  EXPECT_EQ(numberText(1.0 / 3.0), "0.3333333333333333");
  EXPECT_EQ(std::stod(numberText(1.0 / 3.0)), 1.0 / 3.0);
  EXPECT_EQ(numberText(kInf), "inf");
}

}  // namespace
}  // namespace flypath::spline
