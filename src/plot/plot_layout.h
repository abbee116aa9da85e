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
// The three orthographic views share one scale, the largest at which each fits the view
// bounds into its panel at equal aspect, and the top and front views share their horizontal
// centre, the front and side views their vertical one: a point is in the same column in the
// top and front views and in the same row in the front and side views, as in a technical
// drawing. The two rows of views share the height so that this scale is as large as it can
// be (a flat path gets a low bottom row).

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
  WorldFrame frame;
};

// The smallest plot that keeps its text apart and its views legible, and the largest side.
inline constexpr int kMinPlotWidth = 960;
inline constexpr int kMinPlotHeight = 720;
inline constexpr int kMaxPlotSide = 16384;

// Lays out a width x height plot of `viewBounds` (world space, as in plotViewBounds) in the
// world frame `frame` (projection.h).
PathPlotLayout layoutPathPlot(int width, int height, const Bounds3& viewBounds,
                              const WorldFrame& frame);

// What the views show: the path's own bounds (`pathBounds`: the curve, its control points,
// the look-at point) padded by 6% of their largest extent, grown to take in the bounds of
// the scene objects no more than 3 times that extent across, but never beyond the padded
// path bounds grown by their largest extent on every side, so that a ground plane or a
// distant object does not shrink the path to a dot (such objects are still drawn where they
// fall inside the views). A path that is flat in some axis gets an extent there of 5% of its
// largest one.
Bounds3 plotViewBounds(const Bounds3& pathBounds, const std::vector<Bounds3>& objectBounds);

}  // namespace flypath::plot
