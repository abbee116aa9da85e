#include "spline/arc_length.h"

#include <cmath>
#include <memory>
#include <numbers>
#include <random>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "spline/gauss_legendre.h"
#include "spline_test_support.h"

namespace flypath::spline {
namespace {

using testing::text;

std::vector<double> breakpointsOf(const BezierCurve&) {
  return {0.0, 1.0};
}
std::vector<double> breakpointsOf(const BSplineCurve& c) {
  return domainBreakpoints(c.knots, c.order);
}
std::vector<double> breakpointsOf(const NurbsCurve& c) {
  return domainBreakpoints(c.knots, c.order);
}

// The length of the polyline through P(a + (b-a) j/n), j = 0 ... n: positions only.
template <class Curve>
double polylineLength(const Curve& curve, double a, double b, int n) {
  long double sum = 0.0L;
  glm::dvec3 previous = evaluate(curve, a);
  for (int j = 1; j <= n; ++j) {
    const double t = j == n ? b : a + (b - a) * j / n;
    const glm::dvec3 p = evaluate(curve, t);
    sum += glm::length(p - previous);
    previous = p;
  }
  return static_cast<double>(sum);
}

// The curve's length from polylines with n and 2n segments per polynomial piece: the chord
// error is c/n^2 + O(1/n^4) on each piece, so Richardson's (4 L_2n - L_n)/3 is O(1/n^4).
struct PolylineReference {
  double coarse = 0;  // L_n
  double fine = 0;    // L_2n
  double richardson() const { return (4.0 * fine - coarse) / 3.0; }
};

template <class Curve>
PolylineReference polylineReference(const Curve& curve, int n) {
  PolylineReference reference;
  const std::vector<double> breaks = breakpointsOf(curve);
  for (size_t j = 0; j + 1 < breaks.size(); ++j) {
    reference.coarse += polylineLength(curve, breaks[j], breaks[j + 1], n);
    reference.fine += polylineLength(curve, breaks[j], breaks[j + 1], 2 * n);
  }
  return reference;
}

// Composite Simpson of |P'| over [a, b] (one polynomial piece) with n intervals.
template <class Curve>
double simpson(const Curve& curve, double a, double b, int n) {
  auto speed = [&](double t) { return glm::length(evaluateDerivatives(curve, t, 1).first); };
  const double h = (b - a) / n;
  // The speed at a knot is the left limit; this piece starts there and needs the right one.
  long double sum = speed(std::nextafter(a, b)) + speed(b);
  for (int j = 1; j < n; ++j) sum += (j % 2 ? 4.0 : 2.0) * speed(a + h * j);
  return static_cast<double>(sum * h / 3.0);
}

// s(t) by composite Simpson, piece by piece (the speed is smooth inside each piece), as an
// independent check of the adaptive Gauss-Legendre table.
template <class Curve>
class SimpsonReference {
 public:
  SimpsonReference(const Curve& curve, int n)
      : curve_(curve), n_(n), breaks_(breakpointsOf(curve)) {
    cumulative_.push_back(0.0);
    for (size_t j = 0; j + 1 < breaks_.size(); ++j)
      cumulative_.push_back(cumulative_.back() + simpson(curve_, breaks_[j], breaks_[j + 1], n_));
  }
  double length() const { return cumulative_.back(); }
  double at(double t) const {
    size_t j = 0;
    while (j + 2 < breaks_.size() && breaks_[j + 1] <= t) ++j;
    if (t <= breaks_[j]) return cumulative_[j];
    return cumulative_[j] + simpson(curve_, breaks_[j], t, n_);
  }

 private:
  const Curve& curve_;
  int n_;
  std::vector<double> breaks_;
  std::vector<double> cumulative_;
};

// Random continuous curves (interior multiplicities up to m-1), orders 2 ... 6.
BSplineCurve randomContinuousCurve(std::mt19937& rng, bool clamped) {
  BSplineCurve curve = testing::randomCurve(rng, 2, 6, {clamped, 1, 0.3});
  // Raise some multiplicities to m-1 (kinks), by regenerating with that bound.
  if (curve.order > 2 && testing::uniformInt(rng, 0, 2) == 0)
    curve.knots = testing::randomKnots(rng, static_cast<int>(curve.points.size()), curve.order,
                                       {clamped, curve.order - 1, 0.3});
  return curve;
}

// --- The quadrature rule ----------------------------------------------------------------------

// Sixteen points integrate polynomials up to degree 31 exactly; nodes and weights are
// symmetric and the weights sum to the length of [-1, 1].
TEST(GaussLegendre16, ExactUpToDegree31) {
  const GaussLegendre16& rule = gaussLegendre16();
  double weightSum = 0.0;
  for (int i = 0; i < 16; ++i) {
    weightSum += rule.weights[i];
    EXPECT_GT(rule.weights[i], 0.0) << "i=" << i;
    EXPECT_GT(rule.nodes[i], -1.0) << "i=" << i;
    EXPECT_LT(rule.nodes[i], 1.0) << "i=" << i;
    // Each node has its mirror image with the same weight.
    int mirror = -1;
    for (int j = 0; j < 16; ++j)
      if (std::abs(rule.nodes[j] + rule.nodes[i]) < 1e-15) mirror = j;
    ASSERT_GE(mirror, 0) << "i=" << i;
    EXPECT_NEAR(rule.weights[mirror], rule.weights[i], 1e-15) << "i=" << i;
  }
  EXPECT_NEAR(weightSum, 2.0, 1e-15);
  for (int degree = 0; degree <= 31; ++degree) {
    // The integral of t^degree over [0.5, 2].
    const double exact = (std::pow(2.0, degree + 1) - std::pow(0.5, degree + 1)) / (degree + 1);
    const double got = integrateGauss16([&](double t) { return std::pow(t, degree); }, 0.5, 2.0);
    EXPECT_NEAR(got, exact, 1e-14 * exact) << "degree=" << degree;
  }
  // Degree 32 is not exact any more: on [-1, 1] the error of t^32 is
  // 2^33 (16!)^4 / (33 (32!)^2) = 7.2e-10, so the rule has exactly the documented order.
  const double got32 = integrateGauss16([](double t) { return std::pow(t, 32); }, -1.0, 1.0);
  EXPECT_NEAR(2.0 / 33.0 - got32, 7.2e-10, 0.05e-10);
}

// --- Simple closed forms ------------------------------------------------------------------------

TEST(ArcLength, StraightSegmentWithNonUnitParameterSpeed) {
  const glm::dvec3 p0(1, 2, 3), p1(4, -2, 15);
  const BSplineCurve segment{2, {0, 0, 2, 2}, {p0, p1}};
  const ArcLengthTable table = arcLengthTable(segment);
  const double length = glm::length(p1 - p0);  // 13
  EXPECT_NEAR(table.length(), length, 1e-15 * length);
  EXPECT_EQ(table.begin(), 0.0);
  EXPECT_EQ(table.end(), 2.0);
  for (int j = 0; j <= 100; ++j) {
    const double t = j / 50.0;
    EXPECT_NEAR(table.arcLengthAt(t), length * t / 2.0, 1e-14 * length) << "t=" << t;
    EXPECT_NEAR(table.parameterAt(length * t / 2.0), t, 1e-14) << "t=" << t;
  }
}

TEST(ArcLength, PolylineIsTheSumOfItsLegs) {
  const std::vector<glm::dvec3> points{{0, 0, 0}, {3, 4, 0}, {3, 4, 12}, {0, 0, 12}, {1, 1, 13}};
  const BSplineCurve polyline{2, {0, 0, 1, 1.5, 4, 5, 5}, points};
  ASSERT_FALSE(curveProblem(polyline));
  const ArcLengthTable table = arcLengthTable(polyline);
  double s = 0.0;
  const double knots[] = {0, 1, 1.5, 4, 5};
  for (size_t j = 0; j < points.size(); ++j) {
    if (j > 0) s += glm::length(points[j] - points[j - 1]);
    EXPECT_NEAR(table.arcLengthAt(knots[j]), s, 1e-14 * s) << "t=" << knots[j];
    EXPECT_NEAR(table.parameterAt(s), knots[j], 1e-13) << "s=" << s;
  }
  EXPECT_NEAR(table.length(), 5 + 12 + 5 + std::sqrt(3.0), 1e-14 * table.length());
}

TEST(ArcLength, LinearBezierIsTheChord) {
  const BezierCurve line{{glm::dvec3(0, 0, 0), glm::dvec3(1, 1, 1)}};
  const ArcLengthTable table = arcLengthTable(line);
  EXPECT_NEAR(table.length(), std::sqrt(3.0), 1e-15);
  EXPECT_NEAR(table.arcLengthAt(0.25), 0.25 * std::sqrt(3.0), 1e-15);
}

// The seed's parabola (1-t)^2 P0 + 2(1-t)t P1 + t^2 P2 with P0 = (0,0), P1 = (1,0),
// P2 = (2,2): y = x^2/2 for x in [0, 2], length (sqrt(5)*2 + asinh(2)) / 2.
TEST(ArcLength, QuadraticBezierParabolaClosedForm) {
  const BezierCurve parabola{{glm::dvec3(0, 0, 0), glm::dvec3(1, 0, 0), glm::dvec3(2, 2, 0)}};
  ASSERT_LE(glm::length(evaluate(parabola, 0.5) - glm::dvec3(1.0, 0.5, 0.0)), 1e-15);
  const ArcLengthTable table = arcLengthTable(parabola);
  auto exact = [](double x) { return 0.5 * (x * std::sqrt(1 + x * x) + std::asinh(x)); };
  EXPECT_NEAR(table.length(), exact(2.0), 1e-14 * exact(2.0));
  for (int j = 0; j <= 100; ++j) {
    const double t = j / 100.0;
    const double x = 2.0 * t;  // x(t) = 2t on this parabola
    EXPECT_NEAR(table.arcLengthAt(t), exact(x), 1e-14 * exact(2.0)) << "t=" << t;
  }
}

// --- Exact conics --------------------------------------------------------------------------------

// The rational quadratic quarter circle: length pi/2, and s(t) is the angle.
TEST(ArcLength, QuarterCircleIsHalfPi) {
  const NurbsCurve circle = testing::quarterCircle();
  const ArcLengthTable table = arcLengthTable(circle);
  EXPECT_NEAR(table.length(), std::numbers::pi / 2, 1e-12);
  for (int j = 0; j <= 200; ++j) {
    const double t = j / 200.0;
    const glm::dvec3 p = evaluate(circle, t);
    const double angle = std::atan2(p.y, p.x);
    EXPECT_NEAR(table.arcLengthAt(t), angle, 1e-12) << "t=" << t;
    // And back: the point at arc length theta is at angle theta.
    const double theta = j * (std::numbers::pi / 2) / 200.0;
    const glm::dvec3 q = evaluate(circle, table.parameterAt(theta));
    EXPECT_LE(glm::length(q - glm::dvec3(std::cos(theta), std::sin(theta), 0.0)), 1e-12)
        << "theta=" << theta;
  }
}

TEST(ArcLength, FullCircleIsTwoPiR) {
  struct Case {
    glm::dvec3 center;
    double radius, knotScale, knotOffset;
  };
  const Case cases[] = {{glm::dvec3(0.0), 1.0, 1.0, 0.0},
                        {glm::dvec3(0.0), 1.0, 0.25, 0.0},
                        {glm::dvec3(3.0, -2.0, 7.5), 2.5, std::numbers::pi / 2, -1.0},
                        {glm::dvec3(-100.0, 40.0, 1.0), 1e3, 10.0, 5.0}};
  for (const Case& c : cases) {
    const NurbsCurve circle = testing::fullCircle(c.center, c.radius, c.knotScale, c.knotOffset);
    const ArcLengthTable table = arcLengthTable(circle);
    const double circumference = 2.0 * std::numbers::pi * c.radius;
    EXPECT_NEAR(table.length(), circumference, 1e-12 * circumference) << "radius=" << c.radius;
    for (int j = 0; j <= 400; ++j) {
      const double t = c.knotOffset + 4.0 * c.knotScale * j / 400.0;
      const glm::dvec3 r = evaluate(circle, t) - c.center;
      double angle = std::atan2(r.y, r.x);
      if (angle < 0 || (j == 400 && angle < 1.0)) angle += 2.0 * std::numbers::pi;
      EXPECT_NEAR(table.arcLengthAt(t), c.radius * angle, 1e-12 * circumference)
          << "t=" << t << " radius=" << c.radius;
      const double theta = 2.0 * std::numbers::pi * j / 400.0;
      const glm::dvec3 q = evaluate(circle, table.parameterAt(c.radius * theta));
      const glm::dvec3 expected =
          c.center + c.radius * glm::dvec3(std::cos(theta), std::sin(theta), 0.0);
      EXPECT_LE(glm::length(q - expected), 1e-12 * circumference) << "theta=" << theta;
    }
  }
}

// --- Random curves against independent references ------------------------------------------------

// The total length against Richardson-extrapolated dense polylines (positions only). The
// polylines converge from below at rate 1/n^2, which also checks the reference.
TEST(ArcLength, LengthMatchesDensePolylines) {
  std::mt19937 rng(testing::kSeed);
  for (int trial = 0; trial < 30; ++trial) {
    const BSplineCurve curve = randomContinuousCurve(rng, trial % 2 == 0);
    const ArcLengthTable table = arcLengthTable(curve);
    const PolylineReference polyline = polylineReference(curve, 4096);
    const double length = table.length();
    EXPECT_NEAR(length, polyline.richardson(), 1e-10 * length) << text(curve);
    // Chords are shorter than arcs (equal for order 2, a polyline); the error shrinks four-fold
    // as n doubles.
    if (curve.order == 2) continue;
    EXPECT_LT(polyline.coarse, polyline.fine) << text(curve);
    EXPECT_LT(polyline.fine, length) << text(curve);
    const double ratio = (length - polyline.coarse) / (length - polyline.fine);
    EXPECT_NEAR(ratio, 4.0, 0.05) << text(curve);
  }
}

TEST(ArcLength, NurbsAndBezierLengthsMatchDensePolylines) {
  std::mt19937 rng(testing::kSeed + 1);
  for (int trial = 0; trial < 20; ++trial) {
    const NurbsCurve curve = testing::randomNurbsCurve(rng, 2, 5, {trial % 2 == 0, 1, 0.3});
    const ArcLengthTable table = arcLengthTable(curve);
    const PolylineReference polyline = polylineReference(curve, 4096);
    EXPECT_NEAR(table.length(), polyline.richardson(), 1e-10 * table.length()) << text(curve);
    EXPECT_LE(polyline.fine, table.length() * (1 + 1e-15)) << text(curve);
  }
  for (int degree = 1; degree <= 8; ++degree) {
    const BezierCurve curve{testing::randomPoints(rng, degree + 1)};
    const ArcLengthTable table = arcLengthTable(curve);
    const PolylineReference polyline = polylineReference(curve, 8192);
    EXPECT_NEAR(table.length(), polyline.richardson(), 1e-10 * table.length())
        << "degree=" << degree << " points=" << text(curve.points);
  }
}

// s(t) along the curve against composite Simpson integration of the speed.
TEST(ArcLength, ArcLengthAtMatchesSimpsonIntegration) {
  std::mt19937 rng(testing::kSeed + 2);
  for (int trial = 0; trial < 30; ++trial) {
    const BSplineCurve curve = randomContinuousCurve(rng, trial % 2 == 0);
    const ArcLengthTable table = arcLengthTable(curve);
    const SimpsonReference<BSplineCurve> reference(curve, 2000);
    const double length = table.length();
    EXPECT_NEAR(length, reference.length(), 1e-9 * length) << text(curve);
    for (double t : testing::testParameters(rng, curve.knots, curve.order, 20))
      EXPECT_NEAR(table.arcLengthAt(t), reference.at(t), 1e-9 * length)
          << "t=" << t << " " << text(curve);
  }
}

TEST(ArcLength, NurbsArcLengthAtMatchesSimpsonIntegration) {
  std::mt19937 rng(testing::kSeed + 3);
  for (int trial = 0; trial < 20; ++trial) {
    const NurbsCurve curve = testing::randomNurbsCurve(rng, 2, 6, {trial % 2 == 0, 1, 0.3});
    const ArcLengthTable table = arcLengthTable(curve);
    const SimpsonReference<NurbsCurve> reference(curve, 2000);
    for (double t : testing::testParameters(rng, curve.knots, curve.order, 10))
      EXPECT_NEAR(table.arcLengthAt(t), reference.at(t), 1e-9 * table.length())
          << "t=" << t << " " << text(curve);
  }
}

// parameterAt inverts arcLengthAt, both ways round.
TEST(ArcLength, InverseRoundTrips) {
  std::mt19937 rng(testing::kSeed + 4);
  for (int trial = 0; trial < 100; ++trial) {
    const BSplineCurve curve = randomContinuousCurve(rng, trial % 2 == 0);
    const ArcLengthTable table = arcLengthTable(curve);
    const double length = table.length();
    const ParamRange domain = curve.domain();
    for (double t : testing::testParameters(rng, curve.knots, curve.order, 30)) {
      const double s = table.arcLengthAt(t);
      const double back = table.parameterAt(s);
      EXPECT_NEAR(back, t, 1e-10 * domain.length())
          << "t=" << t << " s=" << s << " " << text(curve);
      EXPECT_NEAR(table.arcLengthAt(back), s, 1e-12 * length)
          << "t=" << t << " s=" << s << " " << text(curve);
    }
    for (int j = 0; j < 30; ++j) {
      const double s = testing::uniform(rng, 0.0, length);
      const double t = table.parameterAt(s);
      EXPECT_GE(t, domain.begin);
      EXPECT_LE(t, domain.end);
      EXPECT_NEAR(table.arcLengthAt(t), s, 1e-12 * length) << "s=" << s << " " << text(curve);
    }
  }
}

TEST(ArcLength, MonotoneInBothDirections) {
  std::mt19937 rng(testing::kSeed + 5);
  for (int trial = 0; trial < 20; ++trial) {
    const BSplineCurve curve = randomContinuousCurve(rng, trial % 2 == 0);
    const ArcLengthTable table = arcLengthTable(curve);
    const ParamRange domain = curve.domain();
    double previousS = 0.0;
    double previousT = domain.begin;
    for (int j = 0; j <= 5000; ++j) {
      const double t = domain.begin + domain.length() * j / 5000.0;
      const double s = table.arcLengthAt(t);
      EXPECT_GE(s, previousS) << "t=" << t << " " << text(curve);
      previousS = s;
      const double u = table.parameterAt(table.length() * j / 5000.0);
      EXPECT_GE(u, previousT) << "j=" << j << " " << text(curve);
      previousT = u;
    }
  }
}

TEST(ArcLength, EndsAndClamping) {
  std::mt19937 rng(testing::kSeed + 6);
  for (int trial = 0; trial < 50; ++trial) {
    const BSplineCurve curve = randomContinuousCurve(rng, trial % 2 == 0);
    const ArcLengthTable table = arcLengthTable(curve);
    const ParamRange domain = curve.domain();
    EXPECT_EQ(table.begin(), domain.begin);
    EXPECT_EQ(table.end(), domain.end);
    EXPECT_GE(table.pieceCount(), 2 * (breakpointsOf(curve).size() - 1));
    EXPECT_EQ(table.arcLengthAt(domain.begin), 0.0);
    EXPECT_EQ(table.arcLengthAt(domain.end), table.length());
    EXPECT_EQ(table.arcLengthAt(domain.begin - 1.0), 0.0);
    EXPECT_EQ(table.arcLengthAt(domain.end + 1.0), table.length());
    EXPECT_EQ(table.parameterAt(0.0), domain.begin);
    EXPECT_EQ(table.parameterAt(table.length()), domain.end);
    EXPECT_EQ(table.parameterAt(-5.0), domain.begin);
    EXPECT_EQ(table.parameterAt(2.0 * table.length()), domain.end);
  }
}

// The table keeps its own copy of the curve.
TEST(ArcLength, TableOutlivesTheCurve) {
  std::mt19937 rng(testing::kSeed + 7);
  auto curve = std::make_unique<BSplineCurve>(randomContinuousCurve(rng, true));
  const ArcLengthTable table = arcLengthTable(*curve);
  const double mid = 0.5 * (curve->domain().begin + curve->domain().end);
  const double before = table.arcLengthAt(mid);
  for (glm::dvec3& p : curve->points) p *= 2.0;
  EXPECT_EQ(table.arcLengthAt(mid), before);
  curve.reset();
  EXPECT_EQ(table.arcLengthAt(mid), before);
}

// --- Degenerate motion
// -----------------------------------------------------------------------------

// Where the curve stands still over an interval, parameterAt gives the first parameter.
TEST(ArcLength, StationaryIntervalMapsToItsStart) {
  // Order 2 through P0, P1, P1, P2: the curve rests at P1 for t in [1, 2].
  const glm::dvec3 p0(0, 0, 0), p1(3, 4, 0), p2(3, 4, 2);
  const BSplineCurve curve{2, {0, 0, 1, 2, 3, 3}, {p0, p1, p1, p2}};
  const ArcLengthTable table = arcLengthTable(curve);
  EXPECT_NEAR(table.length(), 7.0, 1e-14);
  EXPECT_NEAR(table.arcLengthAt(1.5), 5.0, 1e-14);
  EXPECT_NEAR(table.arcLengthAt(2.0), 5.0, 1e-14);
  EXPECT_NEAR(table.parameterAt(table.arcLengthAt(1.5)), 1.0, 1e-14);
  EXPECT_NEAR(table.parameterAt(5.0), 1.0, 1e-14);
  EXPECT_NEAR(table.parameterAt(6.0), 2.5, 1e-14);
}

// A cubic with four equal control points in a row rests over a whole span, where the computed
// speed is rounding noise (about 1e-15) rather than exactly zero. The table must still be built
// quickly, with few pieces, and be as accurate as elsewhere.
TEST(ArcLength, StationarySpanOfACubicWithRoundingNoise) {
  const glm::dvec3 rest(1.5, -2.0, 3.25);
  const std::vector<glm::dvec3> points{{0, 0, 0}, {1, 2, 0}, rest,      rest,
                                       rest,      rest,      {4, 1, 2}, {6, 0, 0}};
  const BSplineCurve curve{4, standardKnots(8, 4), points};  // rests on span [2, 3]
  ASSERT_LE(glm::length(evaluate(curve, 2.5) - rest), 1e-14);
  const ArcLengthTable table = arcLengthTable(curve);
  EXPECT_LT(table.pieceCount(), 2000u);
  const PolylineReference polyline = polylineReference(curve, 4096);
  EXPECT_NEAR(table.length(), polyline.richardson(), 1e-10 * table.length());
  EXPECT_NEAR(table.arcLengthAt(2.5), table.arcLengthAt(2.0), 1e-13 * table.length());
  EXPECT_NEAR(table.arcLengthAt(3.0), table.arcLengthAt(2.0), 1e-13 * table.length());
  EXPECT_NEAR(table.parameterAt(table.arcLengthAt(2.0)), 2.0, 1e-9);
}

// A curve that does not move has length zero (up to rounding noise in its speed), and the
// table is built quickly.
TEST(ArcLength, ConstantCurveHasZeroLength) {
  for (int order = 1; order <= 6; ++order) {
    const BSplineCurve point{order, standardKnots(order + 3, order),
                             std::vector<glm::dvec3>(order + 3, glm::dvec3(1, 2, 3))};
    const ArcLengthTable table = arcLengthTable(point);
    EXPECT_LT(table.pieceCount(), 100000u) << "order=" << order;
    EXPECT_LE(table.length(), 1e-12) << "order=" << order;
    EXPECT_LE(table.arcLengthAt(1.0), 1e-12) << "order=" << order;
    EXPECT_EQ(table.parameterAt(0.0), 0.0) << "order=" << order;
    const ParamRange domain = point.domain();
    const double t = table.parameterAt(1.0);
    EXPECT_GE(t, domain.begin) << "order=" << order;
    EXPECT_LE(t, domain.end) << "order=" << order;
  }
  // Exactly zero speed (a point at the origin) gives exactly zero.
  const BSplineCurve origin{3, standardKnots(4, 3), std::vector<glm::dvec3>(4, glm::dvec3(0.0))};
  const ArcLengthTable table = arcLengthTable(origin);
  EXPECT_EQ(table.length(), 0.0);
  EXPECT_EQ(table.parameterAt(0.0), 0.0);
}

// s integrates the speed: at a jump (interior knot of multiplicity m) nothing is added.
TEST(ArcLength, JumpsAreNotCounted) {
  // Order 2 with knot 1 doubled: segment P0-P1 on [0, 1], then P2-P3 on [1, 2].
  const glm::dvec3 p0(0, 0, 0), p1(1, 0, 0), p2(10, 10, 10), p3(10, 12, 10);
  const BSplineCurve curve{2, {0, 0, 1, 1, 2, 2}, {p0, p1, p2, p3}};
  ASSERT_FALSE(curveProblem(curve));
  const ArcLengthTable table = arcLengthTable(curve);
  EXPECT_NEAR(table.length(), 3.0, 1e-14);
  EXPECT_NEAR(table.arcLengthAt(1.0), 1.0, 1e-14);
  EXPECT_NEAR(table.arcLengthAt(1.5), 2.0, 1e-14);
}

// --- The table on its own
// ------------------------------------------------------------------------------

TEST(ArcLengthTable, AnalyticSpeeds) {
  {
    const ArcLengthTable table([](double) { return 2.0; }, {1.0, 4.0});
    EXPECT_NEAR(table.length(), 6.0, 1e-14);
    EXPECT_NEAR(table.arcLengthAt(2.5), 3.0, 1e-14);
    EXPECT_NEAR(table.parameterAt(3.0), 2.5, 1e-14);
  }
  {
    // s = t^3 / 3 on [0, 2], with an interior breakpoint.
    const ArcLengthTable table([](double t) { return t * t; }, {0.0, 0.5, 2.0});
    EXPECT_NEAR(table.length(), 8.0 / 3.0, 1e-14);
    for (int j = 0; j <= 40; ++j) {
      const double t = j / 20.0;
      EXPECT_NEAR(table.arcLengthAt(t), t * t * t / 3.0, 1e-14) << "t=" << t;
      if (t > 0) {
        EXPECT_NEAR(table.parameterAt(t * t * t / 3.0), t, 1e-13) << "t=" << t;
      }
    }
  }
  {
    // A speed that is not smooth inside a piece: adaptive splitting handles it.
    const ArcLengthTable table([](double t) { return 1.0 + std::abs(t - 0.3); }, {0.0, 1.0});
    const double exact = 1.0 + 0.5 * (0.09 + 0.49);
    EXPECT_NEAR(table.length(), exact, 1e-9 * exact);
    EXPECT_NEAR(table.arcLengthAt(0.3), 0.3 + 0.045, 1e-9 * exact);
  }
  {
    // sqrt(t): an infinite derivative at the start.
    const ArcLengthTable table([](double t) { return std::sqrt(t); }, {0.0, 1.0});
    EXPECT_NEAR(table.length(), 2.0 / 3.0, 1e-9);
    EXPECT_NEAR(table.arcLengthAt(0.25), 2.0 / 3.0 * 0.125, 1e-9);
    EXPECT_NEAR(table.parameterAt(2.0 / 3.0 * 0.125), 0.25, 1e-9);
  }
}

}  // namespace
}  // namespace flypath::spline
