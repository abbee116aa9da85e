// Global interpolation (spline/interpolation.h), the banded solver and knot insertion behind
// it: SciPy's solve of the same systems (reference/interpolation_reference.txt), exactness at
// the points, tangents, closed curves' seams by finite differences, and a 1,000-point system.

#include "spline/interpolation.h"

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "spline/banded_system.h"
#include "spline/knot_insertion.h"
#include "spline_test_support.h"

namespace flypath::spline {
namespace {

using testing::text;

struct ReferenceCase {
  std::string name;
  InterpolationInput input;
  std::vector<double> knots;
  std::vector<std::pair<double, glm::dvec3>> samples;
};

std::vector<double> numbers(std::istringstream& in) {
  std::vector<double> values;
  double x;
  while (in >> x) values.push_back(x);
  return values;
}

std::vector<ReferenceCase> readReference() {
  std::ifstream file(std::string(FLYPATH_SOURCE_DIR) +
                     "/tests/spline/reference/interpolation_reference.txt");
  std::vector<ReferenceCase> cases;
  std::string line;
  std::optional<glm::dvec3> start, end;
  while (std::getline(file, line)) {
    std::istringstream in(line);
    std::string word;
    in >> word;
    if (word == "case") {
      cases.emplace_back();
      in >> cases.back().name;
      start.reset();
      end.reset();
    } else if (word == "order") {
      in >> cases.back().input.order;
    } else if (word == "parameterization") {
      std::string kind;
      in >> kind;
      cases.back().input.parameterization = kind == "uniform" ? Parameterization::Uniform
                                            : kind == "chord" ? Parameterization::Chord
                                                              : Parameterization::Centripetal;
    } else if (word == "points") {
      const std::vector<double> v = numbers(in);
      for (size_t i = 0; i + 2 < v.size(); i += 3)
        cases.back().input.points.emplace_back(v[i], v[i + 1], v[i + 2]);
    } else if (word == "start_tangent" || word == "end_tangent") {
      const std::vector<double> v = numbers(in);
      if (v.size() == 3) (word == "start_tangent" ? start : end) = glm::dvec3(v[0], v[1], v[2]);
    } else if (word == "knots") {
      cases.back().knots = numbers(in);
    } else if (word == "sample") {
      const std::vector<double> v = numbers(in);
      cases.back().samples.push_back({v[0], glm::dvec3(v[1], v[2], v[3])});
    } else if (word == "end") {
      InterpolationInput& input = cases.back().input;
      if (start) input.tangents.push_back({0, *start});
      if (end) input.tangents.push_back({static_cast<int>(input.points.size()) - 1, *end});
    }
  }
  return cases;
}

double extent(const std::vector<glm::dvec3>& points) {
  glm::dvec3 lo = points.front(), hi = points.front();
  for (const glm::dvec3& p : points) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  return glm::length(hi - lo);
}

TEST(Interpolation, MatchesScipysSolveWithTheSameKnots) {
  const std::vector<ReferenceCase> cases = readReference();
  ASSERT_EQ(cases.size(), 19u) << "interpolation_reference.txt missing or changed";
  for (const ReferenceCase& c : cases) {
    ASSERT_FALSE(interpolationProblem(c.input)) << c.name;
    const Interpolant result = interpolate(c.input);
    ASSERT_EQ(result.curve.knots.size(), c.knots.size()) << c.name;
    for (size_t k = 0; k < c.knots.size(); ++k)
      EXPECT_NEAR(result.curve.knots[k], c.knots[k], 1e-12 * c.knots.back())
          << c.name << " knot " << k;
    const double scale = extent(c.input.points);
    for (const auto& [t, expected] : c.samples) {
      const glm::dvec3 got = evaluate(result.curve, t);
      EXPECT_LT(glm::length(got - expected), 1e-12 * scale)
          << c.name << " t=" << t << " got " << text(got) << " SciPy " << text(expected);
    }
  }
}

std::vector<glm::dvec3> randomPoints(int count, unsigned seed, double scale = 10.0) {
  std::mt19937 rng(seed);
  std::vector<glm::dvec3> points;
  for (int i = 0; i < count; ++i)
    points.emplace_back(testing::uniform(rng, -scale, scale), testing::uniform(rng, -scale, scale),
                        testing::uniform(rng, -scale, scale));
  return points;
}

// Passes through every point at its parameter, to 1e-12 of the points' extent.
void expectThroughPoints(const InterpolationInput& input, const Interpolant& result,
                         const std::string& what) {
  const double scale = extent(input.points);
  ASSERT_EQ(result.parameters.size(), input.points.size() + (input.closed ? 1 : 0)) << what;
  for (size_t k = 0; k < input.points.size(); ++k) {
    const glm::dvec3 got = evaluate(result.curve, result.parameters[k]);
    EXPECT_LT(glm::length(got - input.points[k]), 1e-12 * scale)
        << what << " point " << k << " got " << text(got) << " want " << text(input.points[k]);
  }
  if (input.closed) {
    const glm::dvec3 back = evaluate(result.curve, result.parameters.back());
    EXPECT_LT(glm::length(back - input.points.front()), 1e-12 * scale) << what << " return";
  }
  for (size_t k = 1; k < result.parameters.size(); ++k)
    EXPECT_LT(result.parameters[k - 1], result.parameters[k]) << what;
  EXPECT_EQ(result.parameters.front(), result.curve.domain().begin) << what;
  EXPECT_EQ(result.parameters.back(), result.curve.domain().end) << what;
}

TEST(Interpolation, PassesThroughEveryPointForEveryParameterizationOpenAndClosed) {
  for (const bool closed : {false, true})
    for (const Parameterization kind :
         {Parameterization::Uniform, Parameterization::Chord, Parameterization::Centripetal})
      for (const int order : {2, 3, 4, 5, 6})
        for (const int count : {3, 4, 7, 20}) {
          if (order > count) continue;
          InterpolationInput input;
          input.points = randomPoints(count, 1000u * order + count);
          input.order = order;
          input.parameterization = kind;
          input.closed = closed;
          const std::string what = std::string(closed ? "closed " : "open ") +
                                   parameterizationName(kind) + " m=" + std::to_string(order) +
                                   " n=" + std::to_string(count);
          ASSERT_FALSE(interpolationProblem(input)) << what;
          expectThroughPoints(input, interpolate(input), what);
        }
}

TEST(Interpolation, DomainIsThePolygonLengthAndChordParametersAreTheChords) {
  InterpolationInput input;
  input.points = {glm::dvec3(0, 0, 0), glm::dvec3(3, 4, 0), glm::dvec3(3, 4, 12)};
  input.parameterization = Parameterization::Chord;
  input.order = 3;
  const Interpolant open = interpolate(input);
  EXPECT_DOUBLE_EQ(open.parameters[1], 5.0);
  EXPECT_DOUBLE_EQ(open.parameters[2], 17.0);
  input.parameterization = Parameterization::Centripetal;
  const Interpolant centripetal = interpolate(input);
  // sqrt(5) : sqrt(12) scaled to 17.
  EXPECT_NEAR(centripetal.parameters[1], 17.0 * std::sqrt(5.0) / (std::sqrt(5.0) + std::sqrt(12.0)),
              1e-13);
  input.closed = true;
  input.parameterization = Parameterization::Uniform;
  const Interpolant loop = interpolate(input);
  EXPECT_DOUBLE_EQ(loop.parameters.back(), 30.0);  // 5 + 12 + 13
  EXPECT_NEAR(loop.parameters[1], 10.0, 1e-13);
}

// Derivatives of a closed curve at its two ends, which must agree up to order m-2.
TEST(Interpolation, ClosedCurvesAreSmoothAcrossTheSeamByFiniteDifferences) {
  for (const int order : {3, 4, 5})
    for (const Parameterization kind : {Parameterization::Chord, Parameterization::Centripetal}) {
      InterpolationInput input;
      input.points = randomPoints(9, 77u + order);
      input.order = order;
      input.parameterization = kind;
      input.closed = true;
      const Interpolant result = interpolate(input);
      const double period = result.parameters.back();
      const double h = 1e-4 * period;
      // Wrap-around evaluation: the curve continued periodically.
      auto at = [&](double t) {
        t = std::fmod(t, period);
        if (t < 0) t += period;
        return evaluate(result.curve, t);
      };
      const std::string what = "m=" + std::to_string(order) + " " + parameterizationName(kind);
      const std::vector<glm::dvec3> start = derivativesUpTo(result.curve, 0.0, order - 2);
      const std::vector<glm::dvec3> end = derivativesUpTo(result.curve, period, order - 2);
      const double scale = extent(input.points);
      // Central differences straddling the seam equal the one-sided derivatives at both ends.
      const glm::dvec3 first = (at(h) - at(-h)) / (2 * h);
      EXPECT_LT(glm::length(first - start[1]), 1e-5 * glm::length(start[1])) << what;
      EXPECT_LT(glm::length(start[1] - end[1]), 1e-9 * glm::length(start[1])) << what;
      if (order >= 4) {
        const glm::dvec3 second = (at(h) - 2.0 * at(0.0) + at(-h)) / (h * h);
        EXPECT_LT(glm::length(second - start[2]), 1e-4 * glm::length(start[2])) << what;
        EXPECT_LT(glm::length(start[2] - end[2]), 1e-7 * glm::length(start[2])) << what;
      }
      EXPECT_LT(glm::length(start[0] - end[0]), 1e-12 * scale) << what;
    }
}

TEST(Interpolation, TangentsAreMetAtTheirPointsOpenAndClosed) {
  for (const bool closed : {false, true}) {
    InterpolationInput input;
    input.points = randomPoints(8, 5u);
    input.closed = closed;
    input.tangents = {
        {0, glm::dvec3(2, 0, 0)}, {3, glm::dvec3(0, -1, 1)}, {7, glm::dvec3(1, 1, 1)}};
    ASSERT_FALSE(interpolationProblem(input));
    const Interpolant result = interpolate(input);
    expectThroughPoints(input, result, closed ? "closed" : "open");
    for (const auto& [index, tangent] : input.tangents) {
      const glm::dvec3 got = evaluateDerivatives(result.curve, result.parameters[index], 1).first;
      EXPECT_LT(glm::length(got - tangent), 1e-10 * glm::length(tangent))
          << (closed ? "closed" : "open") << " point " << index << " got " << text(got);
    }
  }
}

TEST(Interpolation, AThousandWaypointsSolveBandedAndExactly) {
  InterpolationInput input;
  // A winding flight: a smooth random walk, so the system is large but well posed.
  std::mt19937 rng(12);
  glm::dvec3 p(0.0);
  glm::dvec3 heading(1, 0, 0);
  for (int i = 0; i < 1000; ++i) {
    input.points.push_back(p);
    heading = glm::normalize(heading + 0.4 * glm::dvec3(testing::uniform(rng, -1, 1),
                                                        testing::uniform(rng, -1, 1),
                                                        testing::uniform(rng, -0.3, 0.3)));
    p += testing::uniform(rng, 0.5, 3.0) * heading;
  }
  for (const bool closed : {false, true}) {
    input.closed = closed;
    const Interpolant result = interpolate(input);
    // Closed: N periodic points plus m-1 for clamping, plus one where Q_0 is not a knot.
    if (closed)
      EXPECT_TRUE(result.curve.points.size() == 1003u || result.curve.points.size() == 1004u)
          << result.curve.points.size();
    else
      EXPECT_EQ(result.curve.points.size(), 1000u);
    expectThroughPoints(input, result, closed ? "closed 1000" : "open 1000");
  }
}

TEST(Interpolation, ProblemsNameWhatIsWrongAndWhere) {
  using Where = InterpolationProblem::Where;
  InterpolationInput input;
  input.points = {glm::dvec3(0, 0, 0)};
  auto problem = interpolationProblem(input);
  ASSERT_TRUE(problem);
  EXPECT_EQ(problem->where, Where::Points);
  EXPECT_EQ(problem->message, "an interpolating curve needs at least 2 points, got 1");

  input.points = {glm::dvec3(0, 0, 0), glm::dvec3(1, 0, 0), glm::dvec3(1, 0, 0)};
  problem = interpolationProblem(input);
  ASSERT_TRUE(problem);
  EXPECT_EQ(problem->where, Where::Point);
  EXPECT_EQ(problem->index, 2);
  EXPECT_EQ(problem->message,
            "points 1 and 2 are equal; consecutive waypoints must differ (the curve would have "
            "to stop or turn back there)");

  input.points = {glm::dvec3(0, 0, 0), glm::dvec3(1, 0, 0), glm::dvec3(1, 1, 0)};
  input.order = 4;
  problem = interpolationProblem(input);
  ASSERT_TRUE(problem);
  EXPECT_EQ(problem->where, Where::Order);
  EXPECT_EQ(problem->message,
            "order 4 is too high for 3 points; the order can be at most the number of points, "
            "here 3");

  input.closed = true;
  input.order = 3;
  input.points.push_back(glm::dvec3(0, 0, 0));
  problem = interpolationProblem(input);
  ASSERT_TRUE(problem);
  EXPECT_EQ(problem->index, 3);
  EXPECT_EQ(problem->message,
            "the last point repeats the first; a closed curve returns to its first point by "
            "itself, so leave the last one out");

  input.points.pop_back();
  input.tangents = {{5, glm::dvec3(1, 0, 0)}};
  problem = interpolationProblem(input);
  ASSERT_TRUE(problem);
  EXPECT_EQ(problem->where, Where::Tangent);
  EXPECT_EQ(problem->message, "tangent index 5 is not a point; the points are numbered 0 to 2");
  input.tangents = {{1, glm::dvec3(0, 0, 0)}};
  problem = interpolationProblem(input);
  ASSERT_TRUE(problem);
  EXPECT_EQ(problem->message, "the tangent at point 1 must be a finite, non-zero vector");
  input.tangents = {{1, glm::dvec3(1, 0, 0)}};
  input.order = 2;
  problem = interpolationProblem(input);
  ASSERT_TRUE(problem);
  EXPECT_EQ(problem->message,
            "tangents need order 3 or more (a polyline, order 2, has no tangent to set)");
  input.tangents.clear();
  input.points = {glm::dvec3(0, 0, 0), glm::dvec3(1, 0, 0)};
  problem = interpolationProblem(input);
  ASSERT_TRUE(problem);
  EXPECT_EQ(problem->message, "a closed interpolating curve needs at least 3 points, got 2");
}

TEST(KnotInsertion, KeepsTheCurveAndExtractSegmentClampsAPiece) {
  std::mt19937 rng(3);
  const BSplineCurve curve{4, uniformKnots(9, 4), randomPoints(9, 8u)};
  const ParamRange domain = curve.domain();
  for (const double u : {3.3, 4.0, 5.5}) {
    const BSplineCurve refined = insertKnot(curve, u, 3);
    for (int i = 0; i <= 50; ++i) {
      const double t = domain.begin + domain.length() * i / 50;
      EXPECT_LT(glm::length(evaluate(refined, t) - evaluate(curve, t)), 1e-12)
          << "u=" << u << " t=" << t;
    }
  }
  const BSplineCurve piece = extractSegment(curve, 3.7, 7.2);
  EXPECT_EQ(piece.domain().begin, 3.7);
  EXPECT_EQ(piece.domain().end, 7.2);
  EXPECT_FALSE(curveProblem(piece));
  for (int i = 0; i <= 40; ++i) {
    const double t = 3.7 + 3.5 * i / 40;
    EXPECT_LT(glm::length(evaluate(piece, t) - evaluate(curve, t)), 1e-12) << "t=" << t;
  }
}

TEST(BandedSystem, SolvesWithPivotingWhereTheDiagonalIsZero) {
  // [[0, 1, 0], [1, 0, 1], [0, 1, 1]] x = b, solution (1, 2, 3).
  BandedMatrix a(3, 1, 1);
  a.at(0, 1) = 1;
  a.at(1, 0) = 1;
  a.at(1, 2) = 1;
  a.at(2, 1) = 1;
  a.at(2, 2) = 1;
  std::vector<glm::dvec3> b = {glm::dvec3(2), glm::dvec3(4), glm::dvec3(5)};
  ASSERT_TRUE(solveBanded(a, b));
  EXPECT_NEAR(b[0].x, 1.0, 1e-15);
  EXPECT_NEAR(b[1].y, 2.0, 1e-15);
  EXPECT_NEAR(b[2].z, 3.0, 1e-15);
  BandedMatrix singular(2, 1, 1);
  singular.at(0, 0) = singular.at(0, 1) = singular.at(1, 0) = singular.at(1, 1) = 1;
  std::vector<glm::dvec3> c = {glm::dvec3(1), glm::dvec3(2)};
  EXPECT_FALSE(solveBanded(singular, c));
}

}  // namespace
}  // namespace flypath::spline
