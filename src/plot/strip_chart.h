#pragma once

// Internal to plot/ (the parts of `flypath plot`, path_plot.h): a strip chart of a value over time.

#include <functional>
#include <string>

#include "plot/canvas.h"
#include "plot/plot_data.h"

namespace flypath::plot {

// One charted quantity.
struct ChartSeries {
  std::string title;
  std::string unit;
  std::function<double(const CurveSample&)> value;  // NaN: no value
  bool colouredBySpeed = false;
};

// The chart of `series` over the path's duration in `r`, with the path's highlights (near
// vertical stretches, vanishing velocity, gaze jumps); time labels under it if `timeLabels`.
void drawStripChart(cairo_t* cr, const PixelRect& r, const ChartSeries& series,
                    const PlotData& data, bool timeLabels);

}  // namespace flypath::plot
