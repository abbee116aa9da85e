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

TEST(WorldFrame, UpIsTheClosestSignedAxisAndTheFrameIsRightHanded) {
  // z up: (x, y, z).
  WorldFrame z = worldFrameFor({0.1, 0.2, 0.9});
  EXPECT_EQ(z.a.name(), "x");
  EXPECT_EQ(z.b.name(), "y");
  EXPECT_EQ(z.up.name(), "z");
  // y up: (x, -z, y), so the front view (a right, up up) is x right, y up, looking along -z.
  WorldFrame y = worldFrameFor({0.0, 1.0, 0.2});
  EXPECT_EQ(y.a.name(), "x");
  EXPECT_EQ(y.b.name(), "-z");
  EXPECT_EQ(y.up.name(), "y");
  // Upside down: -z up.
  WorldFrame down = worldFrameFor({0.0, 0.1, -2.0});
  EXPECT_EQ(down.up.name(), "-z");
  EXPECT_EQ(down.a.name(), "x");
  EXPECT_EQ(down.b.name(), "-y");
  EXPECT_EQ(worldFrameFor({3.0, 0.0, 0.0}).a.name(), "y");
  for (const glm::dvec3& up : {glm::dvec3(0, 0, 1), glm::dvec3(0, 1, 0), glm::dvec3(1, 0, 0),
                               glm::dvec3(0, 0, -1), glm::dvec3(0, -1, 0), glm::dvec3(-1, 0, 0)}) {
    const WorldFrame f = worldFrameFor(up);
    EXPECT_EQ(glm::cross(f.a.vector(), f.b.vector()), f.up.vector());
    EXPECT_EQ(f.up.vector(), up);
    EXPECT_EQ(f.point(1.0, 2.0, 3.0), f.a.vector() + 2.0 * f.b.vector() + 3.0 * f.up.vector());
  }
}

TEST(OrthoView, AxesOfEachViewForZUpAndYUp) {
  const WorldFrame z = worldFrameFor({0, 0, 1});
  const OrthoView top = orthoView(OrthoViewKind::Top, z);
  const OrthoView front = orthoView(OrthoViewKind::Front, z);
  const OrthoView side = orthoView(OrthoViewKind::Side, z);
  EXPECT_EQ(top.horizontal.name() + top.vertical.name(), "xy");
  EXPECT_EQ(top.towardViewer.name(), "z") << "top looks down";
  EXPECT_EQ(front.horizontal.name() + front.vertical.name(), "xz");
  EXPECT_EQ(front.towardViewer.name(), "-y") << "front looks along +y";
  EXPECT_EQ(side.horizontal.name() + side.vertical.name(), "yz");
  EXPECT_EQ(side.towardViewer.name(), "x") << "side looks along -x";
  // y up: front shows x right and y up, looking along -z (from +z); top looks down -y.
  const WorldFrame y = worldFrameFor({0, 1, 0});
  const OrthoView yFront = orthoView(OrthoViewKind::Front, y);
  EXPECT_EQ(yFront.horizontal.name() + yFront.vertical.name(), "xy");
  EXPECT_EQ(yFront.towardViewer.name(), "z");
  EXPECT_EQ(orthoView(OrthoViewKind::Top, y).towardViewer.name(), "y");
  // Every view: right x up = toward the viewer (a right-handed screen).
  for (OrthoViewKind kind : {OrthoViewKind::Top, OrthoViewKind::Front, OrthoViewKind::Side}) {
    const OrthoView v = orthoView(kind, y);
    EXPECT_EQ(glm::cross(v.horizontal.vector(), v.vertical.vector()), v.towardViewer.vector());
  }
}

TEST(OrthoMapping, KnownPointsLandOnHandComputedPixels) {
  // A 400 x 300 panel at (100, 50), 20 pixels per unit, world (2, 1) at its centre (300, 200).
  OrthoMapping m;
  m.view = orthoView(OrthoViewKind::Front, worldFrameFor({0, 0, 1}));  // x across, z up
  m.panel = {100.0, 50.0, 400.0, 300.0};
  m.viewCentre = {2.0, 1.0};
  m.pixelsPerUnit = 20.0;
  expectPixel(m.toPixel({2.0, 99.0, 1.0}), 300.0, 200.0, "the centre (y is the depth)");
  expectPixel(m.toPixel({3.0, 0.0, 1.0}), 320.0, 200.0, "one unit along +x is 20 px right");
  expectPixel(m.toPixel({2.0, 0.0, 2.5}), 300.0, 170.0, "1.5 units up is 30 px up");
  expectPixel(m.toPixel({-8.0, 0.0, 8.5}), 100.0, 50.0, "the top-left corner");
  expectPixel(m.toPixel({12.0, 0.0, -6.5}), 500.0, 350.0, "the bottom-right corner");
  EXPECT_NEAR(m.horizontalRange().x, -8.0, 1e-12);
  EXPECT_NEAR(m.horizontalRange().y, 12.0, 1e-12);
  EXPECT_NEAR(m.verticalRange().x, -6.5, 1e-12);
  EXPECT_NEAR(m.verticalRange().y, 8.5, 1e-12);
}

TEST(OrthoMapping, FitKeepsEqualAspectAndTheLimitingSide) {
  const OrthoView top = orthoView(OrthoViewKind::Top, worldFrameFor({0, 0, 1}));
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

TEST(OrthoMapping, NegativeUpFlipsTheVerticalAxis) {
  // -z up: in the front view a point with a lower z is higher on the page.
  OrthoMapping m;
  m.view = orthoView(OrthoViewKind::Front, worldFrameFor({0, 0, -1}));
  m.panel = {0.0, 0.0, 200.0, 200.0};
  m.pixelsPerUnit = 10.0;
  EXPECT_LT(m.toPixel({0.0, 0.0, -1.0}).y, m.toPixel({0.0, 0.0, 1.0}).y);
  expectPixel(m.toPixel({0.0, 0.0, -1.0}), 100.0, 90.0, "z = -1 is 1 unit up");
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
  const PerspectiveMapping m = fitPerspective(b, worldFrameFor({0, 0, 1}), panel);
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
