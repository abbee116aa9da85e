#include "plot/plot_layout.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

namespace flypath::plot {
namespace {

Bounds3 box(glm::dvec3 lo, glm::dvec3 hi) {
  Bounds3 b;
  b.add(lo);
  b.add(hi);
  return b;
}

bool overlap(const PixelRect& a, const PixelRect& b) {
  return a.x < b.right() && b.x < a.right() && a.y < b.bottom() && b.y < a.bottom();
}

TEST(PlotLayout, PanelsFitThePictureWithoutOverlapping) {
  for (const auto& [w, h] : {std::pair{1600, 1200}, std::pair{960, 720}, std::pair{3000, 900}}) {
    const PathPlotLayout layout =
        layoutPathPlot(w, h, box({0, 0, 0}, {10, 5, 2}), worldFrameFor({0, 0, 1}));
    const PixelRect picture{0.0, 0.0, double(w), double(h)};
    std::vector<PixelRect> rects = {
        layout.title,          layout.legend,         layout.ortho[0].panel,
        layout.ortho[1].panel, layout.ortho[2].panel, layout.perspective.panel,
        layout.colorBar,       layout.speedChart,     layout.curvatureChart};
    for (size_t i = 0; i < rects.size(); ++i) {
      EXPECT_GT(rects[i].width, 0.0) << w << "x" << h << " rect " << i;
      EXPECT_GT(rects[i].height, 0.0) << w << "x" << h << " rect " << i;
      EXPECT_TRUE(picture.contains({rects[i].x, rects[i].y}) &&
                  picture.contains({rects[i].right(), rects[i].bottom()}))
          << w << "x" << h << " rect " << i;
      for (size_t j = 0; j < i; ++j)
        EXPECT_FALSE(overlap(rects[i], rects[j])) << w << "x" << h << " rects " << i << ", " << j;
    }
  }
}

TEST(PlotLayout, ViewsAreArrangedAsInAThirdAngleDrawing) {
  const PathPlotLayout layout =
      layoutPathPlot(1600, 1200, box({0, 0, 0}, {10, 5, 2}), worldFrameFor({0, 0, 1}));
  const OrthoMapping& top = layout.ortho[0];
  const OrthoMapping& front = layout.ortho[1];
  const OrthoMapping& side = layout.ortho[2];
  EXPECT_EQ(top.view.kind, OrthoViewKind::Top);
  EXPECT_EQ(front.view.kind, OrthoViewKind::Front);
  EXPECT_EQ(side.view.kind, OrthoViewKind::Side);
  // Top above front, side to the right of front, perspective to the right of top.
  EXPECT_LT(top.panel.bottom(), front.panel.y);
  EXPECT_DOUBLE_EQ(top.panel.x, front.panel.x);
  EXPECT_LT(front.panel.right(), side.panel.x);
  EXPECT_DOUBLE_EQ(front.panel.y, side.panel.y);
  EXPECT_LT(top.panel.right(), layout.perspective.panel.x);
  // The strip charts under the views, speed above curvature, as wide as both columns.
  EXPECT_LT(front.panel.bottom(), layout.speedChart.y);
  EXPECT_LT(layout.speedChart.bottom(), layout.curvatureChart.y);
  EXPECT_NEAR(layout.speedChart.right(), side.panel.right(), 1e-9);
}

TEST(PlotLayout, KnownWorldPointsMapIntoEachPanelAtEqualAspect) {
  const Bounds3 bounds = box({-2, 1, 0}, {8, 6, 3});
  const PathPlotLayout layout = layoutPathPlot(1600, 1200, bounds, worldFrameFor({0, 0, 1}));
  const glm::dvec3 c = bounds.centre();
  for (const OrthoMapping& m : layout.ortho) {
    // The centre of the bounds at the centre of the panel.
    const glm::dvec2 p = m.toPixel(c);
    EXPECT_NEAR(p.x, m.panel.centre().x, 1e-9) << m.view.name;
    EXPECT_NEAR(p.y, m.panel.centre().y, 1e-9) << m.view.name;
    // One unit along the horizontal axis and one along the vertical axis are the same number
    // of pixels (equal aspect), to the right and up.
    const glm::dvec3 h = c + m.view.horizontal.vector();
    const glm::dvec3 v = c + m.view.vertical.vector();
    const glm::dvec2 ph = m.toPixel(h) - p;
    const glm::dvec2 pv = m.toPixel(v) - p;
    EXPECT_NEAR(ph.x, -pv.y, 1e-9) << m.view.name;
    EXPECT_GT(ph.x, 0.0);
    EXPECT_NEAR(ph.y, 0.0, 1e-12);
    EXPECT_NEAR(pv.x, 0.0, 1e-12);
    // Every corner of the bounds inside the panel (within the padding of 12 pixels).
    for (int k = 0; k < 8; ++k) {
      const glm::dvec3 corner(k & 1 ? bounds.hi.x : bounds.lo.x, k & 2 ? bounds.hi.y : bounds.lo.y,
                              k & 4 ? bounds.hi.z : bounds.lo.z);
      const glm::dvec2 q = m.toPixel(corner);
      EXPECT_TRUE(m.panel.inset(12.0 - 1e-9).contains(q)) << m.view.name << " corner " << k;
    }
  }
  // One scale for all three views: the largest at which each fits, by hand. The bounds are
  // 10 x 5 x 3; each panel fits (w - 24) / extent across and (h - 24) / extent up.
  const auto fit = [](const PixelRect& r, double across, double up) {
    return std::min((r.width - 24.0) / across, (r.height - 24.0) / up);
  };
  const double scale =
      std::min({fit(layout.ortho[0].panel, 10.0, 5.0), fit(layout.ortho[1].panel, 10.0, 3.0),
                fit(layout.ortho[2].panel, 5.0, 3.0)});
  for (const OrthoMapping& m : layout.ortho) EXPECT_NEAR(m.pixelsPerUnit, scale, 1e-12);
  // So a point lines up across the views: the same column in top and front, the same row in
  // front and side.
  for (const glm::dvec3& p :
       {glm::dvec3(-2, 1, 0), glm::dvec3(7.5, 3.25, 2.0), glm::dvec3(0, 6, 3)}) {
    EXPECT_NEAR(layout.ortho[0].toPixel(p).x, layout.ortho[1].toPixel(p).x, 1e-9);
    EXPECT_NEAR(layout.ortho[1].toPixel(p).y, layout.ortho[2].toPixel(p).y, 1e-9);
  }
  // The front view: x = 8, z = 3 (the top-right corner of the bounds) by hand.
  const OrthoMapping& front = layout.ortho[1];
  const double s = front.pixelsPerUnit;
  EXPECT_DOUBLE_EQ(s, scale);
  const glm::dvec2 q = front.toPixel({8.0, 0.0, 3.0});
  EXPECT_NEAR(q.x, front.panel.centre().x + s * (8.0 - 3.0), 1e-9);
  EXPECT_NEAR(q.y, front.panel.centre().y - s * (3.0 - 1.5), 1e-9);
}

TEST(PlotViewBounds, PadsThePathAndTakesInNearbyObjectsOnly) {
  const Bounds3 path = box({0, 0, 0}, {10, 10, 0});  // flat in z
  const Bounds3 alone = plotViewBounds(path, {});
  // 6% of the largest extent (10) on every side; z is first widened to 5% of it.
  EXPECT_NEAR(alone.lo.x, -0.6, 1e-12);
  EXPECT_NEAR(alone.hi.y, 10.6, 1e-12);
  EXPECT_NEAR(alone.lo.z, -0.25 - 0.6, 1e-12);
  EXPECT_NEAR(alone.hi.z, 0.25 + 0.6, 1e-12);

  // A house next to the path is taken in whole.
  const Bounds3 house = box({12, 2, 0}, {16, 6, 5});
  const Bounds3 withHouse = plotViewBounds(path, {house});
  EXPECT_NEAR(withHouse.hi.x, 16.0, 1e-12);
  EXPECT_NEAR(withHouse.hi.z, 5.0, 1e-12);
  // A ground plane 1000 across does not shrink the path to a dot.
  const Bounds3 ground = box({-500, -500, -0.1}, {500, 500, 0});
  const Bounds3 withGround = plotViewBounds(path, {ground});
  EXPECT_NEAR(withGround.lo.x, alone.lo.x, 1e-12);
  EXPECT_NEAR(withGround.hi.x, alone.hi.x, 1e-12);
  // A tower of ordinary size far away is clipped to the path's extent beyond the padding.
  const Bounds3 tower = box({20, 20, 0}, {25, 25, 20});
  const Bounds3 withTower = plotViewBounds(path, {tower});
  EXPECT_NEAR(withTower.hi.x, 10.6 + 10.0, 1e-12);
  EXPECT_NEAR(withTower.hi.z, 0.85 + 10.0, 1e-12);
  // An empty object is ignored.
  EXPECT_NEAR(plotViewBounds(path, {Bounds3{}}).hi.x, alone.hi.x, 1e-12);
}

}  // namespace
}  // namespace flypath::plot
