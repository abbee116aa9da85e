// path::PathCurve: the one interface over Bezier, B-spline and NURBS curves. Checked against
// the definitions (Bernstein sums, the recursive Cox-de Boor basis), closed-form derivatives,
// finite differences and independent polyline lengths.

#include "path/path_curve.h"

#include <cmath>
#include <numbers>
#include <random>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "path_test_support.h"

namespace flypath::path {
namespace {

using testing::polylineLength;
using testing::referencePoint;
using testing::text;

TEST(PathCurve, BezierDomainOrderKnotsAndWeights) {
  const PathCurve curve = testing::bezierArcCurve();
  EXPECT_EQ(curve.type(), CurveType::Bezier);
  EXPECT_STREQ(curveTypeName(curve.type()), "bezier");
  EXPECT_EQ(curve.domain().begin, 0.0);
  EXPECT_EQ(curve.domain().end, 1.0);
  EXPECT_EQ(curve.order(), 4);  // L+1 points
  EXPECT_TRUE(curve.knots().empty());
  EXPECT_EQ(curve.weights(), std::vector<double>(4, 1.0));
  EXPECT_EQ(curve.breakpoints(), (std::vector<double>{0.0, 1.0}));
  EXPECT_EQ(curve.controlPoints().size(), 4u);
}

TEST(PathCurve, BSplineDomainIsTmMinus1ToTLPlus1) {
  // 7 points, order 4: knots 0,0,0,0,1,2,3,4,4,4,4 (the seed's standard vector).
  const PathCurve curve = testing::flythroughCurve();
  EXPECT_EQ(curve.type(), CurveType::BSpline);
  EXPECT_STREQ(curveTypeName(curve.type()), "bspline");
  EXPECT_EQ(curve.order(), 4);
  EXPECT_EQ(curve.knots(), (std::vector<double>{0, 0, 0, 0, 1, 2, 3, 4, 4, 4, 4}));
  EXPECT_EQ(curve.domain().begin, 0.0);
  EXPECT_EQ(curve.domain().end, 4.0);
  EXPECT_EQ(curve.breakpoints(), (std::vector<double>{0, 1, 2, 3, 4}));
  EXPECT_EQ(curve.weights(), std::vector<double>(7, 1.0));
  // Uniform knots t_k = k: domain [m-1, L+1] = [3, 7].
  const PathCurve uniform(spline::BSplineCurve{4, spline::uniformKnots(7, 4),
                                               testing::flythroughCurve().controlPoints()});
  EXPECT_EQ(uniform.domain().begin, 3.0);
  EXPECT_EQ(uniform.domain().end, 7.0);
}

TEST(PathCurve, NurbsKeepsItsWeights) {
  const PathCurve curve = testing::orbitCurve();
  EXPECT_EQ(curve.type(), CurveType::Nurbs);
  EXPECT_STREQ(curveTypeName(curve.type()), "nurbs");
  EXPECT_EQ(curve.order(), 3);
  ASSERT_EQ(curve.weights().size(), 9u);
  EXPECT_EQ(curve.weights()[1], std::sqrt(0.5));
  EXPECT_EQ(curve.domain().end, 4.0);
}

TEST(PathCurve, EvaluatesLikeTheDefinitions) {
  std::mt19937 rng(testing::kSeed);
  std::vector<PathCurve> curves{testing::bezierArcCurve(), testing::flythroughCurve(),
                                testing::verticalLoopCurve(), testing::orbitCurve()};
  for (int j = 0; j < 20; ++j) curves.push_back(testing::randomOpenBSpline(rng));
  for (const PathCurve& curve : curves) {
    const spline::ParamRange domain = curve.domain();
    for (int j = 0; j <= 100; ++j) {
      const double t = domain.begin + domain.length() * j / 100;
      const glm::dvec3 expected = referencePoint(curve, t);
      const spline::CurveDerivatives d = curve.evaluate(t, 2);
      EXPECT_LT(glm::length(d.position - expected), 1e-12 * (1 + glm::length(expected)))
          << text(curve) << " t=" << t;
      // Derivatives against central differences of the reference, inside the pieces only
      // (at a knot the derivatives of a low-order curve may jump).
      const double h = 1e-4 * domain.length();
      if (t - h < domain.begin || t + h > domain.end) continue;
      bool nearKnot = false;
      for (double b : curve.breakpoints()) nearKnot = nearKnot || std::abs(b - t) < 2 * h;
      if (nearKnot) continue;
      const glm::dvec3 ahead = referencePoint(curve, t + h);
      const glm::dvec3 behind = referencePoint(curve, t - h);
      const glm::dvec3 first = (ahead - behind) / (2 * h);
      const double scale = 1 + glm::length(d.first);
      EXPECT_LT(glm::length(d.first - first), 1e-5 * scale) << text(curve) << " t=" << t;
      const glm::dvec3 second = (ahead - 2.0 * expected + behind) / (h * h);
      EXPECT_LT(glm::length(d.second - second), 1e-3 * (1 + glm::length(d.second)))
          << text(curve) << " t=" << t;
    }
  }
}

TEST(PathCurve, EvaluationClampsToTheDomain) {
  for (const PathCurve& curve : {testing::bezierArcCurve(), testing::flythroughCurve()}) {
    const spline::ParamRange domain = curve.domain();
    EXPECT_EQ(curve.evaluate(domain.begin - 1.0).position, curve.evaluate(domain.begin).position);
    EXPECT_EQ(curve.evaluate(domain.end + 1.0).position, curve.evaluate(domain.end).position);
  }
}

TEST(PathCurve, BezierDerivativesUpToAllOrdersAreTheHodographs) {
  // P(t) = P0 (1-t)^3 + 3 P1 (1-t)^2 t + 3 P2 (1-t) t^2 + P3 t^3.
  const PathCurve curve = testing::bezierArcCurve();
  const std::vector<glm::dvec3>& p = curve.controlPoints();
  for (double t : {0.0, 0.25, 0.5, 0.9, 1.0}) {
    const std::vector<glm::dvec3> d = curve.derivativesUpTo(t, 5);
    ASSERT_EQ(d.size(), 6u);
    const double s = 1 - t;
    const glm::dvec3 first =
        3.0 * (s * s * (p[1] - p[0]) + 2 * s * t * (p[2] - p[1]) + t * t * (p[3] - p[2]));
    const glm::dvec3 second =
        6.0 * (s * (p[2] - 2.0 * p[1] + p[0]) + t * (p[3] - 2.0 * p[2] + p[1]));
    const glm::dvec3 third = 6.0 * (p[3] - 3.0 * p[2] + 3.0 * p[1] - p[0]);
    EXPECT_LT(glm::length(d[0] - referencePoint(curve, t)), 1e-12) << "t=" << t;
    EXPECT_LT(glm::length(d[1] - first), 1e-12) << "t=" << t;
    EXPECT_LT(glm::length(d[2] - second), 1e-12) << "t=" << t;
    EXPECT_LT(glm::length(d[3] - third), 1e-12) << "t=" << t;
    EXPECT_EQ(d[4], glm::dvec3(0.0)) << "t=" << t;
    EXPECT_EQ(d[5], glm::dvec3(0.0)) << "t=" << t;
  }
}

TEST(PathCurve, DerivativesUpToAgreeWithEvaluate) {
  for (const PathCurve& curve :
       {testing::flythroughCurve(), testing::orbitCurve(), testing::verticalLoopCurve()}) {
    const spline::ParamRange domain = curve.domain();
    for (int j = 0; j <= 40; ++j) {
      const double t = domain.begin + domain.length() * (j + 0.37) / 41;
      const spline::CurveDerivatives d = curve.evaluate(t, 2);
      const std::vector<glm::dvec3> all = curve.derivativesUpTo(t, 3);
      EXPECT_LT(glm::length(all[0] - d.position), 1e-12 * (1 + glm::length(d.position)));
      EXPECT_LT(glm::length(all[1] - d.first), 1e-11 * (1 + glm::length(d.first)));
      EXPECT_LT(glm::length(all[2] - d.second), 1e-10 * (1 + glm::length(d.second)));
    }
  }
}

TEST(PathCurve, ArcLengthOfTheCircleIs2PiR) {
  const spline::ArcLengthTable table = testing::orbitCurve().arcLengthTable();
  EXPECT_NEAR(table.length(), 2 * std::numbers::pi * 12, 1e-12 * 2 * std::numbers::pi * 12);
  // A quarter turn per knot interval.
  for (int k = 0; k <= 4; ++k)
    EXPECT_NEAR(table.arcLengthAt(k), k * std::numbers::pi * 6, 1e-10) << "t=" << k;
}

TEST(PathCurve, ArcLengthAgreesWithAPolyline) {
  std::mt19937 rng(testing::kSeed + 7);
  std::vector<PathCurve> curves{testing::bezierArcCurve(), testing::flythroughCurve(),
                                testing::verticalLoopCurve()};
  for (int j = 0; j < 6; ++j) curves.push_back(testing::randomOpenBSpline(rng));
  for (const PathCurve& curve : curves) {
    const spline::ParamRange domain = curve.domain();
    const spline::ArcLengthTable table = curve.arcLengthTable();
    const double length = polylineLength(curve, domain.begin, domain.end, 8000);
    EXPECT_NEAR(table.length(), length, 1e-8 * length) << text(curve);
    const double tMid = domain.begin + 0.37 * domain.length();
    EXPECT_NEAR(table.arcLengthAt(tMid), polylineLength(curve, domain.begin, tMid, 8000),
                1e-8 * length)
        << text(curve);
    EXPECT_NEAR(table.parameterAt(table.arcLengthAt(tMid)), tMid, 1e-9 * domain.length())
        << text(curve);
  }
}

}  // namespace
}  // namespace flypath::path
