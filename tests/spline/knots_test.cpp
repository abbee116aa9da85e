#include "spline/knots.h"

#include <gtest/gtest.h>

namespace flypath::spline {
namespace {

// The seed's example: 8 points, m = 4.
TEST(StandardKnots, SeedExample) {
  EXPECT_EQ(standardKnots(8, 4), (KnotVector{0, 0, 0, 0, 1, 2, 3, 4, 5, 5, 5, 5}));
}

}  // namespace
}  // namespace flypath::spline
