#include "plot/path_layers.h"

#include <algorithm>
#include <cmath>

#include <cairo.h>
#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "plot/colormap.h"
#include "plot/draw_primitives.h"
#include "plot/plot_style.h"
#include "plot/scene_layer.h"

namespace flypath::plot {

namespace {

void drawControlPolygon(cairo_t* cr, const Project& project, const PlotData& data,
                        bool labelWeights, LabelPlacer& labels) {
  cairo_save(cr);
  const double dash[] = {5.0, 3.0};
  cairo_set_dash(cr, dash, 2, 0.0);
  std::vector<std::optional<glm::dvec2>> polygon;
  for (const glm::dvec3& p : data.controlPoints) polygon.push_back(project(p));
  polylinePath(cr, polygon);
  setColor(cr, kControl);
  cairo_set_line_width(cr, 1.0);
  cairo_stroke(cr);
  cairo_restore(cr);

  double meanWeight = 0.0;
  for (double w : data.weights) meanWeight += w / static_cast<double>(data.weights.size());
  const bool uneven = std::any_of(data.weights.begin(), data.weights.end(), [&](double w) {
    return std::abs(w - meanWeight) > 1e-12 * meanWeight;
  });
  for (size_t k = 0; k < data.controlPoints.size(); ++k) {
    const auto q = project(data.controlPoints[k]);
    if (!q) continue;
    // The marker's area is proportional to the weight.
    const double radius = std::clamp(3.5 * std::sqrt(data.weights[k] / meanWeight), 1.5, 11.0);
    circle(cr, *q, radius);
    setColor(cr, glm::dvec3(1.0));
    cairo_fill_preserve(cr);
    setColor(cr, kControl);
    cairo_set_line_width(cr, 1.1);
    cairo_stroke(cr);
    if (labelWeights && uneven) {
      const std::string text = fmt::format("w {:.3g}", data.weights[k]);
      const glm::dvec2 at = *q + glm::dvec2(radius + 2.0, -3.0);
      if (labels.place(labelBox(cr, text, at, kTickText, HAlign::Left, VAlign::Baseline)))
        drawText(cr, text, at, kTickText);
    }
  }
}

// Stretches of frames whose up vector is not level (near-vertical gaze) as a wide pink band
// under the curve; a single such frame as a pink ring.
void drawNearVerticalStretches(cairo_t* cr, const Project& project, const PlotData& data) {
  const std::vector<path::CameraFrame>& frames = data.input.sampled->frames;
  cairo_save(cr);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  for (const auto& [first, last] : frameRuns(data.input.sampled->summary.nearVerticalFrames)) {
    const double t0 = frames[static_cast<size_t>(first)].timeSeconds;
    const double t1 = frames[static_cast<size_t>(last)].timeSeconds;
    if (first == last) {
      if (const auto q = project(frames[static_cast<size_t>(first)].position))
        ring(cr, *q, 8.0, kNearVertical, 2.0);
      continue;
    }
    std::vector<std::optional<glm::dvec2>> stretch;
    for (const CurveSample& s : data.samples)
      if (s.timeSeconds >= t0 && s.timeSeconds <= t1) stretch.push_back(project(s.position));
    polylinePath(cr, stretch);
    setColor(cr, kNearVertical, 0.55);
    cairo_set_line_width(cr, 10.0);
    cairo_stroke(cr);
  }
  cairo_restore(cr);
}

void drawCurve(cairo_t* cr, const Project& project, const PlotData& data) {
  std::vector<std::optional<glm::dvec2>> pixels;
  pixels.reserve(data.samples.size());
  for (const CurveSample& s : data.samples) pixels.push_back(project(s.position));
  strokeBySpeed(cr, pixels, data, kCurveWidth);
}

// The tangent direction of the projected curve at frame f, from its neighbours; nothing where
// the curve runs along the view direction.
std::optional<glm::dvec2> projectedTangent(const Project& project,
                                           const std::vector<path::CameraFrame>& frames, size_t f) {
  const size_t a = f > 0 ? f - 1 : f;
  const size_t b = f + 1 < frames.size() ? f + 1 : f;
  const auto pa = project(frames[a].position);
  const auto pb = project(frames[b].position);
  if (!pa || !pb) return std::nullopt;
  const glm::dvec2 d = *pb - *pa;
  const double length = glm::length(d);
  if (length < 1e-6) return std::nullopt;
  return d / length;
}

void drawFrameTicks(cairo_t* cr, const Project& project, const PlotData& data,
                    LabelPlacer& labels) {
  const std::vector<path::CameraFrame>& frames = data.input.sampled->frames;
  for (size_t f = 0; f < frames.size(); f += static_cast<size_t>(data.tickEvery)) {
    const auto q = project(frames[f].position);
    if (!q) continue;
    const auto tangent = projectedTangent(project, frames, f);
    glm::dvec2 normal(0.0, -1.0);
    if (tangent) {
      normal = glm::dvec2(-tangent->y, tangent->x);
      strokeLine(cr, *q - 5.0 * normal, *q + 5.0 * normal, kInk, 1.0);
    } else {
      circle(cr, *q, 2.0);
      setColor(cr, kInk);
      cairo_fill(cr);
    }
    const std::string text = std::to_string(frames[f].frame);
    const glm::dvec2 at = *q + 11.0 * normal;
    if (labels.place(labelBox(cr, text, at, kTickText, HAlign::Centre, VAlign::Middle)))
      drawText(cr, text, at, kTickText, HAlign::Centre, VAlign::Middle);
  }
}

void drawGazeGlyphs(cairo_t* cr, const Project& project, const PlotData& data) {
  const std::vector<path::CameraFrame>& frames = data.input.sampled->frames;
  for (size_t f = 0; f < frames.size(); f += static_cast<size_t>(data.gazeEvery)) {
    const path::CameraFrame& frame = frames[f];
    const auto p = project(frame.position);
    const auto g = project(frame.position + data.glyphLength * frame.gaze);
    const auto u = project(frame.position + 0.5 * data.glyphLength * frame.up);
    if (!p) continue;
    if (u) {
      strokeLine(cr, *p, *u, kUp, 1.3);
      circle(cr, *u, 2.0);
      setColor(cr, kUp);
      cairo_fill(cr);
    }
    if (g) arrow(cr, *p, *g, kGaze, 1.6);
  }
}

// A camera frustum: the apex at the camera, the image rectangle glyphLength ahead, and a
// small triangle on its top edge pointing up (as modelling programs draw cameras).
void drawFrustums(cairo_t* cr, const Project& project, const PlotData& data) {
  const std::vector<path::CameraFrame>& frames = data.input.sampled->frames;
  const double d = data.glyphLength;
  for (size_t f = 0; f < frames.size(); f += static_cast<size_t>(data.gazeEvery)) {
    const path::CameraFrame& c = frames[f];
    const double tanY = std::tan(0.5 * c.fovYDegrees * M_PI / 180.0);
    const double tanX = tanY * data.input.frustumAspect;
    const glm::dvec3 centre = c.position + d * c.gaze;
    const glm::dvec3 corners[4] = {
        centre + d * (-tanX * c.right + tanY * c.up), centre + d * (tanX * c.right + tanY * c.up),
        centre + d * (tanX * c.right - tanY * c.up), centre + d * (-tanX * c.right - tanY * c.up)};
    const auto apex = project(c.position);
    std::optional<glm::dvec2> q[4];
    for (int k = 0; k < 4; ++k) q[k] = project(corners[k]);
    if (!apex || !q[0] || !q[1] || !q[2] || !q[3]) continue;
    for (int k = 0; k < 4; ++k) {
      cairo_move_to(cr, apex->x, apex->y);
      cairo_line_to(cr, q[k]->x, q[k]->y);
    }
    cairo_move_to(cr, q[0]->x, q[0]->y);
    for (int k = 1; k < 4; ++k) cairo_line_to(cr, q[k]->x, q[k]->y);
    cairo_close_path(cr);
    setColor(cr, kGaze);
    cairo_set_line_width(cr, 1.0);
    cairo_stroke(cr);
    const auto t0 = project(centre + d * (-0.35 * tanX * c.right + 1.1 * tanY * c.up));
    const auto t1 = project(centre + d * (0.35 * tanX * c.right + 1.1 * tanY * c.up));
    const auto t2 = project(centre + d * (1.6 * tanY * c.up));
    if (t0 && t1 && t2) {
      cairo_move_to(cr, t0->x, t0->y);
      cairo_line_to(cr, t1->x, t1->y);
      cairo_line_to(cr, t2->x, t2->y);
      cairo_close_path(cr);
      setColor(cr, kUp);
      cairo_fill(cr);
    }
  }
}

// Where "start" and "end" go: beside their markers, or one "start / end" where they meet (a
// closed path).
std::vector<std::pair<glm::dvec2, std::string>> startEndLabels(const Project& project,
                                                               const PlotData& data) {
  const std::vector<path::CameraFrame>& frames = data.input.sampled->frames;
  const auto start = project(frames.front().position);
  const auto end = project(frames.back().position);
  const glm::dvec2 offset(9.0, -9.0);
  if (start && end && glm::length(*start - *end) < 14.0) return {{*start + offset, "start / end"}};
  std::vector<std::pair<glm::dvec2, std::string>> labels;
  if (start) labels.push_back({*start + offset, "start"});
  if (end) labels.push_back({*end + offset, "end"});
  return labels;
}

void drawMarkers(cairo_t* cr, const Project& project, const PlotData& data) {
  const std::vector<path::CameraFrame>& frames = data.input.sampled->frames;
  const path::PathSummary& summary = data.input.sampled->summary;
  if (const auto end = project(frames.back().position)) {
    cairo_rectangle(cr, end->x - 4.5, end->y - 4.5, 9.0, 9.0);
    setColor(cr, kInk);
    cairo_fill(cr);
  }
  // The start ring over the end square, so a closed path shows both; the highlights over both.
  if (const auto start = project(frames.front().position)) ring(cr, *start, 5.5, kInk, 1.8);
  for (const glm::dvec3& k : data.knots)
    if (const auto q = project(k)) diamond(cr, *q, 4.0, kInk);
  for (int f : summary.velocityFallbackFrames)
    if (const auto q = project(frames[static_cast<size_t>(f)].position))
      ring(cr, *q, 8.0, kFallback, 2.0);
  for (int f : summary.gazeJumpFrames)
    if (const auto q = project(frames[static_cast<size_t>(f)].position))
      cross(cr, *q, 6.0, kGaze, 2.0);
  for (const auto& [at, text] : startEndLabels(project, data)) drawText(cr, text, at, kLabelText);
  if (const auto& lookAt = data.input.path->camera.lookAt) {
    if (const auto q = project(*lookAt)) {
      ring(cr, *q, 6.0, kLookAt, 1.6);
      strokeLine(cr, *q - glm::dvec2(10.0, 0.0), *q + glm::dvec2(10.0, 0.0), kLookAt, 1.2);
      strokeLine(cr, *q - glm::dvec2(0.0, 10.0), *q + glm::dvec2(0.0, 10.0), kLookAt, 1.2);
      drawText(cr, "look at", *q + glm::dvec2(9.0, 12.0), TextStyle{10.0, false, kLookAt},
               HAlign::Left, VAlign::Top);
    }
  }
}

// Waypoints of an interpolating curve (filled orange dots, with their key times when timed),
// and a moving look-at target: its track (brown, dashed) and where it is at the gaze frames.
void drawWaypointsAndTarget(cairo_t* cr, const Project& project, const PlotData& data,
                            LabelPlacer& labels) {
  const path::CameraPath& path = *data.input.path;
  const std::vector<path::CameraFrame>& frames = data.input.sampled->frames;
  if (path.camera.target) {
    std::vector<std::optional<glm::dvec2>> track;
    for (const path::CameraFrame& frame : frames)
      track.push_back(frame.target ? project(*frame.target) : std::nullopt);
    cairo_save(cr);
    const double dash[] = {5.0, 3.0};
    cairo_set_dash(cr, dash, 2, 0.0);
    polylinePath(cr, track);
    setColor(cr, kLookAt);
    cairo_set_line_width(cr, 1.4);
    cairo_stroke(cr);
    cairo_restore(cr);
    for (size_t f = 0; f < frames.size(); f += static_cast<size_t>(data.gazeEvery)) {
      if (!frames[f].target) continue;
      const auto q = project(*frames[f].target);
      const auto p = project(frames[f].position);
      if (!q) continue;
      if (p) strokeLine(cr, *p, *q, glm::mix(kLookAt, glm::dvec3(1.0), 0.55), 0.7);
      ring(cr, *q, 3.5, kLookAt, 1.4);
    }
  }
  for (const path::Waypoint& waypoint : path.travel.waypoints) {
    const auto q = project(waypoint.position);
    if (!q) continue;
    circle(cr, *q, 4.0);
    setColor(cr, kWaypoint);
    cairo_fill_preserve(cr);
    setColor(cr, kInk);
    cairo_set_line_width(cr, 1.0);
    cairo_stroke(cr);
    if (waypoint.timeSeconds) {
      const std::string text = fmt::format("{:g} s", *waypoint.timeSeconds);
      const glm::dvec2 at = *q + glm::dvec2(7.0, -7.0);
      if (labels.place(labelBox(cr, text, at, kWaypointText, HAlign::Left, VAlign::Baseline)))
        drawText(cr, text, at, kWaypointText, HAlign::Left, VAlign::Baseline);
    }
  }
}

}  // namespace

// Runs of consecutive frames, as [first, last] pairs.
std::vector<std::pair<int, int>> frameRuns(const std::vector<int>& frames) {
  std::vector<std::pair<int, int>> runs;
  for (int f : frames) {
    if (!runs.empty() && runs.back().second + 1 == f)
      runs.back().second = f;
    else
      runs.push_back({f, f});
  }
  return runs;
}

// A polyline through the samples' pixels (nothing: a gap), each segment in the colour of its
// speed; runs of one 8-bit colour are stroked as one path, so the line is as solid as a
// single stroke however short its segments.
void strokeBySpeed(cairo_t* cr, const std::vector<std::optional<glm::dvec2>>& pixels,
                   const PlotData& data, double width) {
  cairo_save(cr);
  cairo_set_line_width(cr, width);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  int currentCode = -1;
  auto flush = [&] {
    if (currentCode >= 0) {
      setColor(cr, viridis(currentCode / 255.0));
      cairo_stroke(cr);
    }
    currentCode = -1;
  };
  for (size_t k = 1; k < pixels.size(); ++k) {
    const auto& a = pixels[k - 1];
    const auto& b = pixels[k];
    if (!a || !b) {
      flush();
      continue;
    }
    const double mid = 0.5 * (data.samples[k - 1].speed + data.samples[k].speed);
    const int code = static_cast<int>(std::lround(255.0 * data.speedFraction(mid)));
    if (code != currentCode) {
      flush();
      currentCode = code;
      cairo_move_to(cr, a->x, a->y);
    }
    cairo_line_to(cr, b->x, b->y);
  }
  flush();
  cairo_restore(cr);
}

// What every view draws over its background, back to front; `ortho` is the orthographic
// view's mapping, or null for the perspective view.
void drawPathLayers(cairo_t* cr, const PanelView& view, const PlotData& data,
                    const OrthoMapping* ortho) {
  const bool labelWeights = ortho && ortho->view.kind == OrthoViewKind::Top;
  const Project& project = view.project;
  drawObjectBounds(cr, view, data);
  // The start and end labels (drawMarkers) are placed first; weights and frame numbers fill
  // in around them.
  LabelPlacer labels;
  for (const auto& [at, text] : startEndLabels(project, data))
    labels.place(labelBox(cr, text, at, kLabelText, HAlign::Left, VAlign::Baseline));
  if (ortho) drawObjectNames(cr, *ortho, data, labels);
  drawControlPolygon(cr, project, data, labelWeights, labels);
  drawNearVerticalStretches(cr, project, data);
  drawCurve(cr, project, data);
  drawFrameTicks(cr, project, data, labels);
  if (ortho)
    drawGazeGlyphs(cr, project, data);
  else
    drawFrustums(cr, project, data);
  drawMarkers(cr, project, data);
  // Over the start and end marks: the first and last waypoints sit on them.
  drawWaypointsAndTarget(cr, project, data, labels);
}

}  // namespace flypath::plot
