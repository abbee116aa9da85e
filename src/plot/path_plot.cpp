#include "plot/path_plot.h"

#include <array>
#include <future>

#include <fmt/format.h>

#include "core/error.h"
#include "plot/canvas.h"
#include "plot/nice_ticks.h"
#include "plot/plot_data.h"
#include "plot/plot_legend.h"
#include "plot/plot_panels.h"
#include "plot/scene_layer.h"
#include "plot/strip_chart.h"

namespace flypath::plot {

void validatePlotOptions(const PathPlotOptions& options) {
  if (options.width < kMinPlotWidth || options.height < kMinPlotHeight ||
      options.width > kMaxPlotSide || options.height > kMaxPlotSide)
    throw Error(
        SourceLoc{"--size", 0, 0},
        fmt::format("{}x{} is not a plot size; it must be from {}x{} to {} each way", options.width,
                    options.height, kMinPlotWidth, kMinPlotHeight, kMaxPlotSide));
  if (options.gazeEvery < 0)
    throw Error(SourceLoc{"--every", 0, 0}, "the gaze step must be a number of frames >= 1");
  if (options.tickEvery < 0)
    throw Error(SourceLoc{"--ticks", 0, 0}, "the tick step must be a number of frames >= 1");
}

int gazeStep(const PathPlotOptions& options, int frameCount) {
  return options.gazeEvery > 0 ? options.gazeEvery : autoStep(frameCount, 12);
}

int tickStep(const PathPlotOptions& options, int frameCount) {
  return options.tickEvery > 0 ? options.tickEvery : autoStep(frameCount, 16);
}

PathPlotLayout pathPlotLayout(const PathPlotInput& input, const PathPlotOptions& options) {
  return preparePlot(input, options).layout;
}

void writePathPlot(const std::string& file, const PathPlotInput& input,
                   const PathPlotOptions& options) {
  const PlotFormat format = plotFormatFromPath(file);
  validatePlotOptions(options);
  const PlotData data = preparePlot(input, options);
  Canvas canvas(format, options.width, options.height, "flypath plot of " + input.pathFile);
  cairo_t* cr = canvas.context();
  drawTitle(cr, data);
  drawLegend(cr, data);
  // The scene's layers first, one thread per view.
  std::array<std::future<SceneLayer>, 4> layers;
  for (size_t k = 0; k < 3; ++k)
    layers[k] = std::async(std::launch::async, [&data, k] {
      const OrthoMapping& m = data.layout.ortho[k];
      return renderSceneLayer(m.panel, orthoPanelView(m), data);
    });
  layers[3] = std::async(std::launch::async, [&data] {
    const PerspectiveMapping& m = data.layout.perspective;
    return renderSceneLayer(m.panel, perspectivePanelView(m), data);
  });
  for (size_t k = 0; k < 3; ++k) {
    const SceneLayer layer = layers[k].get();
    drawOrthoPanel(cr, data.layout.ortho[k], data, layer.get());
  }
  const SceneLayer perspectiveLayer = layers[3].get();
  drawPerspectivePanel(cr, data, perspectiveLayer.get());
  drawColorBar(cr, data);
  drawStripChart(cr, data.layout.speedChart,
                 {"speed", "units/s", [](const CurveSample& s) { return s.speed; }, true}, data,
                 false);
  // With a keyed fov, the curvature chart's space is shared with a chart of the fov.
  const path::PathSummary& summary = input.sampled->summary;
  const bool fovChart = summary.maxFovYDegrees > summary.minFovYDegrees;
  PixelRect curvatureRect = data.layout.curvatureChart;
  PixelRect fovRect = curvatureRect;
  if (fovChart) {
    curvatureRect.height = 0.5 * (data.layout.curvatureChart.height - 14.0);
    fovRect.y = curvatureRect.bottom() + 14.0;
    fovRect.height = curvatureRect.height;
  }
  drawStripChart(cr, curvatureRect,
                 {"curvature", "1/units (|p' x p''| / |p'|^3)",
                  [](const CurveSample& s) { return s.curvature; }, false},
                 data, !fovChart);
  if (fovChart)
    drawStripChart(cr, fovRect,
                   {"field of view", "degrees, vertical",
                    [](const CurveSample& s) { return s.fovYDegrees; }, false},
                   data, true);
  writeFileWhole(file, canvas.finish());
}

}  // namespace flypath::plot
