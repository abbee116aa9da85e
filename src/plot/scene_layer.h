#pragma once

// Internal to plot/ (the parts of `flypath plot`, path_plot.h): the scene's objects as an image
// layer under a panel, their bounds and names, and how a panel sees the world.

#include <functional>
#include <memory>
#include <vector>

#include <glm/vec3.hpp>

#include "plot/canvas.h"
#include "plot/draw_primitives.h"
#include "plot/plot_data.h"

namespace flypath::plot {

// How a panel sees the world beyond projecting it: how far a point is in front of the near
// plane (> 0: drawable; orthographic views have no near plane), its distance from the viewer
// along the view (to paint back to front), and the unit direction from it toward the viewer
// (to shade).
struct PanelView {
  Project project;
  bool perspective = false;
  std::function<double(const glm::dvec3&)> inFront;
  std::function<double(const glm::dvec3&)> depth;
  std::function<glm::dvec3(const glm::dvec3&)> towardViewer;
};

PanelView orthoPanelView(const OrthoMapping& m);
PanelView perspectivePanelView(const PerspectiveMapping& m);

// A world-space segment, clipped to the near plane, as a path (not stroked).
void segmentPath(cairo_t* cr, glm::dvec3 a, glm::dvec3 b, const PanelView& view);

// An offscreen image of the objects for one panel (null without objects); see scene_layer.cpp.
using SceneLayer = std::unique_ptr<cairo_surface_t, void (*)(cairo_surface_t*)>;
SceneLayer renderSceneLayer(const PixelRect& panel, const PanelView& view, const PlotData& data);
// Paints `layer` (may be null) into `panel`.
void paintSceneLayer(cairo_t* cr, const PixelRect& panel, cairo_surface_t* layer);

// The objects' bounds: a rectangle in an orthographic view, a box in the perspective one.
void drawObjectBounds(cairo_t* cr, const PanelView& view, const PlotData& data);
// The names the scene file gives its objects, at their bounds in an orthographic view.
void drawObjectNames(cairo_t* cr, const OrthoMapping& m, const PlotData& data, LabelPlacer& labels);

}  // namespace flypath::plot
