#pragma once

// Internal to plot/ (the parts of `flypath plot`, path_plot.h): the title and the legend.

#include "plot/canvas.h"
#include "plot/plot_data.h"

namespace flypath::plot {

// The path file (and scene), then one line: curve, length, duration, frames, timing, speed, fov.
void drawTitle(cairo_t* cr, const PlotData& data);
// One glyph and text per kind of mark drawn, in one row or two.
void drawLegend(cairo_t* cr, const PlotData& data);

}  // namespace flypath::plot
