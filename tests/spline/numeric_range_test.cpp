#include "spline/numeric_range.h"

#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "spline/bspline_curve.h"
#include "spline/knots.h"
#include "spline/nurbs_surface.h"

namespace flypath::spline {
namespace {

TEST(NumericRange, LimitsKeepThirdDerivativesAndCurvatureFinite) {
  // The worst valid curve: extent 2*kMaxCoordinate, order kMaxOrder, spans kMinKnotSpan.
  // |d^k p/dt^k| <= extent * (m-1)^k / span^k; curvature needs |p'| |p''| and |p'|^3.
  const double extent = 2 * kMaxCoordinate;
  const double m = kMaxOrder - 1;
  const double d1 = extent * m / kMinKnotSpan;
  const double d2 = extent * m * m / (kMinKnotSpan * kMinKnotSpan);
  const double d3 = extent * m * m * m / std::pow(kMinKnotSpan, 3);
  EXPECT_TRUE(std::isfinite(d1 * d2)) << d1 << " " << d2;
  EXPECT_TRUE(std::isfinite(d1 * d1 * d1)) << d1;
  EXPECT_TRUE(std::isfinite(d3)) << d3;
  // Weighted points stay finite.
  EXPECT_TRUE(std::isfinite(kMaxCoordinate * kMaxWeight * 100));
}

TEST(NumericRange, CoordinatesAndSpread) {
  EXPECT_FALSE(coordinateRangeProblem(std::vector<glm::dvec3>{{0, 0, 0}, {1e50, -1e50, 3}}));
  EXPECT_EQ(coordinateRangeProblem(std::vector<glm::dvec3>{{0, 0, 0}, {0, 0, -2e50}}),
            "control point 1 is [0, 0, -2e+50]: coordinates beyond ±1e+50 overflow double "
            "precision in lengths and derivatives; scale the scene down");
  // Coincident points are not a precision problem (samplePath reports a zero length).
  EXPECT_FALSE(coordinateRangeProblem(std::vector<glm::dvec3>{{5e15, 0, 0}, {5e15, 0, 0}}));
  // A million units from the origin with millimetre steps is fine; 1e16 with 1 is not.
  EXPECT_FALSE(coordinateRangeProblem(std::vector<glm::dvec3>{{1e6, 0, 0}, {1e6 + 1e-3, 0, 0}}));
  EXPECT_TRUE(coordinateRangeProblem(std::vector<glm::dvec3>{{1e16, 0, 0}, {1e16 + 2, 0, 0}}));
}

TEST(NumericRange, KnotVectorProblemReportsSpansAndMagnitudes) {
  EXPECT_FALSE(knotVectorProblem(std::vector<double>{0, 0, 1e-29, 1e-29}, 2, 2));
  EXPECT_EQ(knotVectorProblem(std::vector<double>{0, 0, 1e-31, 1e-31}, 2, 2),
            "knot span 1 (knots 1 to 2, 0 to 1e-31) is 1e-31 long: derivatives grow as "
            "1/span^k and overflow below 1e-30; rescale the knots (the curve's shape does not "
            "depend on their scale) or make the knots equal");
  EXPECT_EQ(knotVectorProblem(std::vector<double>{-1e51, -1e51, 0, 0}, 2, 2),
            "knot 0 is -1e+51: knots beyond ±1e+50 overflow double precision in the spans; "
            "rescale the knots (the curve's shape does not depend on their scale)");
  // Subnormal spans: the seed's 1e-308.
  EXPECT_TRUE(knotVectorProblem(std::vector<double>{0, 0, 4.9e-324, 1, 1}, 3, 2));
}

TEST(NumericRange, Weights) {
  EXPECT_FALSE(weightRangeProblem(std::vector<double>{1e-7, 1, 1e7}));
  EXPECT_EQ(weightRangeProblem(std::vector<double>{1, 1e-31}),
            "weight 1 is 1e-31: weights must lie within 1e-30 ... 1e+30 (the weighted points "
            "would overflow or vanish); only their ratios matter, so scale them all");
  EXPECT_TRUE(weightRangeProblem(std::vector<double>{1e-8, 1e8}));
  const NurbsCurve curve{2, {0, 0, 1, 1}, {{0, 0, 0}, {1, 0, 0}}, {1, 1e20}};
  EXPECT_EQ(curveProblem(curve),
            "the weights range from 1 to 1e+20: more than 1e+15 apart, the smaller ones lose "
            "all their digits in the weighted sums");
}

TEST(NumericRange, SurfacesUseTheSameChecks) {
  NurbsSurface surface;
  surface.orderU = surface.orderV = 2;
  surface.countU = surface.countV = 2;
  surface.knotsU = surface.knotsV = {0, 0, 1, 1};
  surface.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1e300, 1, 0}};
  EXPECT_EQ(surfaceProblem(surface),
            "control point 3 is [1e+300, 1, 0]: coordinates beyond ±1e+50 overflow double "
            "precision in lengths and derivatives; scale the scene down");
}

}  // namespace
}  // namespace flypath::spline
