// flypath against SciPy's BSpline, an independent implementation: values, first and second
// derivatives of B-spline and NURBS curves, and basis functions, read from
// tests/spline/reference/bspline_reference.txt (written by generate_reference.py in the same
// folder, which documents the format and the convention handling).

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "spline/basis.h"
#include "spline/bspline_curve.h"
#include "spline_test_support.h"

namespace flypath::spline {
namespace {

using testing::text;

struct Sample {
  double t = 0;
  glm::dvec3 derivatives[3];  // P, P', P''
};

struct BasisSample {
  int k = 0;
  double t = 0;
  double value = 0;
  double derivative = 0;
};

struct ReferenceCase {
  std::string name;
  bool rational = false;
  NurbsCurve curve;  // weights all 1 for B-spline cases
  std::vector<Sample> samples;
  std::vector<BasisSample> basis;

  BSplineCurve polynomial() const { return {curve.order, curve.knots, curve.points}; }
};

std::string referencePath() {
  return std::string(FLYPATH_SOURCE_DIR) + "/tests/spline/reference/bspline_reference.txt";
}

// Reads the whole file; a malformed line fails the calling test with its line number.
std::vector<ReferenceCase> readReference(std::string& error) {
  std::ifstream file(referencePath());
  if (!file) {
    error = "cannot open " + referencePath();
    return {};
  }
  std::vector<ReferenceCase> cases;
  std::string line;
  int lineNumber = 0;
  auto fail = [&](const std::string& what) {
    error = referencePath() + ":" + std::to_string(lineNumber) + ": " + what + ": " + line;
    return std::vector<ReferenceCase>{};
  };
  auto readVec3 = [](std::istringstream& in) {
    glm::dvec3 p;
    in >> p.x >> p.y >> p.z;
    return p;
  };
  while (std::getline(file, line)) {
    ++lineNumber;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream in(line);
    std::string key;
    in >> key;
    if (key == "case") {
      cases.emplace_back();
      in >> cases.back().name;
      continue;
    }
    if (cases.empty()) return fail("record before the first case");
    ReferenceCase& c = cases.back();
    if (key == "kind") {
      std::string kind;
      in >> kind;
      if (kind != "bspline" && kind != "nurbs") return fail("unknown kind");
      c.rational = kind == "nurbs";
    } else if (key == "order") {
      in >> c.curve.order;
    } else if (key == "knots") {
      size_t count = 0;
      in >> count;
      c.curve.knots.resize(count);
      for (double& t : c.curve.knots) in >> t;
    } else if (key == "points") {
      size_t count = 0;
      in >> count;
      c.curve.points.reserve(count);
      c.curve.weights.assign(count, 1.0);
    } else if (key == "p") {
      c.curve.points.push_back(readVec3(in));
    } else if (key == "weights") {
      size_t count = 0;
      in >> count;
      c.curve.weights.resize(count);
      for (double& w : c.curve.weights) in >> w;
    } else if (key == "samples" || key == "basis") {
      // Counts; checked against the records at "end".
    } else if (key == "s") {
      Sample s;
      in >> s.t;
      for (glm::dvec3& d : s.derivatives) d = readVec3(in);
      c.samples.push_back(s);
    } else if (key == "b") {
      BasisSample b;
      in >> b.k >> b.t >> b.value >> b.derivative;
      c.basis.push_back(b);
    } else if (key == "end") {
      if (c.samples.empty() || c.basis.empty()) return fail("case without samples");
    } else {
      return fail("unknown record '" + key + "'");
    }
    if (in.fail()) return fail("malformed record");
  }
  return cases;
}

const std::vector<ReferenceCase>& referenceCases() {
  static std::string error;
  static const std::vector<ReferenceCase> cases = readReference(error);
  if (!error.empty()) ADD_FAILURE() << error;
  return cases;
}

// Tolerances are relative to the scale of the quantity: control points for positions, the
// largest reference value of each derivative for derivatives.
double scaleOf(const ReferenceCase& c, int derivative) {
  double scale = testing::maxNorm(c.curve.points);
  for (const Sample& s : c.samples) scale = std::max(scale, glm::length(s.derivatives[derivative]));
  return scale;
}

constexpr double kTolerance = 1e-12;

TEST(ScipyReference, FileHasTheExpectedCases) {
  const std::vector<ReferenceCase>& cases = referenceCases();
  ASSERT_EQ(cases.size(), 19u);
  int rational = 0;
  std::vector<int> orders;
  for (const ReferenceCase& c : cases) {
    EXPECT_FALSE(curveProblem(c.curve)) << c.name << ": " << curveProblem(c.curve).value_or("");
    EXPECT_GE(c.samples.size(), 30u) << c.name;
    EXPECT_GE(c.basis.size(), 30u) << c.name;
    rational += c.rational;
    orders.push_back(c.curve.order);
  }
  EXPECT_EQ(rational, 5);
  for (int order = 1; order <= 6; ++order)
    EXPECT_NE(std::find(orders.begin(), orders.end(), order), orders.end()) << "order " << order;
}

TEST(ScipyReference, CurveValuesAndDerivatives) {
  for (const ReferenceCase& c : referenceCases()) {
    const double scale[3] = {scaleOf(c, 0), scaleOf(c, 1), scaleOf(c, 2)};
    for (const Sample& s : c.samples) {
      const CurveDerivatives d =
          c.rational ? evaluateDerivatives(c.curve, s.t) : evaluateDerivatives(c.polynomial(), s.t);
      const glm::dvec3 got[3] = {d.position, d.first, d.second};
      for (int j = 0; j < 3; ++j)
        EXPECT_LE(glm::length(got[j] - s.derivatives[j]), kTolerance * scale[j])
            << c.name << ": derivative " << j << " at t=" << s.t << " got " << text(got[j])
            << " SciPy " << text(s.derivatives[j]);
      const glm::dvec3 position =
          c.rational ? evaluate(c.curve, s.t) : evaluate(c.polynomial(), s.t);
      EXPECT_LE(glm::length(position - s.derivatives[0]), kTolerance * scale[0])
          << c.name << ": evaluate at t=" << s.t;
    }
  }
}

TEST(ScipyReference, DerivativesUpToMatches) {
  for (const ReferenceCase& c : referenceCases()) {
    const double scale[3] = {scaleOf(c, 0), scaleOf(c, 1), scaleOf(c, 2)};
    for (const Sample& s : c.samples) {
      const std::vector<glm::dvec3> got =
          c.rational ? derivativesUpTo(c.curve, s.t, 2) : derivativesUpTo(c.polynomial(), s.t, 2);
      for (int j = 0; j < 3; ++j)
        EXPECT_LE(glm::length(got[j] - s.derivatives[j]), kTolerance * scale[j])
            << c.name << ": derivative " << j << " at t=" << s.t;
    }
  }
}

// Sequential evaluation with a span hint, as a path samples the curve.
TEST(ScipyReference, SequentialEvaluationWithSpanHint) {
  for (const ReferenceCase& c : referenceCases()) {
    const double scale = scaleOf(c, 1);
    int hint = -1;
    for (const Sample& s : c.samples) {
      const CurveDerivatives d = c.rational ? evaluateDerivatives(c.curve, s.t, 1, &hint)
                                            : evaluateDerivatives(c.polynomial(), s.t, 1, &hint);
      EXPECT_LE(glm::length(d.first - s.derivatives[1]), kTolerance * scale)
          << c.name << ": t=" << s.t;
    }
  }
}

TEST(ScipyReference, BasisFunctions) {
  for (const ReferenceCase& c : referenceCases()) {
    double derivativeScale = 1.0;
    for (const BasisSample& b : c.basis)
      derivativeScale = std::max(derivativeScale, std::abs(b.derivative));
    const KnotVector& knots = c.curve.knots;
    const int m = c.curve.order;
    for (const BasisSample& b : c.basis) {
      EXPECT_NEAR(basisFunction(knots, b.k, m, b.t), b.value, kTolerance)
          << c.name << ": N_{" << b.k << "," << m << "}(" << b.t << ")";
      EXPECT_NEAR(basisFunctionDerivative(knots, b.k, m, b.t), b.derivative,
                  kTolerance * derivativeScale)
          << c.name << ": N'_{" << b.k << "," << m << "}(" << b.t << ")";
      // The span kernels: the value from the span that holds t, zero off it.
      const int span = findSpan(knots, m, b.t);
      double ders[2 * kMaxOrder];
      basisFunctionDerivatives(knots, span, m, b.t, 1, ders);
      const int i = b.k - (span - m + 1);
      const bool active = i >= 0 && i < m;
      EXPECT_NEAR(active ? ders[i] : 0.0, b.value, kTolerance)
          << c.name << ": span kernel N_{" << b.k << "," << m << "}(" << b.t << ")";
      EXPECT_NEAR(active ? ders[kMaxOrder + i] : 0.0, b.derivative, kTolerance * derivativeScale)
          << c.name << ": span kernel N'_{" << b.k << "," << m << "}(" << b.t << ")";
    }
  }
}

}  // namespace
}  // namespace flypath::spline
