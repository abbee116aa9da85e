#include "plot/nice_ticks.h"

#include <cmath>

#include <gtest/gtest.h>

namespace flypath::plot {
namespace {

TEST(NiceTicks, StepsAreOneTwoOrFiveTimesAPowerOfTen) {
  for (double span : {0.013, 0.7, 1.0, 3.3, 9.99, 17.0, 240.0, 1e6}) {
    for (int target : {2, 5, 8, 13}) {
      const Ticks t = niceTicks(0.0, span, target);
      const double mantissa = t.step / std::pow(10.0, std::floor(std::log10(t.step) + 1e-12));
      EXPECT_TRUE(std::abs(mantissa - 1.0) < 1e-9 || std::abs(mantissa - 2.0) < 1e-9 ||
                  std::abs(mantissa - 5.0) < 1e-9)
          << "span " << span << " target " << target << " step " << t.step;
      // At most about the target count (the step rounds up), never zero.
      EXPECT_LE(static_cast<int>(t.values.size()), target + 1) << span << " " << target;
      EXPECT_GE(t.values.size(), 1u);
    }
  }
}

TEST(NiceTicks, ValuesAreTheMultiplesInsideTheRange) {
  const Ticks t = niceTicks(-3.2, 11.7, 6);
  EXPECT_DOUBLE_EQ(t.step, 5.0);  // 14.9 / 6 = 2.48 -> 5
  ASSERT_EQ(t.values.size(), 3u);
  EXPECT_DOUBLE_EQ(t.values[0], 0.0);
  EXPECT_DOUBLE_EQ(t.values[1], 5.0);
  EXPECT_DOUBLE_EQ(t.values[2], 10.0);
  // Both ends are included when they are multiples.
  const Ticks ends = niceTicks(0.0, 1.0, 5);
  EXPECT_DOUBLE_EQ(ends.step, 0.2);
  ASSERT_EQ(ends.values.size(), 6u);
  EXPECT_NEAR(ends.values.back(), 1.0, 1e-12);
}

TEST(NiceTicks, EmptyRangeGivesTicksAroundIt) {
  const Ticks t = niceTicks(4.0, 4.0, 4);
  ASSERT_FALSE(t.values.empty());
  EXPECT_LE(t.values.front(), 4.0);
  EXPECT_GE(t.values.back(), 4.0);
}

TEST(NiceTicks, IntegerSteps) {
  EXPECT_EQ(niceIntegerStep(0.3), 1);
  EXPECT_EQ(niceIntegerStep(1.0), 1);
  EXPECT_EQ(niceIntegerStep(1.5), 2);
  EXPECT_EQ(niceIntegerStep(12.0), 20);
  EXPECT_EQ(niceIntegerStep(20.0), 20);
  EXPECT_EQ(niceIntegerStep(37.0), 50);
}

TEST(NiceTicks, LabelsHaveTheDecimalsTheStepNeeds) {
  EXPECT_EQ(tickLabel(20.0, 10.0), "20");
  EXPECT_EQ(tickLabel(0.25, 0.05), "0.25");
  EXPECT_EQ(tickLabel(0.4, 0.2), "0.4");
  EXPECT_EQ(tickLabel(-1e-17, 0.5), "0.0");
  EXPECT_EQ(tickLabel(-1e-17, 1.0), "0");
}

}  // namespace
}  // namespace flypath::plot
