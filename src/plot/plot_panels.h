#pragma once

// Internal to plot/ (the parts of `flypath plot`, path_plot.h): the three orthographic panels, the
// perspective panel and the colour bar, with their frames, titles, grids and tick labels.

#include <string>

#include "plot/canvas.h"
#include "plot/plot_data.h"

namespace flypath::plot {

void drawPanelFrame(cairo_t* cr, const PixelRect& r);
void drawPanelTitle(cairo_t* cr, const PixelRect& r, const std::string& title,
                    const std::string& detail);
// An orthographic view: grid, the scene layer (may be null), the path, tick labels.
void drawOrthoPanel(cairo_t* cr, const OrthoMapping& m, const PlotData& data,
                    cairo_surface_t* sceneLayer);
// The perspective view: ground grid, the scene layer (may be null), the path, an axis triad.
void drawPerspectivePanel(cairo_t* cr, const PlotData& data, cairo_surface_t* sceneLayer);
// The speed colour scale.
void drawColorBar(cairo_t* cr, const PlotData& data);

}  // namespace flypath::plot
