#include "plot/plot_legend.h"

#include <functional>
#include <vector>

#include <cairo.h>
#include <fmt/format.h>

#include "plot/colormap.h"
#include "plot/draw_primitives.h"
#include "plot/plot_style.h"

namespace flypath::plot {

namespace {

std::string curveDescription(const path::CameraPath& path) {
  const path::PathCurve& curve = path.curve;
  const size_t n = curve.controlPoints().size();
  switch (curve.type()) {
    case path::CurveType::Bezier:
      return fmt::format("Bezier curve, degree {}, {} control points", n - 1, n);
    case path::CurveType::BSpline:
      return fmt::format("B-spline, order {}, {} control points", curve.order(), n);
    case path::CurveType::Nurbs:
      break;
  }
  return fmt::format("NURBS curve, order {}, {} weighted control points", curve.order(), n);
}

}  // namespace

void drawTitle(cairo_t* cr, const PlotData& data) {
  const PixelRect& r = data.layout.title;
  const path::CameraPath& path = *data.input.path;
  const path::PathSummary& s = data.input.sampled->summary;
  std::string title = data.input.pathFile;
  if (!data.input.sceneFile.empty()) title += "   in   " + data.input.sceneFile;
  drawText(cr, title, {r.x, r.y}, TextStyle{18.0, true, kInk}, HAlign::Left, VAlign::Top);
  std::string timing = fmt::format("{} timing", path::timingName(path.timing));
  if (path.easing != path::Easing::None)
    timing += fmt::format(", ease {}", path::easingName(path.easing));
  const std::string line = fmt::format(
      "{}  |  length {} units  |  {} s at {:g} fps  |  {}  |  {}  |  speed {} ... "
      "{} units/s  |  fov {} deg",
      curveDescription(path), quantity(s.length), quantity(s.durationSeconds), s.fps,
      count(size_t(s.frameCount), "frame"), timing, quantity(s.minSpeed), quantity(s.maxSpeed),
      s.minFovYDegrees == s.maxFovYDegrees
          ? fmt::format("{:g}", s.minFovYDegrees)
          : fmt::format("{:g} ... {:g}", s.minFovYDegrees, s.maxFovYDegrees));
  // As large as fits the width, from 12 down to 8 points.
  double size = 12.0;
  while (size > 8.0 && textWidth(cr, line, TextStyle{size, false, kInk}) > r.width) size -= 0.5;
  drawText(cr, line, {r.x, r.y + 28.0}, TextStyle{size, false, kInk}, HAlign::Left, VAlign::Top);
}

void drawLegend(cairo_t* cr, const PlotData& data) {
  const PixelRect& r = data.layout.legend;
  const path::PathSummary& s = data.input.sampled->summary;
  struct Entry {
    std::function<void(glm::dvec2)> glyph;  // drawn in a 22 x 12 box centred at the point
    std::string text;
  };
  std::vector<Entry> entries;
  entries.push_back({[&](glm::dvec2 c) {
                       cairo_save(cr);
                       cairo_set_line_width(cr, kCurveWidth);
                       cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
                       for (int k = 0; k < 4; ++k) {
                         setColor(cr, viridis(k / 3.0));
                         cairo_move_to(cr, c.x - 10.0 + 5.0 * k, c.y);
                         cairo_line_to(cr, c.x - 5.0 + 5.0 * k, c.y);
                         cairo_stroke(cr);
                       }
                       cairo_restore(cr);
                     },
                     "curve, coloured by speed"});
  entries.push_back({[&](glm::dvec2 c) {
                       circle(cr, c, 3.5);
                       setColor(cr, glm::dvec3(1.0));
                       cairo_fill_preserve(cr);
                       setColor(cr, kControl);
                       cairo_set_line_width(cr, 1.1);
                       cairo_stroke(cr);
                     },
                     "control points (area ~ weight)"});
  if (!data.knots.empty())
    entries.push_back({[&](glm::dvec2 c) { diamond(cr, c, 4.0, kInk); }, "knots"});
  entries.push_back({[&](glm::dvec2 c) {
                       strokeLine(cr, c - glm::dvec2(0.0, 5.0), c + glm::dvec2(0.0, 5.0), kInk,
                                  1.0);
                     },
                     fmt::format("frame ticks every {}", data.tickEvery)});
  entries.push_back({[&](glm::dvec2 c) {
                       arrow(cr, c - glm::dvec2(10.0, 0.0), c + glm::dvec2(10.0, 0.0), kGaze, 1.6);
                     },
                     fmt::format("gaze every {} frames", data.gazeEvery)});
  entries.push_back({[&](glm::dvec2 c) {
                       strokeLine(cr, c + glm::dvec2(0.0, 5.0), c - glm::dvec2(0.0, 4.0), kUp, 1.3);
                       circle(cr, c - glm::dvec2(0.0, 4.0), 2.0);
                       setColor(cr, kUp);
                       cairo_fill(cr);
                     },
                     "up"});
  entries.push_back({[&](glm::dvec2 c) { ring(cr, c, 5.0, kFallback, 2.0); },
                     "vanishing velocity: " + count(s.velocityFallbackFrames.size(), "frame")});
  entries.push_back(
      {[&](glm::dvec2 c) {
         strokeLine(cr, c - glm::dvec2(9.0, 0.0), c + glm::dvec2(9.0, 0.0), kNearVertical, 8.0,
                    0.55);
       },
       "up not level (near vertical): " + count(s.nearVerticalFrames.size(), "frame")});
  if (!s.gazeJumpFrames.empty())
    entries.push_back({[&](glm::dvec2 c) { cross(cr, c, 4.5, kGaze, 2.0); },
                       "gaze jumps: " + count(s.gazeJumpFrames.size(), "frame")});
  if (!data.input.objects.empty())
    entries.push_back({[&](glm::dvec2 c) {
                         cairo_rectangle(cr, c.x - 9.0, c.y - 5.0, 18.0, 10.0);
                         setColor(cr, kSceneFill);
                         cairo_fill(cr);
                       },
                       "scene: " + count(data.input.objects.size(), "object")});

  // One row if it fits at 9 points or more, else two rows, the text shrinking until they fit.
  const auto entryWidth = [&](const Entry& e, double size) {
    return 26.0 + textWidth(cr, e.text, TextStyle{size, false, kInk}) + 16.0;
  };
  const auto rowsAt = [&](double size, int maxRows) {
    std::vector<std::vector<const Entry*>> rows(1);
    double x = 0.0;
    for (const Entry& e : entries) {
      const double width = entryWidth(e, size);
      if (x + width > r.width && !rows.back().empty()) {
        if (static_cast<int>(rows.size()) == maxRows)
          return std::vector<std::vector<const Entry*>>{};
        rows.emplace_back();
        x = 0.0;
      }
      rows.back().push_back(&e);
      x += width;
    }
    return rows;
  };
  double size = 11.0;
  std::vector<std::vector<const Entry*>> rows;
  for (; size >= 9.0 && rows.empty(); size -= 0.5) rows = rowsAt(size, 1);
  if (rows.empty())
    for (size = 11.0; size >= 6.0 && rows.empty(); size -= 0.5) rows = rowsAt(size, 2);
  if (rows.empty()) rows = rowsAt(6.0, 99);
  size += 0.5;  // the loops stepped once past the size that fits
  const TextStyle style{size, false, kInk};
  const double rowHeight = r.height / static_cast<double>(std::max<size_t>(rows.size(), 2));
  for (size_t row = 0; row < rows.size(); ++row) {
    double x = r.x;
    const double y = rows.size() == 1 ? r.centre().y : r.y + (row + 0.5) * rowHeight;
    for (const Entry* e : rows[row]) {
      e->glyph({x + 11.0, y});
      drawText(cr, e->text, {x + 26.0, y}, style, HAlign::Left, VAlign::Middle);
      x += entryWidth(*e, size);
    }
  }
}

}  // namespace flypath::plot
