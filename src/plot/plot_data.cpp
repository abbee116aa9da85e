#include "plot/plot_data.h"

#include <algorithm>

#include "plot/nice_ticks.h"
#include "plot/plot_samples.h"

namespace flypath::plot {

namespace {

Bounds3 meshBounds(const geometry::TriangleMesh& mesh) {
  Bounds3 b;
  for (const glm::dvec3& p : mesh.positions) b.add(p);
  return b;
}

Bounds3 pathBounds(const PathPlotInput& input, const std::vector<CurveSample>& samples) {
  Bounds3 b;
  for (const CurveSample& s : samples) b.add(s.position);
  for (const glm::dvec3& p : input.path->curve.controlPoints()) b.add(p);
  if (input.path->camera.lookAt) b.add(*input.path->camera.lookAt);
  return b;
}

}  // namespace

Project projectOrtho(const OrthoMapping& m) {
  return [m](const glm::dvec3& p) -> std::optional<glm::dvec2> { return m.toPixel(p); };
}

Project projectPerspective(const PerspectiveMapping& m) {
  return [m](const glm::dvec3& p) { return m.toPixel(p); };
}

int autoStep(int frameCount, int target) {
  return niceIntegerStep(static_cast<double>(std::max(1, frameCount - 1)) / target);
}

PlotData preparePlot(const PathPlotInput& input, const PathPlotOptions& options) {
  PlotData data(input);
  const path::CameraPath& path = *input.path;
  const path::SampledPath& sampled = *input.sampled;
  data.samples = sampleForPlot(path, sampled);
  data.knots = knotPositions(path.curve);
  data.controlPoints = path.curve.controlPoints();
  data.weights = path.curve.weights();
  for (const PlotObject& object : input.objects)
    data.objectBounds.push_back(meshBounds(*object.mesh));
  data.speedLo = sampled.summary.minSpeed;
  data.speedHi = sampled.summary.maxSpeed;
  data.gazeEvery = gazeStep(options, sampled.summary.frameCount);
  data.tickEvery = tickStep(options, sampled.summary.frameCount);
  const Bounds3 ownBounds = pathBounds(input, data.samples);
  const Bounds3 view = plotViewBounds(ownBounds, data.objectBounds);
  data.layout =
      layoutPathPlot(options.width, options.height, view, worldFrameFor(path.camera.worldUp));
  const glm::dvec3 extent = ownBounds.extent();
  data.glyphLength = 0.09 * std::max({extent.x, extent.y, extent.z, 1e-9});
  return data;
}

}  // namespace flypath::plot
