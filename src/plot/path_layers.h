#pragma once

// Internal to plot/ (the parts of `flypath plot`, path_plot.h): the path over a panel: the
// control polygon, the curve coloured by speed, frame ticks, gaze glyphs or frustums, markers,
// waypoints and the look-at target.

#include <optional>
#include <utility>
#include <vector>

#include <glm/vec2.hpp>

#include "plot/canvas.h"
#include "plot/plot_data.h"
#include "plot/scene_layer.h"

namespace flypath::plot {

// Runs of consecutive frames, as [first, last] pairs.
std::vector<std::pair<int, int>> frameRuns(const std::vector<int>& frames);

// A polyline through `pixels` (nothing: a gap), each segment in the colour of its speed.
void strokeBySpeed(cairo_t* cr, const std::vector<std::optional<glm::dvec2>>& pixels,
                   const PlotData& data, double width);

// What every view draws over its background, back to front; `ortho` is the orthographic
// view's mapping, or null for the perspective view.
void drawPathLayers(cairo_t* cr, const PanelView& view, const PlotData& data,
                    const OrthoMapping* ortho);

}  // namespace flypath::plot
