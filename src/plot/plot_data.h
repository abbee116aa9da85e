#pragma once

// Internal to plot/ (the parts of `flypath plot`, path_plot.h): what every drawing reads,
// derived once from the input, and the panels' projections.

#include <functional>
#include <optional>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "plot/path_plot.h"
#include "plot/plot_layout.h"
#include "plot/plot_samples.h"
#include "plot/projection.h"

namespace flypath::plot {

// A panel's projection: a pixel, or nothing for a point the view cannot show (behind the
// perspective camera).
using Project = std::function<std::optional<glm::dvec2>(const glm::dvec3&)>;

// Everything drawn, derived once from the input.
struct PlotData {
  explicit PlotData(const PathPlotInput& in) : input(in) {}
  const PathPlotInput& input;
  std::vector<CurveSample> samples;
  std::vector<glm::dvec3> knots;
  std::vector<glm::dvec3> controlPoints;
  std::vector<double> weights;
  std::vector<Bounds3> objectBounds;
  double speedLo = 0.0;
  double speedHi = 0.0;
  int gazeEvery = 1;
  int tickEvery = 1;
  double glyphLength = 1.0;  // world length of a gaze arrow or frustum
  PathPlotLayout layout;

  // One speed all along (arc-length timing without easing): one colour, the middle one.
  bool constantSpeed() const { return !(speedHi - speedLo > 1e-9 * std::max(1.0, speedHi)); }
  // Where `speed` falls on the colour scale.
  double speedFraction(double speed) const {
    if (constantSpeed()) return 0.5;
    return std::clamp((speed - speedLo) / (speedHi - speedLo), 0.0, 1.0);
  }
};

Project projectOrtho(const OrthoMapping& m);
Project projectPerspective(const PerspectiveMapping& m);

// A nice frame step (1, 2, 5, 10, ...) giving about `target` marks over `frameCount` frames.
int autoStep(int frameCount, int target);

// The samples, knots, bounds, speed range, steps and layout of the plot of `input`.
PlotData preparePlot(const PathPlotInput& input, const PathPlotOptions& options);

}  // namespace flypath::plot
