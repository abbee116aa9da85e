#include "plot/projection.h"

#include <cmath>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

namespace flypath::plot {
namespace {

void expectPixel(const glm::dvec2& actual, double x, double y, const char* what) {
  EXPECT_NEAR(actual.x, x, 1e-9) << what;
  EXPECT_NEAR(actual.y, y, 1e-9) << what;
}

TEST(OrthoView, AxesForEachUpAxis) {
  // z up: top (x, y), front (x, z), side (y, z).
  EXPECT_EQ(orthoView(OrthoViewKind::Top, 2).horizontalAxis, 0);
  EXPECT_EQ(orthoView(OrthoViewKind::Top, 2).verticalAxis, 1);
  EXPECT_EQ(orthoView(OrthoViewKind::Front, 2).horizontalAxis, 0);
  EXPECT_EQ(orthoView(OrthoViewKind::Front, 2).verticalAxis, 2);
  EXPECT_EQ(orthoView(OrthoViewKind::Side, 2).horizontalAxis, 1);
  EXPECT_EQ(orthoView(OrthoViewKind::Side, 2).verticalAxis, 2);
  // y up: (a, b, k) = (z, x, y) is right-handed: top shows z across and x up the page.
  EXPECT_EQ(orthoView(OrthoViewKind::Top, 1).horizontalAxis, 2);
  EXPECT_EQ(orthoView(OrthoViewKind::Top, 1).verticalAxis, 0);
  EXPECT_EQ(orthoView(OrthoViewKind::Front, 1).verticalAxis, 1);
  EXPECT_EQ(orthoView(OrthoViewKind::Side, 1).horizontalAxis, 0);
  // Every view of every up axis: the two axes differ, and the top view is right-handed
  // seen from above (horizontal x vertical = up).
  for (int up = 0; up < 3; ++up) {
    for (OrthoViewKind kind : {OrthoViewKind::Top, OrthoViewKind::Front, OrthoViewKind::Side}) {
      const OrthoView v = orthoView(kind, up);
      EXPECT_NE(v.horizontalAxis, v.verticalAxis);
    }
    const OrthoView top = orthoView(OrthoViewKind::Top, up);
    glm::dvec3 h(0.0), v(0.0);
    h[top.horizontalAxis] = 1.0;
    v[top.verticalAxis] = 1.0;
    EXPECT_EQ(glm::cross(h, v)[up], 1.0) << "up axis " << up;
  }
  EXPECT_EQ(dominantAxis({0.1, 0.2, 0.9}), 2);
  EXPECT_EQ(dominantAxis({0.0, -1.0, 0.2}), 1);
  EXPECT_EQ(dominantAxis({3.0, 0.0, 0.0}), 0);
}

TEST(OrthoMapping, KnownPointsLandOnHandComputedPixels) {
  // A 400 x 300 panel at (100, 50), 20 pixels per unit, world (2, 1) at its centre (300, 200).
  OrthoMapping m;
  m.view = orthoView(OrthoViewKind::Front, 2);  // x across, z up
  m.panel = {100.0, 50.0, 400.0, 300.0};
  m.worldCentre = {2.0, 1.0};
  m.pixelsPerUnit = 20.0;
  expectPixel(m.toPixel({2.0, 99.0, 1.0}), 300.0, 200.0, "the centre (y is the depth)");
  expectPixel(m.toPixel({3.0, 0.0, 1.0}), 320.0, 200.0, "one unit along +x is 20 px right");
  expectPixel(m.toPixel({2.0, 0.0, 2.5}), 300.0, 170.0, "1.5 units up is 30 px up");
  expectPixel(m.toPixel({-8.0, 0.0, 8.5}), 100.0, 50.0, "the top-left corner");
  expectPixel(m.toPixel({12.0, 0.0, -6.5}), 500.0, 350.0, "the bottom-right corner");
  const glm::dvec2 back = m.toWorld({320.0, 170.0});
  EXPECT_NEAR(back.x, 3.0, 1e-12);
  EXPECT_NEAR(back.y, 2.5, 1e-12);
  EXPECT_NEAR(m.horizontalRange().x, -8.0, 1e-12);
  EXPECT_NEAR(m.horizontalRange().y, 12.0, 1e-12);
  EXPECT_NEAR(m.verticalRange().x, -6.5, 1e-12);
  EXPECT_NEAR(m.verticalRange().y, 8.5, 1e-12);
}

TEST(OrthoMapping, FitKeepsEqualAspectAndTheLimitingSide) {
  const OrthoView top = orthoView(OrthoViewKind::Top, 2);
  Bounds3 b;
  b.add({0.0, 0.0, 0.0});
  b.add({10.0, 2.0, 1.0});
  // 10 x 2 units into 220 x 120 pixels less 10 on each side: 200 / 10 = 20 < 100 / 2 = 50.
  EXPECT_DOUBLE_EQ(fitPixelsPerUnit(top, {0.0, 0.0, 220.0, 120.0}, b, 10.0), 20.0);
  // Tall panel: the height limits.
  EXPECT_DOUBLE_EQ(fitPixelsPerUnit(top, {0.0, 0.0, 2020.0, 50.0}, b, 10.0), 15.0);
  // A single point: any scale, not infinity.
  Bounds3 point;
  point.add({1.0, 1.0, 1.0});
  EXPECT_DOUBLE_EQ(fitPixelsPerUnit(top, {0.0, 0.0, 100.0, 100.0}, point, 10.0), 1.0);
}

TEST(PerspectiveMapping, PinholeProjectionByHand) {
  // Eye at the origin looking along +y, z up, right = +x; focal 100 px; panel centre (200, 150).
  PerspectiveMapping m;
  m.panel = {0.0, 0.0, 400.0, 300.0};
  m.eye = {0.0, 0.0, 0.0};
  m.forward = {0.0, 1.0, 0.0};
  m.right = {1.0, 0.0, 0.0};
  m.up = {0.0, 0.0, 1.0};
  m.focalPixels = 100.0;
  expectPixel(*m.toPixel({0.0, 5.0, 0.0}), 200.0, 150.0, "on the axis");
  expectPixel(*m.toPixel({1.0, 4.0, 0.0}), 225.0, 150.0, "x = 100 * 1/4 to the right");
  expectPixel(*m.toPixel({0.0, 2.0, -1.0}), 200.0, 200.0, "z = -1 at depth 2 is 50 px down");
  EXPECT_FALSE(m.toPixel({0.0, -1.0, 0.0})) << "behind the camera";
  EXPECT_FALSE(m.toPixel({1.0, 0.0, 0.0})) << "in the camera's plane";
  EXPECT_DOUBLE_EQ(m.depth({3.0, 7.0, -2.0}), 7.0);
}

TEST(PerspectiveMapping, FittedViewShowsTheWholeBoundsFromFrontRightAbove) {
  Bounds3 b;
  b.add({-5.0, 2.0, 0.0});
  b.add({15.0, 9.0, 4.0});
  const PixelRect panel{50.0, 80.0, 600.0, 400.0};
  const PerspectiveMapping m = fitPerspective(b, 2, panel);
  // The centre of the bounds is at the centre of the panel.
  const glm::dvec2 c = *m.toPixel(b.centre());
  EXPECT_NEAR(c.x, panel.centre().x, 1e-9);
  EXPECT_NEAR(c.y, panel.centre().y, 1e-9);
  // The eye is in front (-y), to the right (+x) and above (+z); the basis is orthonormal and
  // the world's up stays up on screen.
  EXPECT_LT(m.eye.y, b.lo.y);
  EXPECT_GT(m.eye.x, b.centre().x);
  EXPECT_GT(m.eye.z, b.hi.z);
  EXPECT_NEAR(glm::dot(m.forward, m.right), 0.0, 1e-12);
  EXPECT_NEAR(glm::dot(m.forward, m.up), 0.0, 1e-12);
  EXPECT_NEAR(glm::length(m.up), 1.0, 1e-12);
  EXPECT_GT(m.up.z, 0.0);
  // Every corner is in front of the camera and inside the panel.
  for (int k = 0; k < 8; ++k) {
    const glm::dvec3 corner(k & 1 ? b.hi.x : b.lo.x, k & 2 ? b.hi.y : b.lo.y,
                            k & 4 ? b.hi.z : b.lo.z);
    const auto p = m.toPixel(corner);
    ASSERT_TRUE(p) << "corner " << k;
    EXPECT_TRUE(panel.contains(*p)) << "corner " << k << " at " << p->x << ", " << p->y;
  }
  // Higher points are higher on screen (smaller y).
  EXPECT_LT(m.toPixel({5.0, 5.0, 4.0})->y, m.toPixel({5.0, 5.0, 0.0})->y);
}

}  // namespace
}  // namespace flypath::plot
