#include "plot/plot_panels.h"

#include <algorithm>
#include <cmath>

#include <cairo.h>
#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "plot/colormap.h"
#include "plot/draw_primitives.h"
#include "plot/nice_ticks.h"
#include "plot/path_layers.h"
#include "plot/plot_style.h"
#include "plot/scene_layer.h"

namespace flypath::plot {

namespace {

// The ticks of both axes of an orthographic panel: one step for both (the scale is the same
// both ways), about one tick per 70 pixels.
std::pair<Ticks, Ticks> orthoTicks(const OrthoMapping& m) {
  const glm::dvec2 hr = m.horizontalRange();
  const glm::dvec2 vr = m.verticalRange();
  const double span = std::max(hr.y - hr.x, vr.y - vr.x);
  const double pixels = std::max(m.panel.width, m.panel.height);
  const double step = niceTicks(0.0, span, std::max(2, static_cast<int>(pixels / 70.0))).step;
  return {ticksWithStep(hr.x, hr.y, step), ticksWithStep(vr.x, vr.y, step)};
}

void drawOrthoGrid(cairo_t* cr, const OrthoMapping& m, const Ticks& h, const Ticks& v) {
  const PixelRect& r = m.panel;
  for (double value : h.values)
    strokeLine(cr, {m.pixelX(value), r.y}, {m.pixelX(value), r.bottom()}, kGridLine, 1.0);
  for (double value : v.values)
    strokeLine(cr, {r.x, m.pixelY(value)}, {r.right(), m.pixelY(value)}, kGridLine, 1.0);
}

// Tick labels give world coordinates: along a negative axis (-z across, for a camera.up of
// -z) they decrease to the right or upward.
void drawOrthoTickLabels(cairo_t* cr, const OrthoMapping& m, const Ticks& h, const Ticks& v) {
  const PixelRect& r = m.panel;
  for (double value : h.values) {
    const double x = m.pixelX(value);
    strokeLine(cr, {x, r.bottom()}, {x, r.bottom() + 4.0}, kFrameLine, 1.0);
    drawText(cr, tickLabel(m.view.horizontal.sign * value, h.step), {x, r.bottom() + 6.0},
             kTickText, HAlign::Centre, VAlign::Top);
  }
  for (double value : v.values) {
    const double y = m.pixelY(value);
    strokeLine(cr, {r.x - 4.0, y}, {r.x, y}, kFrameLine, 1.0);
    drawText(cr, tickLabel(m.view.vertical.sign * value, v.step), {r.x - 6.0, y}, kTickText,
             HAlign::Right, VAlign::Middle);
  }
  const TextStyle axisText{11.0, true, kMutedInk};
  drawText(cr, kAxisNames[m.view.horizontal.axis], {r.right(), r.bottom() + 20.0}, axisText,
           HAlign::Right, VAlign::Top);
  drawText(cr, kAxisNames[m.view.vertical.axis], {r.x - 44.0, r.y}, axisText, HAlign::Left,
           VAlign::Top);
}

// A grid on the ground (the lowest level of the view bounds) for depth, and the world axes
// as a small triad in the corner.
void drawPerspectiveGround(cairo_t* cr, const PanelView& view, const PlotData& data) {
  const Bounds3& b = data.layout.viewBounds;
  const WorldFrame& frame = data.layout.frame;
  const auto range = [&](const SignedAxis& axis) {
    const double p = axis.of(b.lo), q = axis.of(b.hi);
    return glm::dvec2(std::min(p, q), std::max(p, q));
  };
  const glm::dvec2 ra = range(frame.a), rb = range(frame.b);
  const double ground = range(frame.up).x;
  const double step = std::max(niceTicks(ra.x, ra.y, 8).step, niceTicks(rb.x, rb.y, 8).step);
  const double loA = std::floor(ra.x / step) * step, hiA = std::ceil(ra.y / step) * step;
  const double loB = std::floor(rb.x / step) * step, hiB = std::ceil(rb.y / step) * step;
  for (double u = loA; u <= hiA + 1e-9 * step; u += step)
    segmentPath(cr, frame.point(u, loB, ground), frame.point(u, hiB, ground), view);
  for (double v = loB; v <= hiB + 1e-9 * step; v += step)
    segmentPath(cr, frame.point(loA, v, ground), frame.point(hiA, v, ground), view);
  setColor(cr, kGridLine);
  cairo_set_line_width(cr, 1.0);
  cairo_stroke(cr);
}

void drawAxisTriad(cairo_t* cr, const PerspectiveMapping& m) {
  const glm::dvec2 origin(m.panel.x + 34.0, m.panel.bottom() - 30.0);
  for (int axis = 0; axis < 3; ++axis) {
    glm::dvec3 e(0.0);
    e[axis] = 1.0;
    // The axis direction on screen (orthographic at the triad, which is small).
    const glm::dvec2 d(glm::dot(e, m.right), -glm::dot(e, m.up));
    const glm::dvec2 tip = origin + 20.0 * d;
    arrow(cr, origin, tip, kMutedInk, 1.2);
    const double length = glm::length(d);
    const glm::dvec2 labelAt =
        length > 1e-3 ? origin + (20.0 + 8.0) * d : origin + glm::dvec2(6.0, -6.0);
    drawText(cr, kAxisNames[axis], labelAt, TextStyle{10.0, true, kMutedInk}, HAlign::Centre,
             VAlign::Middle);
  }
}

}  // namespace

void drawPanelFrame(cairo_t* cr, const PixelRect& r) {
  cairo_rectangle(cr, r.x + 0.5, r.y + 0.5, r.width - 1.0, r.height - 1.0);
  setColor(cr, kFrameLine);
  cairo_set_line_width(cr, 1.0);
  cairo_stroke(cr);
}

void drawPanelTitle(cairo_t* cr, const PixelRect& r, const std::string& title,
                    const std::string& detail) {
  drawText(cr, title, {r.x, r.y - 7.0}, kPanelTitle);
  drawText(cr, detail, {r.x + textWidth(cr, title, kPanelTitle) + 8.0, r.y - 7.0}, kTickText);
}

void drawOrthoPanel(cairo_t* cr, const OrthoMapping& m, const PlotData& data,
                    cairo_surface_t* sceneLayer) {
  const PixelRect& r = m.panel;
  drawPanelTitle(
      cr, r, m.view.name,
      fmt::format("{} right, {} up, looking along {}; scene units", m.view.horizontal.name(),
                  m.view.vertical.name(), (-m.view.towardViewer).name()));
  const auto [h, v] = orthoTicks(m);
  cairo_save(cr);
  clipTo(cr, r);
  drawOrthoGrid(cr, m, h, v);
  const PanelView view = orthoPanelView(m);
  paintSceneLayer(cr, r, sceneLayer);
  drawPathLayers(cr, view, data, &m);
  cairo_restore(cr);
  drawOrthoTickLabels(cr, m, h, v);
  drawPanelFrame(cr, r);
}

void drawPerspectivePanel(cairo_t* cr, const PlotData& data, cairo_surface_t* sceneLayer) {
  const PerspectiveMapping& m = data.layout.perspective;
  const PixelRect& r = m.panel;
  drawPanelTitle(cr, r, "perspective", "frustums at the gaze frames, ground grid");
  cairo_save(cr);
  clipTo(cr, r);
  drawPerspectiveGround(cr, perspectivePanelView(m), data);
  const PanelView view = perspectivePanelView(m);
  paintSceneLayer(cr, r, sceneLayer);
  drawPathLayers(cr, view, data, nullptr);
  drawAxisTriad(cr, m);
  cairo_restore(cr);
  drawPanelFrame(cr, r);
}

void drawColorBar(cairo_t* cr, const PlotData& data) {
  const PixelRect& r = data.layout.colorBar;
  drawText(cr, "speed", {r.x, r.y - 20.0}, TextStyle{11.0, true, kInk});
  drawText(cr, "units/s", {r.x, r.y - 7.0}, kTickText);
  if (data.constantSpeed()) {
    cairo_rectangle(cr, r.x, r.y, r.width, r.height);
    setColor(cr, viridis(0.5));
    cairo_fill(cr);
    drawText(cr, fmt::format("{:.4g}", data.speedLo), {r.right() + 5.0, r.centre().y}, kTickText,
             HAlign::Left, VAlign::Middle);
    drawText(cr, "constant", {r.right() + 5.0, r.centre().y + 13.0}, kTickText, HAlign::Left,
             VAlign::Middle);
  } else {
    // Cairo interpolates gradient stops linearly in sRGB, as viridis() does between anchors:
    // the bar shows exactly the curve's colours.
    cairo_pattern_t* gradient = cairo_pattern_create_linear(0.0, r.bottom(), 0.0, r.y);
    for (int k = 0; k <= 8; ++k) {
      const glm::dvec3 c = viridis(k / 8.0);
      cairo_pattern_add_color_stop_rgb(gradient, k / 8.0, c.x, c.y, c.z);
    }
    cairo_rectangle(cr, r.x, r.y, r.width, r.height);
    cairo_set_source(cr, gradient);
    cairo_fill(cr);
    cairo_pattern_destroy(gradient);
    const Ticks ticks = niceTicks(data.speedLo, data.speedHi, 8);
    for (double value : ticks.values) {
      const double y =
          r.bottom() - (value - data.speedLo) / (data.speedHi - data.speedLo) * r.height;
      strokeLine(cr, {r.right(), y}, {r.right() + 4.0, y}, kFrameLine, 1.0);
      drawText(cr, tickLabel(value, ticks.step), {r.right() + 6.0, y}, kTickText, HAlign::Left,
               VAlign::Middle);
    }
  }
  cairo_rectangle(cr, r.x + 0.5, r.y + 0.5, r.width - 1.0, r.height - 1.0);
  setColor(cr, kFrameLine);
  cairo_set_line_width(cr, 1.0);
  cairo_stroke(cr);
}

}  // namespace flypath::plot
