#include "plot/scene_raster.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace flypath::plot {
namespace {

// Whether the point is inside or on the triangle, by barycentric signs (independent of the
// raster's edge functions' orientation handling).
bool inside(const glm::dvec2& p, const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
  auto cross = [](glm::dvec2 u, glm::dvec2 v) { return u.x * v.y - u.y * v.x; };
  const double d1 = cross(b - a, p - a), d2 = cross(c - b, p - b), d3 = cross(a - c, p - c);
  return (d1 >= 0 && d2 >= 0 && d3 >= 0) || (d1 <= 0 && d2 <= 0 && d3 <= 0);
}

TEST(SceneRaster, ATrianglePaintsExactlyThePixelCentresInsideIt) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> coordinate(-5.0, 45.0);
  for (int trial = 0; trial < 200; ++trial) {
    SceneRaster raster(40, 30);
    const glm::dvec2 corners[3] = {{coordinate(random), coordinate(random)},
                                   {coordinate(random), coordinate(random)},
                                   {coordinate(random), coordinate(random)}};
    const double keys[3] = {1, 1, 1};
    raster.fill(corners, keys, 3, glm::dvec3(0.5));
    for (int y = 0; y < 30; ++y)
      for (int x = 0; x < 40; ++x) {
        const bool painted = raster.argb(x, y) != 0u;
        EXPECT_EQ(painted, inside({x + 0.5, y + 0.5}, corners[0], corners[1], corners[2]))
            << "trial " << trial << " pixel " << x << ", " << y;
      }
  }
}

TEST(SceneRaster, TheNearerSurfaceShowsWhateverTheOrder) {
  // Two crossing quads: A's key runs 0 -> 2 from left to right, B's is 1 everywhere, so A
  // shows on the left half and B on the right, painted in either order.
  const glm::dvec2 quad[4] = {{0, 0}, {20, 0}, {20, 10}, {0, 10}};
  const double ramp[4] = {0, 2, 2, 0};
  const double flat[4] = {1, 1, 1, 1};
  for (int order = 0; order < 2; ++order) {
    SceneRaster raster(20, 10);
    if (order == 0) raster.fill(quad, ramp, 4, glm::dvec3(1, 0, 0));
    raster.fill(quad, flat, 4, glm::dvec3(0, 0, 1));
    if (order == 1) raster.fill(quad, ramp, 4, glm::dvec3(1, 0, 0));
    for (int y = 0; y < 10; ++y)
      for (int x = 0; x < 20; ++x)
        EXPECT_EQ(raster.argb(x, y), x < 10 ? 0xffff0000u : 0xff0000ffu)
            << "order " << order << " pixel " << x << ", " << y;
  }
}

TEST(SceneRaster, NeighboursSharingAnEdgeLeaveNoGap) {
  SceneRaster raster(32, 32);
  const glm::dvec2 a[3] = {{0.3, 0.7}, {31.6, 2.1}, {5.2, 31.9}};
  const glm::dvec2 b[3] = {{31.6, 2.1}, {31.9, 31.4}, {5.2, 31.9}};
  const double keys[3] = {0, 0, 0};
  raster.fill(a, keys, 3, glm::dvec3(1));
  raster.fill(b, keys, 3, glm::dvec3(1));
  // Every pixel centre inside the union is painted.
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      const glm::dvec2 p(x + 0.5, y + 0.5);
      if (inside(p, a[0], a[1], a[2]) || inside(p, b[0], b[1], b[2])) {
        EXPECT_NE(raster.argb(x, y), 0u) << x << ", " << y;
      }
    }
  // Degenerate polygons paint nothing.
  SceneRaster empty(8, 8);
  const glm::dvec2 line[3] = {{0, 0}, {4, 4}, {8, 8}};
  empty.fill(line, keys, 3, glm::dvec3(1));
  for (std::uint32_t p : empty.pixels()) EXPECT_EQ(p, 0u);
}

}  // namespace
}  // namespace flypath::plot
