#include "plot/plot_layout.h"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>

namespace flypath::plot {

namespace {

// Room around each panel's frame for its title (above), tick labels (left, below) and axis
// names.
constexpr double kMargin = 16.0;
constexpr double kPanelTop = 22.0;
constexpr double kPanelLeft = 54.0;
constexpr double kPanelBottom = 36.0;
constexpr double kPanelRight = 10.0;
constexpr double kTitleHeight = 52.0;
constexpr double kLegendHeight = 36.0;  // one row, or two of smaller text
constexpr double kColorBarColumn = 86.0;
// The views' contents stay this many pixels inside their frames.
constexpr double kViewPadding = 12.0;

PixelRect panelIn(const PixelRect& cell) {
  return {cell.x + kPanelLeft, cell.y + kPanelTop, cell.width - kPanelLeft - kPanelRight,
          cell.height - kPanelTop - kPanelBottom};
}

}  // namespace

PathPlotLayout layoutPathPlot(int width, int height, const Bounds3& viewBounds,
                              const WorldFrame& frame) {
  PathPlotLayout layout;
  layout.width = width;
  layout.height = height;
  layout.viewBounds = viewBounds;
  layout.frame = frame;
  const double w = width;
  const double h = height;
  layout.title = {kMargin, kMargin, w - 2.0 * kMargin, kTitleHeight};
  layout.legend = {kMargin, layout.title.bottom(), w - 2.0 * kMargin, kLegendHeight};

  // Two strip charts at the bottom, a fifth of the height between them.
  const double stripsHeight = std::clamp(0.22 * h, 200.0, 340.0);
  const double contentRight = w - kMargin - kColorBarColumn;
  const double stripsTop = h - kMargin - stripsHeight;
  const PixelRect strips{kMargin, stripsTop, contentRight - kMargin, stripsHeight};
  // The speed chart shares the time axis of the curvature chart below it, so it needs no room
  // for time labels underneath.
  const double chartW = strips.width - kPanelLeft - kPanelRight;
  const double chartH = 0.5 * (strips.height - 2.0 * kPanelTop - 10.0 - kPanelBottom);
  layout.speedChart = {strips.x + kPanelLeft, strips.y + kPanelTop, chartW, chartH};
  layout.curvatureChart = {strips.x + kPanelLeft, layout.speedChart.bottom() + 10.0 + kPanelTop,
                           chartW, chartH};

  // The 2 x 2 grid of views.
  const double gridTop = layout.legend.bottom() + 4.0;
  const double gridBottom = stripsTop - 6.0;
  const double cellW = 0.5 * (contentRight - kMargin);
  const double gridH = gridBottom - gridTop;
  // The rows share the height so that the shared scale is as large as it can be: the top row
  // shows the extent along b, the bottom row the extent along up, so with scale s they need
  // eb s and eu s plus their overheads. A flat path gets a low bottom row instead of two
  // half-empty ones; the top row keeps 40 to 75% (the perspective view shares it).
  const double overhead = kPanelTop + kPanelBottom + 2.0 * kViewPadding;
  const double across = cellW - kPanelLeft - kPanelRight - 2.0 * kViewPadding;
  const auto extentAlong = [&](const SignedAxis& axis) {
    return std::max(std::abs(axis.of(viewBounds.hi) - axis.of(viewBounds.lo)), 1e-12);
  };
  const double ea = extentAlong(frame.a), eb = extentAlong(frame.b), eu = extentAlong(frame.up);
  const double scaleFit =
      std::min({across / ea, across / eb, (gridH - 2.0 * overhead) / (eb + eu)});
  const double spare = std::max(0.0, gridH - 2.0 * overhead - (eb + eu) * scaleFit);
  const double topH =
      std::clamp(eb * scaleFit + overhead + 0.5 * spare, 0.40 * gridH, 0.75 * gridH);
  const PixelRect topPanel = panelIn({kMargin, gridTop, cellW, topH});
  const PixelRect perspectivePanel = panelIn({kMargin + cellW, gridTop, cellW, topH});
  const PixelRect frontPanel = panelIn({kMargin, gridTop + topH, cellW, gridH - topH});
  const PixelRect sidePanel = panelIn({kMargin + cellW, gridTop + topH, cellW, gridH - topH});

  const std::array<OrthoView, 3> views = {orthoView(OrthoViewKind::Top, frame),
                                          orthoView(OrthoViewKind::Front, frame),
                                          orthoView(OrthoViewKind::Side, frame)};
  const std::array<PixelRect, 3> panels = {topPanel, frontPanel, sidePanel};
  double scale = 1e300;
  for (int k = 0; k < 3; ++k)
    scale = std::min(scale, fitPixelsPerUnit(views[k], panels[k], viewBounds, kViewPadding));
  for (int k = 0; k < 3; ++k) {
    const auto [lo, hi] = projectedBounds(views[k], viewBounds);
    layout.ortho[k].view = views[k];
    layout.ortho[k].panel = panels[k];
    layout.ortho[k].pixelsPerUnit = scale;
    layout.ortho[k].viewCentre = 0.5 * (lo + hi);
  }
  layout.perspective = fitPerspective(viewBounds, frame, perspectivePanel);

  layout.colorBar = {contentRight + 14.0, topPanel.y, 16.0, frontPanel.bottom() - topPanel.y};
  return layout;
}

Bounds3 plotViewBounds(const Bounds3& pathBounds, const std::vector<Bounds3>& objectBounds) {
  Bounds3 padded = pathBounds;
  if (padded.empty()) padded.add(glm::dvec3(0.0));
  const glm::dvec3 extent = padded.extent();
  double largest = std::max({extent.x, extent.y, extent.z});
  if (!(largest > 0.0)) largest = 1.0;  // a single point
  for (int axis = 0; axis < 3; ++axis) {
    const double minimum = 0.05 * largest;
    if (extent[axis] < minimum) {
      const double grow = 0.5 * (minimum - extent[axis]);
      padded.lo[axis] -= grow;
      padded.hi[axis] += grow;
    }
  }
  padded.lo -= glm::dvec3(0.06 * largest);
  padded.hi += glm::dvec3(0.06 * largest);

  Bounds3 limit = padded;
  limit.lo -= glm::dvec3(largest);
  limit.hi += glm::dvec3(largest);
  Bounds3 view = padded;
  for (const Bounds3& object : objectBounds) {
    if (object.empty()) continue;
    const glm::dvec3 e = object.extent();
    if (std::max({e.x, e.y, e.z}) > 3.0 * largest) continue;  // a ground plane, a sky dome
    Bounds3 clipped;
    clipped.lo = glm::max(object.lo, limit.lo);
    clipped.hi = glm::min(object.hi, limit.hi);
    view.add(clipped);  // empty (ignored) when the object lies wholly outside the limit
  }
  return view;
}

}  // namespace flypath::plot
