#include "spline/nurbs_surface.h"

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <glm/geometric.hpp>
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

constexpr double kSurfaceMinGap = 0.1;

// Rational partials grow with the weight ratio (at most 16 here) as well as 1/gap.
double derivativeScale(const NurbsSurface& surface, int order) {
  return 16.0 * testing::maxNorm(surface.points) / std::pow(kSurfaceMinGap, order);
}

// The seed's rational patch sum w P N N / sum w N N from the seed's recursion, with
// flypath's left-end rule in each direction.
glm::dvec3 definition(const NurbsSurface& s, double u, double v) {
  auto basis = [](const KnotVector& knots, int k, int order, double t) {
    return t == knots[order - 1] ? naiveBasisRightLimit(knots, k, order, t)
                                 : naiveBasis(knots, k, order, t);
  };
  glm::dvec3 numerator(0.0);
  double denominator = 0.0;
  for (int i = 0; i < s.countU; ++i)
    for (int k = 0; k < s.countV; ++k) {
      const double n = basis(s.knotsU, i, s.orderU, u) * basis(s.knotsV, k, s.orderV, v);
      numerator += s.weight(i, k) * n * s.point(i, k);
      denominator += s.weight(i, k) * n;
    }
  return numerator / denominator;
}

// A NURBS sphere of `radius` about `center`: the tensor product of the rational semicircle
// (5 points, knots 0,0,0,1,1,2,2,2) and the rational full circle (9 points). With
// `polesOnU` u runs along meridians from the north pole to the south pole and v around the
// axis; otherwise u runs around the axis and v from the south pole to the north pole. Both
// orientations make du x dv point outward.
NurbsSurface sphere(const glm::dvec3& center, double radius, bool polesOnU) {
  const double s = std::sqrt(0.5);
  // Profile (rho, z) north to south, and its weights.
  const double profile[5][2] = {{0, 1}, {1, 1}, {1, 0}, {1, -1}, {0, -1}};
  const double profileWeight[5] = {1, s, 1, s, 1};
  const KnotVector profileKnots{0, 0, 0, 1, 1, 2, 2, 2};
  const NurbsCurve circle = testing::fullCircle(glm::dvec3(0.0), 1.0, 1.0, 0.0);
  NurbsSurface surface;
  surface.orderU = surface.orderV = 3;
  if (polesOnU) {
    surface.knotsU = profileKnots;
    surface.knotsV = circle.knots;
    surface.countU = 5;
    surface.countV = 9;
  } else {
    surface.knotsU = circle.knots;
    surface.knotsV = profileKnots;
    surface.countU = 9;
    surface.countV = 5;
  }
  for (int i = 0; i < surface.countU; ++i)
    for (int k = 0; k < surface.countV; ++k) {
      const int p = polesOnU ? i : 4 - k;  // profile index
      const int c = polesOnU ? k : i;      // circle index
      const glm::dvec3& q = circle.points[c];
      surface.points.push_back(
          center + radius * glm::dvec3(profile[p][0] * q.x, profile[p][0] * q.y, profile[p][1]));
      surface.weights.push_back(profileWeight[p] * circle.weights[c]);
    }
  return surface;
}

// Parameters across a domain, the knots among them.
std::vector<double> grid(const ParamRange& domain, int count) {
  std::vector<double> values;
  for (int j = 0; j <= count; ++j) values.push_back(domain.begin + domain.length() * j / count);
  return values;
}

// --- The rational sphere ------------------------------------------------------------------------

TEST(NurbsSphere, LiesOnTheSphere) {
  for (bool polesOnU : {true, false}) {
    for (const auto& [center, radius] :
         {std::pair{glm::dvec3(0.0), 1.0}, std::pair{glm::dvec3(1.0, -2.0, 0.5), 3.0}}) {
      const NurbsSurface s = sphere(center, radius, polesOnU);
      ASSERT_FALSE(surfaceProblem(s)) << *surfaceProblem(s);
      for (double u : grid(s.domainU(), 80))
        for (double v : grid(s.domainV(), 80)) {
          const double distance = glm::length(evaluate(s, u, v) - center);
          EXPECT_NEAR(distance, radius, 1e-14 * (radius + glm::length(center)))
              << "u=" << u << " v=" << v << " polesOnU=" << polesOnU;
        }
    }
  }
}

// Away from the poles the normal du x dv is the outward radial direction.
TEST(NurbsSphere, NormalsPointOutward) {
  const glm::dvec3 center(1.0, -2.0, 0.5);
  const double radius = 3.0;
  for (bool polesOnU : {true, false}) {
    const NurbsSurface s = sphere(center, radius, polesOnU);
    const ParamRange poleRange = polesOnU ? s.domainU() : s.domainV();
    for (double u : grid(s.domainU(), 60))
      for (double v : grid(s.domainV(), 60)) {
        const double p = polesOnU ? u : v;
        if (p == poleRange.begin || p == poleRange.end) continue;
        const SurfaceSample sample = evaluateWithNormal(s, u, v);
        const glm::dvec3 radial = (sample.position - center) / radius;
        EXPECT_FALSE(sample.normalFallback) << "u=" << u << " v=" << v;
        EXPECT_NEAR(glm::length(sample.normal), 1.0, 1e-15) << "u=" << u << " v=" << v;
        EXPECT_LE(glm::length(sample.normal - radial), 1e-13)
            << "u=" << u << " v=" << v << " polesOnU=" << polesOnU
            << " normal=" << text(sample.normal) << " radial=" << text(radial);
      }
  }
}

// At the poles du x dv vanishes (dv = 0 on the edges u = const, or du = 0 on v = const); the
// fallback gives the radial direction, the limit of the normal from inside the patch.
TEST(NurbsSphere, PoleNormalFallbackIsRadial) {
  const glm::dvec3 center(1.0, -2.0, 0.5);
  const double radius = 3.0;
  for (bool polesOnU : {true, false}) {
    const NurbsSurface s = sphere(center, radius, polesOnU);
    const ParamRange poles = polesOnU ? s.domainU() : s.domainV();
    const ParamRange around = polesOnU ? s.domainV() : s.domainU();
    for (double pole : {poles.begin, poles.end}) {
      // Where the pole is: north at the start of u (polesOnU) or the end of v.
      const bool north = polesOnU ? pole == poles.begin : pole == poles.end;
      const glm::dvec3 radial(0.0, 0.0, north ? 1.0 : -1.0);
      for (double a : grid(around, 16)) {
        const double u = polesOnU ? pole : a;
        const double v = polesOnU ? a : pole;
        const SurfaceSample sample = evaluateWithNormal(s, u, v);
        EXPECT_TRUE(sample.normalFallback) << "u=" << u << " v=" << v << " polesOnU=" << polesOnU;
        EXPECT_LE(glm::length(sample.position - (center + radius * radial)), 1e-14 * radius)
            << "u=" << u << " v=" << v;
        EXPECT_LE(glm::length(sample.normal - radial), 1e-12)
            << "u=" << u << " v=" << v << " polesOnU=" << polesOnU
            << " normal=" << text(sample.normal);
      }
    }
  }
}

// Where both partials vanish (a collapsed corner) the normal comes from a point a little
// inside the patch.
TEST(SurfaceNormal, CollapsedCornerTakesTheNormalFromInside) {
  // A planar biquadratic Bezier patch P_ij = i a + j b whose corner points P_00, P_01, P_10
  // coincide, so du = dv = 0 at (0, 0) and du x d2P/dudv = 0 too.
  const glm::dvec3 a(1.0, 0.0, -1.0);
  const glm::dvec3 b(0.0, 1.0, 2.0);
  NurbsSurface patch;
  patch.orderU = patch.orderV = 3;
  patch.knotsU = patch.knotsV = standardKnots(3, 3);
  patch.countU = patch.countV = 3;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      patch.points.push_back(i + j <= 1 ? glm::dvec3(0.0) : double(i) * a + double(j) * b);
  ASSERT_FALSE(surfaceProblem(patch));
  const glm::dvec3 expected = glm::normalize(glm::cross(a, b));
  const SurfaceSample corner = evaluateWithNormal(patch, 0.0, 0.0);
  EXPECT_TRUE(corner.normalFallback);
  EXPECT_EQ(corner.position, glm::dvec3(0.0));
  EXPECT_LE(glm::length(corner.normal - expected), 1e-9) << "normal=" << text(corner.normal);
  // Elsewhere the same normal without fallback.
  const SurfaceSample inside = evaluateWithNormal(patch, 0.6, 0.3);
  EXPECT_FALSE(inside.normalFallback);
  EXPECT_LE(glm::length(inside.normal - expected), 1e-14);
}

// --- Random surfaces
// ------------------------------------------------------------------------------

TEST(NurbsSurface, EqualsTheDefinitionWithTheSeedRecursion) {
  std::mt19937 rng(testing::kSeed);
  for (int trial = 0; trial < 300; ++trial) {
    const NurbsSurface s =
        testing::randomSurface(rng, 1, 5, trial % 2 == 0, {trial % 3 == 0, 5, 0.3});
    ASSERT_FALSE(surfaceProblem(s)) << *surfaceProblem(s);
    const double scale = testing::maxNorm(s.points);
    const std::vector<double> us = testing::testParameters(rng, s.knotsU, s.orderU, 4);
    const std::vector<double> vs = testing::testParameters(rng, s.knotsV, s.orderV, 4);
    for (double u : us)
      for (double v : vs)
        EXPECT_LE(glm::length(evaluate(s, u, v) - definition(s, u, v)), 1e-13 * scale)
            << "u=" << u << " v=" << v << " " << text(s);
  }
}

// Isoparametric curves are curves: for fixed v, P(u, v) is the curve over knotsU with the
// points Q_i = sum_k w_ik P_ik N_k(v) / W_i, weights W_i = sum_k w_ik N_k(v) (and likewise
// for fixed u). This carries the curve conventions (left limits at knots, right limit at the
// left end) over to both directions of the surface.
TEST(NurbsSurface, IsoparametricCurvesAreCurves) {
  std::mt19937 rng(testing::kSeed + 1);
  for (int trial = 0; trial < 300; ++trial) {
    const NurbsSurface s =
        testing::randomSurface(rng, 1, 5, trial % 2 == 0, {trial % 3 == 0, 5, 0.4});
    const double scale = testing::maxNorm(s.points);
    for (double v : testing::testParameters(rng, s.knotsV, s.orderV, 2)) {
      const int spanV = findSpan(s.knotsV, s.orderV, v);
      double nv[kMaxOrder];
      basisFunctions(s.knotsV, spanV, s.orderV, v, nv);
      NurbsCurve row{s.orderU, s.knotsU, {}, {}};
      for (int i = 0; i < s.countU; ++i) {
        glm::dvec3 sum(0.0);
        double weight = 0.0;
        for (int j = 0; j < s.orderV; ++j) {
          const int k = spanV - s.orderV + 1 + j;
          sum += s.weight(i, k) * nv[j] * s.point(i, k);
          weight += s.weight(i, k) * nv[j];
        }
        row.points.push_back(sum / weight);
        row.weights.push_back(weight);
      }
      for (double u : testing::testParameters(rng, s.knotsU, s.orderU, 2)) {
        EXPECT_LE(glm::length(evaluate(s, u, v) - evaluate(row, u)), 1e-13 * scale)
            << "u=" << u << " v=" << v << " " << text(s);
        EXPECT_LE(glm::length(evaluateDerivatives(s, u, v).du - evaluateDerivatives(row, u).first),
                  1e-12 * derivativeScale(s, 1))
            << "u=" << u << " v=" << v << " " << text(s);
      }
    }
    for (double u : testing::testParameters(rng, s.knotsU, s.orderU, 2)) {
      const int spanU = findSpan(s.knotsU, s.orderU, u);
      double nu[kMaxOrder];
      basisFunctions(s.knotsU, spanU, s.orderU, u, nu);
      NurbsCurve column{s.orderV, s.knotsV, {}, {}};
      for (int k = 0; k < s.countV; ++k) {
        glm::dvec3 sum(0.0);
        double weight = 0.0;
        for (int j = 0; j < s.orderU; ++j) {
          const int i = spanU - s.orderU + 1 + j;
          sum += s.weight(i, k) * nu[j] * s.point(i, k);
          weight += s.weight(i, k) * nu[j];
        }
        column.points.push_back(sum / weight);
        column.weights.push_back(weight);
      }
      for (double v : testing::testParameters(rng, s.knotsV, s.orderV, 2)) {
        EXPECT_LE(glm::length(evaluate(s, u, v) - evaluate(column, v)), 1e-13 * scale)
            << "u=" << u << " v=" << v << " " << text(s);
        EXPECT_LE(
            glm::length(evaluateDerivatives(s, u, v).dv - evaluateDerivatives(column, v).first),
            1e-12 * derivativeScale(s, 1))
            << "u=" << u << " v=" << v << " " << text(s);
      }
    }
  }
}

TEST(NurbsSurface, EqualWeightsGiveTheNonRationalSurface) {
  std::mt19937 rng(testing::kSeed + 2);
  for (int trial = 0; trial < 200; ++trial) {
    const NurbsSurface s = testing::randomSurface(rng, 1, 5, false, {trial % 2 == 0, 3, 0.3});
    NurbsSurface weighted = s;
    weighted.weights.assign(s.points.size(), testing::uniform(rng, 0.1, 10.0));
    for (double u : testing::testParameters(rng, s.knotsU, s.orderU, 3))
      for (double v : testing::testParameters(rng, s.knotsV, s.orderV, 3)) {
        const SurfaceDerivatives a = evaluateDerivatives(s, u, v);
        const SurfaceDerivatives b = evaluateDerivatives(weighted, u, v);
        EXPECT_LE(glm::length(a.position - b.position), 1e-13 * derivativeScale(s, 0))
            << "u=" << u << " v=" << v << " " << text(s);
        EXPECT_LE(glm::length(a.du - b.du), 1e-12 * derivativeScale(s, 1))
            << "u=" << u << " v=" << v << " " << text(s);
        EXPECT_LE(glm::length(a.dv - b.dv), 1e-12 * derivativeScale(s, 1))
            << "u=" << u << " v=" << v << " " << text(s);
        EXPECT_LE(glm::length(a.duv - b.duv), 1e-11 * derivativeScale(s, 2))
            << "u=" << u << " v=" << v << " " << text(s);
      }
  }
}

// du, dv and duv against fourth-order central differences, inside each span pair.
TEST(NurbsSurfaceDerivatives, MatchCentralDifferences) {
  std::mt19937 rng(testing::kSeed + 3);
  for (int trial = 0; trial < 300; ++trial) {
    const NurbsSurface s =
        testing::randomSurface(rng, 1, 5, trial % 2 == 0, {trial % 3 == 0, 5, 0.3});
    for (int spanU : testing::nonEmptySpans(s.knotsU, s.orderU))
      for (int spanV : testing::nonEmptySpans(s.knotsV, s.orderV)) {
        const double u = testing::randomInSpan(rng, s.knotsU, spanU, 0.01);
        const double v = testing::randomInSpan(rng, s.knotsV, spanV, 0.01);
        const double hu = 2e-3 * (s.knotsU[spanU + 1] - s.knotsU[spanU]);
        const double hv = 2e-3 * (s.knotsV[spanV + 1] - s.knotsV[spanV]);
        const SurfaceDerivatives d = evaluateDerivatives(s, u, v);
        auto alongU = [&](double x) { return evaluate(s, x, v); };
        auto alongV = [&](double y) { return evaluate(s, u, y); };
        auto duAlongV = [&](double y) { return evaluateDerivatives(s, u, y).du; };
        auto dvAlongU = [&](double x) { return evaluateDerivatives(s, x, v).dv; };
        EXPECT_LE(glm::length(d.position - evaluate(s, u, v)), 1e-14 * derivativeScale(s, 0));
        EXPECT_LE(glm::length(d.du - testing::centralFirst(alongU, u, hu)),
                  1e-8 * derivativeScale(s, 1))
            << "u=" << u << " v=" << v << " " << text(s);
        EXPECT_LE(glm::length(d.dv - testing::centralFirst(alongV, v, hv)),
                  1e-8 * derivativeScale(s, 1))
            << "u=" << u << " v=" << v << " " << text(s);
        EXPECT_LE(glm::length(d.duv - testing::centralFirst(duAlongV, v, hv)),
                  1e-7 * derivativeScale(s, 2))
            << "u=" << u << " v=" << v << " " << text(s);
        EXPECT_LE(glm::length(d.duv - testing::centralFirst(dvAlongU, u, hu)),
                  1e-7 * derivativeScale(s, 2))
            << "u=" << u << " v=" << v << " " << text(s);
      }
  }
}

// The bilinear patch in closed form.
TEST(NurbsSurface, BilinearPatchClosedForm) {
  const glm::dvec3 p00(0, 0, 0), p01(0, 1, 0.5), p10(2, 0, 1), p11(1.5, 2, -1);
  NurbsSurface patch;
  patch.orderU = patch.orderV = 2;
  patch.knotsU = {0, 0, 1, 1};
  patch.knotsV = {-1, -1, 1, 1};  // v in [-1, 1]
  patch.countU = patch.countV = 2;
  patch.points = {p00, p01, p10, p11};
  for (int j = 0; j <= 10; ++j)
    for (int k = 0; k <= 10; ++k) {
      const double u = j / 10.0;
      const double v = -1.0 + k / 5.0;
      const double s = 0.5 * (v + 1.0);  // v mapped to [0, 1]
      const glm::dvec3 expected =
          (1 - u) * (1 - s) * p00 + (1 - u) * s * p01 + u * (1 - s) * p10 + u * s * p11;
      const SurfaceDerivatives d = evaluateDerivatives(patch, u, v);
      EXPECT_LE(glm::length(d.position - expected), 1e-15) << "u=" << u << " v=" << v;
      EXPECT_LE(glm::length(d.du - ((1 - s) * (p10 - p00) + s * (p11 - p01))), 1e-15)
          << "u=" << u << " v=" << v;
      EXPECT_LE(glm::length(d.dv - 0.5 * ((1 - u) * (p01 - p00) + u * (p11 - p10))), 1e-15)
          << "u=" << u << " v=" << v;
      EXPECT_LE(glm::length(d.duv - 0.5 * (p11 - p10 - p01 + p00)), 1e-15)
          << "u=" << u << " v=" << v;
    }
}

// A roof: two planes of order 2 x 2 meeting along the ridge u = 1 (x = 1, z = 1), which the
// patch is only C0 across.
NurbsSurface roof() {
  NurbsSurface patch;
  patch.orderU = patch.orderV = 2;
  patch.knotsU = {0, 0, 1, 2, 2};
  patch.knotsV = {0, 0, 1, 1};
  patch.countU = 3;
  patch.countV = 2;
  patch.points = {{0, 0, 0}, {0, 1, 0}, {1, 0, 1}, {1, 1, 1}, {2, 0, 0}, {2, 1, 0}};
  return patch;
}

// KnotSide::after at a crease is the other plane's normal, in closed form; before it is
// findSpan's (the seed's convention, the span ending at the knot); away from the knot, at the
// domain's ends and along the smooth direction both sides are the one span.
TEST(NurbsSurfaceKnotSide, AfterTakesTheSpanThatBeginsAtTheKnot) {
  const NurbsSurface patch = roof();
  const glm::dvec3 left = glm::normalize(glm::dvec3(-1, 0, 1));
  const glm::dvec3 right = glm::normalize(glm::dvec3(1, 0, 1));
  for (double v : {0.0, 0.3, 1.0}) {
    EXPECT_LE(glm::length(evaluateWithNormal(patch, 1.0, v).normal - left), 1e-15) << v;
    const SurfaceSample after =
        evaluateWithNormal(patch, 1.0, v, KnotSide::after, KnotSide::before);
    EXPECT_LE(glm::length(after.normal - right), 1e-15) << v;
    EXPECT_LE(glm::length(after.du - glm::dvec3(1, 0, -1)), 1e-15) << v;
    EXPECT_LE(glm::length(after.position - glm::dvec3(1, v, 1)), 1e-15) << v;
    for (double u : {0.0, 0.5, 1.5, 2.0})
      for (KnotSide side : {KnotSide::before, KnotSide::after}) {
        const SurfaceSample a = evaluateWithNormal(patch, u, v, side, side);
        EXPECT_EQ(a.normal, evaluateWithNormal(patch, u, v).normal) << u << " " << v;
        EXPECT_EQ(a.position, evaluateWithNormal(patch, u, v).position) << u << " " << v;
      }
  }
}

// On a curved patch with a crease (order 3, a double knot), the partials on each side of the
// knot are the one-sided limits: finite differences from the left and from the right.
TEST(NurbsSurfaceKnotSide, PartialsAreTheOneSidedLimits) {
  NurbsSurface patch;
  patch.orderU = 3;
  patch.orderV = 3;
  patch.knotsU = {0, 0, 0, 0.4, 0.4, 1, 1, 1};
  patch.knotsV = {0, 0, 0, 1, 1, 1};
  patch.countU = 5;
  patch.countV = 3;
  std::mt19937 rng(testing::kSeed + 9);
  std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
  for (int i = 0; i < patch.countU * patch.countV; ++i)
    patch.points.push_back(glm::dvec3(i / 3, i % 3, 0.0) +
                           0.4 * glm::dvec3(coordinate(rng), coordinate(rng), coordinate(rng)));
  const double h = 1e-7;
  for (double v : {0.0, 0.25, 0.8}) {
    const glm::dvec3 p = evaluate(patch, 0.4, v);
    const glm::dvec3 fromLeft = (p - evaluate(patch, 0.4 - h, v)) / h;
    const glm::dvec3 fromRight = (evaluate(patch, 0.4 + h, v) - p) / h;
    const SurfaceSample before = evaluateWithNormal(patch, 0.4, v);
    const SurfaceSample after = evaluateWithNormal(patch, 0.4, v, KnotSide::after, KnotSide::after);
    EXPECT_LE(glm::length(before.du - fromLeft), 1e-5 * glm::length(fromLeft)) << v;
    EXPECT_LE(glm::length(after.du - fromRight), 1e-5 * glm::length(fromRight)) << v;
    EXPECT_GT(glm::length(fromLeft - fromRight), 0.1 * glm::length(fromRight)) << v;
    EXPECT_LE(glm::length(after.position - p), 1e-15 * testing::maxNorm(patch.points)) << v;
  }
  EXPECT_TRUE(isCreaseKnot(patch.knotsU, 3, 0.4));
}

TEST(NurbsSurfaceKnotSide, CreaseKnotsHaveMultiplicityOrderMinusOne) {
  const KnotVector cubic = {0, 0, 0, 0, 1, 2, 2, 3, 3, 3, 4, 4, 4, 4};
  EXPECT_FALSE(isCreaseKnot(cubic, 4, 1.0));
  EXPECT_FALSE(isCreaseKnot(cubic, 4, 2.0));
  EXPECT_TRUE(isCreaseKnot(cubic, 4, 3.0));
  const KnotVector linear = {0, 0, 1, 2, 2};
  EXPECT_TRUE(isCreaseKnot(linear, 2, 1.0));
}

// The three evaluators agree; the normal is the unit normalize(du x dv) where that exists.
TEST(NurbsSurface, EvaluatorsAgreeAndNormalIsUnitCrossProduct) {
  std::mt19937 rng(testing::kSeed + 4);
  for (int trial = 0; trial < 200; ++trial) {
    const NurbsSurface s =
        testing::randomSurface(rng, 2, 5, trial % 2 == 0, {trial % 3 == 0, 2, 0.3});
    for (double u : testing::testParameters(rng, s.knotsU, s.orderU, 3))
      for (double v : testing::testParameters(rng, s.knotsV, s.orderV, 3)) {
        const glm::dvec3 p = evaluate(s, u, v);
        const SurfaceDerivatives d = evaluateDerivatives(s, u, v);
        const SurfaceSample sample = evaluateWithNormal(s, u, v);
        EXPECT_EQ(d.position, p) << "u=" << u << " v=" << v << " " << text(s);
        EXPECT_EQ(sample.position, p) << "u=" << u << " v=" << v << " " << text(s);
        EXPECT_EQ(sample.du, d.du) << "u=" << u << " v=" << v << " " << text(s);
        EXPECT_EQ(sample.dv, d.dv) << "u=" << u << " v=" << v << " " << text(s);
        const glm::dvec3 cross = glm::cross(d.du, d.dv);
        if (glm::length(cross) > 1e-6 * glm::length(d.du) * glm::length(d.dv)) {
          EXPECT_FALSE(sample.normalFallback) << "u=" << u << " v=" << v << " " << text(s);
          EXPECT_LE(glm::length(sample.normal - glm::normalize(cross)), 1e-14)
              << "u=" << u << " v=" << v << " " << text(s);
        }
      }
  }
}

TEST(NurbsSurface, ClampsParametersToTheDomain) {
  std::mt19937 rng(testing::kSeed + 5);
  for (int trial = 0; trial < 50; ++trial) {
    const NurbsSurface s = testing::randomSurface(rng, 1, 4, trial % 2 == 0, {false, 2, 0.3});
    const ParamRange du = s.domainU();
    const ParamRange dv = s.domainV();
    EXPECT_EQ(evaluate(s, du.begin - 1.0, dv.end + 2.0), evaluate(s, du.begin, dv.end)) << text(s);
    EXPECT_EQ(evaluate(s, du.end + 0.1, dv.begin - 1e-9), evaluate(s, du.end, dv.begin)) << text(s);
    EXPECT_EQ(evaluateWithNormal(s, du.end + 3.0, dv.end + 3.0).position,
              evaluate(s, du.end, dv.end))
        << text(s);
  }
}

// --- Validation ---------------------------------------------------------------------------------

NurbsSurface validSurface() {
  NurbsSurface s;
  s.orderU = 2;
  s.orderV = 3;
  s.countU = 2;
  s.countV = 3;
  s.knotsU = standardKnots(2, 2);
  s.knotsV = standardKnots(3, 3);
  s.points.assign(6, glm::dvec3(1.0));
  return s;
}

TEST(SurfaceProblem, AcceptsValidSurfaces) {
  NurbsSurface s = validSurface();
  EXPECT_FALSE(surfaceProblem(s));
  s.weights.assign(6, 0.5);
  EXPECT_FALSE(surfaceProblem(s));
}

TEST(SurfaceProblem, RejectsEmptyGrid) {
  NurbsSurface s = validSurface();
  s.countU = 0;
  EXPECT_EQ(surfaceProblem(s).value_or(""),
            "a surface needs at least one control point in each direction");
  s = validSurface();
  s.countV = -1;
  EXPECT_EQ(surfaceProblem(s).value_or(""),
            "a surface needs at least one control point in each direction");
}

TEST(SurfaceProblem, RejectsGridSizeMismatch) {
  NurbsSurface s = validSurface();
  s.points.pop_back();
  EXPECT_EQ(surfaceProblem(s).value_or(""), "the control grid has 5 points; 2 x 3 = 6 expected");
}

TEST(SurfaceProblem, ReportsKnotProblemsWithTheirDirection) {
  NurbsSurface s = validSurface();
  s.knotsU.pop_back();
  EXPECT_EQ(surfaceProblem(s).value_or(""),
            "along u: order 2 with 2 control points needs L+m+1 = 4 knots, got 3");
  s = validSurface();
  s.knotsV[1] = 2.0;
  EXPECT_EQ(surfaceProblem(s).value_or(""),
            "along v: knots must be non-decreasing, but knot 2 (0) is less than knot 1 (2)");
  s = validSurface();
  s.orderV = 4;
  EXPECT_EQ(surfaceProblem(s).value_or(""),
            "along v: order 4 needs at least 4 control points, got 3");
}

TEST(SurfaceProblem, RejectsNonFiniteControlPoint) {
  NurbsSurface s = validSurface();
  s.points[5].x = std::numeric_limits<double>::quiet_NaN();  // [1][2]
  EXPECT_EQ(surfaceProblem(s).value_or(""),
            "control point [1][2] is not finite; coordinates must be numbers");
}

TEST(SurfaceProblem, RejectsWeightGridSizeMismatch) {
  NurbsSurface s = validSurface();
  s.weights.assign(5, 1.0);
  EXPECT_EQ(surfaceProblem(s).value_or(""),
            "the weight grid has 5 weights; 6 expected, one per control point");
}

TEST(SurfaceProblem, RejectsBadWeights) {
  NurbsSurface s = validSurface();
  s.weights.assign(6, 1.0);
  s.weights[1] = -1.0;  // [0][1]
  EXPECT_EQ(surfaceProblem(s).value_or(""),
            "weight [0][1] is -1; weights must be finite and greater than 0");
  s.weights[1] = 1.0;
  s.weights[3] = 0.0;  // [1][0]
  EXPECT_EQ(surfaceProblem(s).value_or(""),
            "weight [1][0] is 0; weights must be finite and greater than 0");
  s.weights[3] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(surfaceProblem(s).value_or(""),
            "weight [1][0] is inf; weights must be finite and greater than 0");
}

}  // namespace
}  // namespace flypath::spline
