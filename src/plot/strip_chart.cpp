#include "plot/strip_chart.h"

#include <algorithm>
#include <cmath>

#include <cairo.h>
#include <fmt/format.h>

#include "plot/draw_primitives.h"
#include "plot/nice_ticks.h"
#include "plot/path_layers.h"
#include "plot/plot_panels.h"
#include "plot/plot_style.h"

namespace flypath::plot {

void drawStripChart(cairo_t* cr, const PixelRect& r, const ChartSeries& series,
                    const PlotData& data, bool timeLabels) {
  const path::PathSummary& summary = data.input.sampled->summary;
  const double duration = std::max(summary.durationSeconds, 1e-12);
  // The range: from 0 to the largest value, or, where a few values spike far above the rest
  // (the curvature next to a cusp), to twice the 95th percentile, the spikes drawn clipped.
  std::vector<double> values;
  for (const CurveSample& s : data.samples)
    if (const double v = series.value(s); std::isfinite(v)) values.push_back(v);
  std::sort(values.begin(), values.end());
  double top = values.empty() ? 1.0 : values.back();
  bool clipped = false;
  if (!values.empty()) {
    const double p95 = values[static_cast<size_t>(0.95 * (values.size() - 1))];
    if (p95 > 0.0 && top > 10.0 * p95) {
      top = 2.0 * p95;
      clipped = true;
    }
  }
  if (!(top > 0.0)) top = 1.0;
  top *= 1.08;

  drawPanelTitle(cr, r, series.title,
                 series.unit + (clipped ? fmt::format("; clipped at {:.3g}", top) : ""));
  auto xOf = [&](double time) { return r.x + time / duration * r.width; };
  auto yOf = [&](double v) { return r.bottom() - std::min(v, top) / top * r.height; };
  const Ticks tt = niceTicks(0.0, duration, std::max(2, static_cast<int>(r.width / 90.0)));
  // At least two ticks, so the axis has a scale (a step just above `top` would leave "0").
  Ticks tv = niceTicks(0.0, top, std::max(2, static_cast<int>(r.height / 28.0)));
  for (int target = 3; tv.values.size() < 2 && target < 20; ++target)
    tv = niceTicks(0.0, top, target);
  cairo_save(cr);
  clipTo(cr, r);
  for (double t : tt.values) strokeLine(cr, {xOf(t), r.y}, {xOf(t), r.bottom()}, kGridLine, 1.0);
  for (double v : tv.values) strokeLine(cr, {r.x, yOf(v)}, {r.right(), yOf(v)}, kGridLine, 1.0);
  const std::vector<path::CameraFrame>& frames = data.input.sampled->frames;
  for (const auto& [first, last] : frameRuns(summary.nearVerticalFrames)) {
    // A run covers its frames' times, and at least 2 pixels.
    const double x0 = xOf(frames[static_cast<size_t>(first)].timeSeconds);
    const double x1 = std::max(xOf(frames[static_cast<size_t>(last)].timeSeconds), x0 + 2.0);
    cairo_rectangle(cr, x0, r.y, x1 - x0, r.height);
    setColor(cr, kNearVertical, 0.35);
    cairo_fill(cr);
  }
  for (int f : summary.velocityFallbackFrames) {
    const double x = xOf(frames[static_cast<size_t>(f)].timeSeconds);
    strokeLine(cr, {x, r.y}, {x, r.bottom()}, kFallback, 2.0);
  }
  for (int f : summary.gazeJumpFrames) {
    const double x = xOf(frames[static_cast<size_t>(f)].timeSeconds);
    cross(cr, {x, r.y + 6.0}, 4.0, kGaze, 1.6);
  }
  std::vector<std::optional<glm::dvec2>> pixels;
  for (const CurveSample& s : data.samples) {
    const double v = series.value(s);
    pixels.push_back(std::isfinite(v) ? std::optional(glm::dvec2(xOf(s.timeSeconds), yOf(v)))
                                      : std::nullopt);
  }
  if (series.colouredBySpeed) {
    strokeBySpeed(cr, pixels, data, 2.0);
  } else {
    polylinePath(cr, pixels);
    setColor(cr, kInk);
    cairo_set_line_width(cr, 1.8);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_stroke(cr);
  }
  cairo_new_path(cr);
  cairo_restore(cr);
  for (double v : tv.values)
    drawText(cr, tickLabel(v, tv.step), {r.x - 6.0, yOf(v)}, kTickText, HAlign::Right,
             VAlign::Middle);
  if (timeLabels) {
    for (double t : tt.values)
      drawText(cr, tickLabel(t, tt.step), {xOf(t), r.bottom() + 5.0}, kTickText, HAlign::Centre,
               VAlign::Top);
    drawText(cr, "time (s)", {r.right(), r.bottom() + 19.0}, TextStyle{11.0, true, kMutedInk},
             HAlign::Right, VAlign::Top);
  }
  drawPanelFrame(cr, r);
}

}  // namespace flypath::plot
