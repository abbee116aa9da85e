#pragma once

// Where everything goes in a path plot, and the world-to-pixel mapping of each panel:
//
//   +--------------------------------------------------+----+
//   | title: path file, curve, length, duration, frames |    |
//   | legend                                            |    |
//   +------------------------+-------------------------+ c  |
//   | top      (a right, b up)| perspective             | o  |
//   +------------------------+-------------------------+ l  |
//   | front    (a right, k up)| side     (b right, k up)| o  |
//   +------------------------+-------------------------+ u  |
//   | speed over time                                   | r  |
//   | curvature over time                               |    |
//   +--------------------------------------------------+----+
//
// Each orthographic view is scaled to fit the view bounds into its panel at equal aspect
// (fitPixelsPerUnit); the top and front views share their horizontal centre, the front and
// side views their vertical one.

#include <array>
#include <vector>

#include "plot/projection.h"

namespace flypath::plot {

struct PathPlotLayout {
  int width = 0;
  int height = 0;
  PixelRect title;
  PixelRect legend;
  std::array<OrthoMapping, 3> ortho;  // top, front, side
  PerspectiveMapping perspective;
  PixelRect colorBar;  // the bar itself; its labels go to its right
  PixelRect speedChart;
  PixelRect curvatureChart;
  Bounds3 viewBounds;
  int upAxis = 2;
};

// Smallest and largest plot size, in pixels, each way.
inline constexpr int kMinPlotSide = 480;
inline constexpr int kMaxPlotSide = 16384;

// Lays out a width x height plot of `viewBounds` (world space, as in plotViewBounds) with
// the world up axis `upAxis` (0, 1 or 2).
PathPlotLayout layoutPathPlot(int width, int height, const Bounds3& viewBounds, int upAxis);

// What the views show: the path's own bounds (`pathBounds`: the curve, its control points,
// the look-at point) padded by 6% of their largest extent, grown to take in the bounds of
// the scene objects no more than 3 times that extent across, but never beyond the padded
// path bounds grown by their largest extent on every side, so that a ground plane or a
// distant object does not shrink the path to a dot (such objects are still drawn where they
// fall inside the views). A path that is flat in some axis gets an extent there of 5% of its
// largest one.
Bounds3 plotViewBounds(const Bounds3& pathBounds, const std::vector<Bounds3>& objectBounds);

}  // namespace flypath::plot
