// The monotone cubic (spline/monotone_cubic.h) against SciPy's PchipInterpolator
// (reference/monotone_cubic_reference.txt), and its properties: exact at the data, no
// overshoot, C1, periodic slopes.

#include "spline/monotone_cubic.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

namespace flypath::spline {
namespace {

struct PchipCase {
  std::string name;
  std::vector<double> x, y;
  std::vector<std::array<double, 3>> samples;
};

std::vector<PchipCase> readPchipReference() {
  std::ifstream file(FLYPATH_SOURCE_DIR "/tests/spline/reference/monotone_cubic_reference.txt");
  std::vector<PchipCase> cases;
  std::string line;
  while (std::getline(file, line)) {
    std::istringstream in(line);
    std::string word;
    in >> word;
    double v;
    if (word == "case") {
      cases.emplace_back();
      in >> cases.back().name;
    } else if (word == "x") {
      while (in >> v) cases.back().x.push_back(v);
    } else if (word == "y") {
      while (in >> v) cases.back().y.push_back(v);
    } else if (word == "sample") {
      std::array<double, 3> s{};
      in >> s[0] >> s[1] >> s[2];
      cases.back().samples.push_back(s);
    }
  }
  return cases;
}

TEST(MonotoneCubic, EqualsScipysPchip) {
  const std::vector<PchipCase> cases = readPchipReference();
  ASSERT_EQ(cases.size(), 5u) << "monotone_cubic_reference.txt missing or changed";
  for (const PchipCase& c : cases) {
    const MonotoneCubic f(c.x, c.y);
    const double scale =
        *std::max_element(c.y.begin(), c.y.end()) - *std::min_element(c.y.begin(), c.y.end());
    for (const auto& [x, value, slope] : c.samples) {
      EXPECT_NEAR(f.value(x), value, 1e-13 * scale) << c.name << " x=" << x;
      EXPECT_NEAR(f.slope(x), slope, 1e-12 * std::max(1.0, std::abs(slope)) * scale)
          << c.name << " x=" << x;
    }
  }
}

TEST(MonotoneCubic, ExactAtTheDataNoOvershootContinuousSlopeHeldOutside) {
  const std::vector<double> x = {0, 1, 1.2, 4, 4.1, 7};
  const std::vector<double> y = {50, 50, 20, 20, 35, 90};
  const MonotoneCubic f(x, y);
  for (size_t k = 0; k < x.size(); ++k) EXPECT_EQ(f.value(x[k]), y[k]) << "k=" << k;
  for (size_t k = 0; k + 1 < x.size(); ++k) {
    const double lo = std::min(y[k], y[k + 1]), hi = std::max(y[k], y[k + 1]);
    for (int i = 0; i <= 100; ++i) {
      const double at = x[k] + (x[k + 1] - x[k]) * i / 100;
      EXPECT_GE(f.value(at), lo - 1e-12) << "x=" << at;
      EXPECT_LE(f.value(at), hi + 1e-12) << "x=" << at;
    }
  }
  for (size_t k = 1; k + 1 < x.size(); ++k)
    EXPECT_NEAR(f.slope(x[k] - 1e-12), f.slope(x[k] + 1e-12), 1e-7) << "k=" << k;
  EXPECT_EQ(f.value(-3), 50);
  EXPECT_EQ(f.value(9), 90);
  EXPECT_EQ(f.slope(9), 0.0);
}

TEST(MonotoneCubic, PeriodicSlopesAgreeAcrossTheSeam) {
  // Arc length over time around a loop of length 30, travelled in 6 s.
  const std::vector<double> t = {0, 1, 3, 6};
  const std::vector<double> s = {0, 4, 20, 30};
  const MonotoneCubic f(t, s, true);
  EXPECT_EQ(f.slopes().front(), f.slopes().back());
  // The slope at the seam is the interior formula between the last and the first secants.
  const double m0 = 10.0 / 3.0, m1 = 4.0;  // (30-20)/3, (4-0)/1
  const double h0 = 3.0, h1 = 1.0;
  const double w1 = 2 * h1 + h0, w2 = h1 + 2 * h0;
  EXPECT_NEAR(f.slopes().front(), (w1 + w2) / (w1 / m0 + w2 / m1), 1e-15);
}

}  // namespace
}  // namespace flypath::spline
