#include "plot/draw_primitives.h"

#include <algorithm>
#include <cmath>

#include <cairo.h>
#include <glm/geometric.hpp>

namespace flypath::plot {

void clipTo(cairo_t* cr, const PixelRect& r) {
  cairo_rectangle(cr, r.x, r.y, r.width, r.height);
  cairo_clip(cr);
}

void strokeLine(cairo_t* cr, glm::dvec2 a, glm::dvec2 b, const glm::dvec3& color, double width,
                double alpha) {
  cairo_move_to(cr, a.x, a.y);
  cairo_line_to(cr, b.x, b.y);
  setColor(cr, color, alpha);
  cairo_set_line_width(cr, width);
  cairo_stroke(cr);
}

void circle(cairo_t* cr, glm::dvec2 c, double radius) {
  cairo_new_sub_path(cr);
  cairo_arc(cr, c.x, c.y, radius, 0.0, 2.0 * M_PI);
}

// A polyline as a path (not stroked), broken where a point is missing.
void polylinePath(cairo_t* cr, const std::vector<std::optional<glm::dvec2>>& points) {
  bool started = false;
  for (const auto& q : points) {
    if (!q) {
      started = false;
      continue;
    }
    if (started)
      cairo_line_to(cr, q->x, q->y);
    else
      cairo_move_to(cr, q->x, q->y);
    started = true;
  }
}

void ring(cairo_t* cr, glm::dvec2 c, double radius, const glm::dvec3& color, double width) {
  circle(cr, c, radius);
  setColor(cr, color);
  cairo_set_line_width(cr, width);
  cairo_stroke(cr);
}

void arrow(cairo_t* cr, glm::dvec2 from, glm::dvec2 to, const glm::dvec3& color, double width) {
  strokeLine(cr, from, to, color, width);
  const glm::dvec2 d = to - from;
  const double length = glm::length(d);
  if (length < 4.0) return;
  const glm::dvec2 u = d / length;
  const glm::dvec2 n(-u.y, u.x);
  const double head = std::min(7.0, 0.45 * length);
  cairo_move_to(cr, to.x, to.y);
  const glm::dvec2 l = to - head * u + 0.45 * head * n;
  const glm::dvec2 r = to - head * u - 0.45 * head * n;
  cairo_line_to(cr, l.x, l.y);
  cairo_line_to(cr, r.x, r.y);
  cairo_close_path(cr);
  setColor(cr, color);
  cairo_fill(cr);
}

void diamond(cairo_t* cr, glm::dvec2 c, double size, const glm::dvec3& color) {
  cairo_move_to(cr, c.x, c.y - size);
  cairo_line_to(cr, c.x + size, c.y);
  cairo_line_to(cr, c.x, c.y + size);
  cairo_line_to(cr, c.x - size, c.y);
  cairo_close_path(cr);
  setColor(cr, color);
  cairo_fill(cr);
}

void cross(cairo_t* cr, glm::dvec2 c, double size, const glm::dvec3& color, double width) {
  strokeLine(cr, c + glm::dvec2(-size, -size), c + glm::dvec2(size, size), color, width);
  strokeLine(cr, c + glm::dvec2(-size, size), c + glm::dvec2(size, -size), color, width);
}

// The box of a one-line label of `style` drawn at `at` with the given alignment.
PixelRect labelBox(cairo_t* cr, const std::string& text, glm::dvec2 at, const TextStyle& style,
                   HAlign h, VAlign v) {
  const double w = textWidth(cr, text, style) + 2.0;
  const double height = style.size * 1.15;
  const double x = h == HAlign::Left ? at.x : h == HAlign::Centre ? at.x - 0.5 * w : at.x - w;
  const double y = v == VAlign::Top      ? at.y
                   : v == VAlign::Middle ? at.y - 0.5 * height
                                         : at.y - 0.8 * height;
  return {x, y, w, height};
}

}  // namespace flypath::plot
