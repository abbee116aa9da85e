#pragma once

// Internal to plot/ (the parts of `flypath plot`, path_plot.h): Cairo drawing primitives and label
// placement.

#include <optional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "plot/canvas.h"
#include "plot/projection.h"

namespace flypath::plot {

// Restricts drawing to `r`.
void clipTo(cairo_t* cr, const PixelRect& r);
void strokeLine(cairo_t* cr, glm::dvec2 a, glm::dvec2 b, const glm::dvec3& color, double width,
                double alpha = 1.0);
// A circle as a path (not stroked or filled).
void circle(cairo_t* cr, glm::dvec2 c, double radius);
// A polyline as a path (not stroked), broken where a point is missing.
void polylinePath(cairo_t* cr, const std::vector<std::optional<glm::dvec2>>& points);
void ring(cairo_t* cr, glm::dvec2 c, double radius, const glm::dvec3& color, double width);
// A line with a filled head at `to` (no head below 4 pixels).
void arrow(cairo_t* cr, glm::dvec2 from, glm::dvec2 to, const glm::dvec3& color, double width);
void diamond(cairo_t* cr, glm::dvec2 c, double size, const glm::dvec3& color);
void cross(cairo_t* cr, glm::dvec2 c, double size, const glm::dvec3& color, double width);

// Labels that would overlap one already placed in a panel are left out: frame numbers crowd
// where the camera moves slowly, and a legible subset beats an unreadable smudge.
class LabelPlacer {
 public:
  bool place(const PixelRect& r) {
    for (const PixelRect& p : placed_)
      if (r.x < p.right() && p.x < r.right() && r.y < p.bottom() && p.y < r.bottom()) return false;
    placed_.push_back(r);
    return true;
  }

 private:
  std::vector<PixelRect> placed_;
};

// The box of a one-line label of `style` drawn at `at` with the given alignment.
PixelRect labelBox(cairo_t* cr, const std::string& text, glm::dvec2 at, const TextStyle& style,
                   HAlign h, VAlign v);

}  // namespace flypath::plot
