#include "plot/colormap.h"

#include <cmath>

#include <gtest/gtest.h>

namespace flypath::plot {
namespace {

TEST(Colormap, AnchorsAreMatplotlibsViridis) {
  // matplotlib's viridis at 0, 0.5 and 1: #440154, #21918c, #fde725.
  const glm::dvec3 first = viridis(0.0) * 255.0;
  EXPECT_NEAR(first.x, 68.0, 1e-9);
  EXPECT_NEAR(first.y, 1.0, 1e-9);
  EXPECT_NEAR(first.z, 84.0, 1e-9);
  const glm::dvec3 middle = viridis(0.5) * 255.0;
  EXPECT_NEAR(middle.x, 0x21, 1e-9);
  EXPECT_NEAR(middle.y, 0x91, 1e-9);
  EXPECT_NEAR(middle.z, 0x8c, 1e-9);
  const glm::dvec3 last = viridis(1.0) * 255.0;
  EXPECT_NEAR(last.x, 253.0, 1e-9);
  EXPECT_NEAR(last.y, 231.0, 1e-9);
  EXPECT_NEAR(last.z, 37.0, 1e-9);
}

TEST(Colormap, ClampsAndInterpolates) {
  EXPECT_EQ(viridis(-3.0), viridis(0.0));
  EXPECT_EQ(viridis(7.0), viridis(1.0));
  EXPECT_EQ(viridis(std::nan("")), viridis(0.0));
  const glm::dvec3 mid = 0.5 * (viridis(0.0) + viridis(0.125));
  const glm::dvec3 half = viridis(0.0625);
  EXPECT_NEAR(half.x, mid.x, 1e-12);
  EXPECT_NEAR(half.y, mid.y, 1e-12);
  EXPECT_NEAR(half.z, mid.z, 1e-12);
}

TEST(Colormap, DistanceIsZeroOnTheScaleAndLargeForThePlotsOtherColours) {
  for (double x = 0.0; x <= 1.0; x += 0.01) EXPECT_LT(distanceToViridis(viridis(x) * 255.0), 1e-9);
  // White, black, greys, the gaze red, the up blue, orange, pink: none is curve-coloured.
  for (const glm::dvec3& c :
       {glm::dvec3(255, 255, 255), glm::dvec3(0, 0, 0), glm::dvec3(128, 128, 128),
        glm::dvec3(214, 38, 41), glm::dvec3(31, 120, 181), glm::dvec3(255, 128, 13),
        glm::dvec3(227, 120, 194)})
    EXPECT_GT(distanceToViridis(c), 30.0) << c.x << " " << c.y << " " << c.z;
}

}  // namespace
}  // namespace flypath::plot
