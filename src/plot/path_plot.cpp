#include "plot/path_plot.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <cstdint>
#include <functional>
#include <future>
#include <memory>
#include <optional>

#include <cairo.h>
#include <fmt/format.h>
#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "core/error.h"
#include "plot/canvas.h"
#include "plot/colormap.h"
#include "plot/nice_ticks.h"
#include "plot/plot_samples.h"
#include "plot/scene_raster.h"

namespace flypath::plot {

namespace {

// Colours, none of them near the viridis scale (colormap.h), so the curve stays unmistakable.
const glm::dvec3 kInk{0.12, 0.12, 0.12};
const glm::dvec3 kMutedInk{0.40, 0.40, 0.40};
const glm::dvec3 kGridLine{0.90, 0.90, 0.90};
const glm::dvec3 kFrameLine{0.55, 0.55, 0.55};
const glm::dvec3 kControl{0.50, 0.50, 0.50};
const glm::dvec3 kGaze{0.84, 0.15, 0.16};
const glm::dvec3 kUp{0.12, 0.47, 0.71};
const glm::dvec3 kFallback{1.00, 0.50, 0.05};
const glm::dvec3 kNearVertical{0.89, 0.47, 0.76};
const glm::dvec3 kLookAt{0.55, 0.34, 0.29};
const glm::dvec3 kWaypoint{0.85, 0.15, 0.55};
const glm::dvec3 kBoundsLine{0.62, 0.62, 0.64};
// The scene's lightest grey (for the legend; drawSceneLayer shades below it).
const glm::dvec3 kSceneFill{0.90, 0.90, 0.91};

constexpr double kCurveWidth = 2.6;

const char* const kAxisNames[] = {"x", "y", "z"};

// A measured value for a label: 3 significant digits below 1000, whole numbers above, never
// an exponent for an ordinary size ("1e+03 s").
std::string quantity(double value) {
  if (std::abs(value) >= 1000.0 && std::abs(value) < 1e15) return fmt::format("{:.0f}", value);
  return fmt::format("{:.3g}", value);
}

// "1 frame", "3 frames".
std::string count(size_t n, const char* noun) {
  return fmt::format("{} {}{}", n, noun, n == 1 ? "" : "s");
}

// A panel's projection: a pixel, or nothing for a point the view cannot show (behind the
// perspective camera).
using Project = std::function<std::optional<glm::dvec2>(const glm::dvec3&)>;

Project projectOrtho(const OrthoMapping& m) {
  return [m](const glm::dvec3& p) -> std::optional<glm::dvec2> { return m.toPixel(p); };
}

Project projectPerspective(const PerspectiveMapping& m) {
  return [m](const glm::dvec3& p) { return m.toPixel(p); };
}

Bounds3 meshBounds(const geometry::TriangleMesh& mesh) {
  Bounds3 b;
  for (const glm::dvec3& p : mesh.positions) b.add(p);
  return b;
}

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

Bounds3 pathBounds(const PathPlotInput& input, const std::vector<CurveSample>& samples) {
  Bounds3 b;
  for (const CurveSample& s : samples) b.add(s.position);
  for (const glm::dvec3& p : input.path->curve.controlPoints()) b.add(p);
  if (input.path->camera.lookAt) b.add(*input.path->camera.lookAt);
  return b;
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

// ---- drawing helpers ----

void clipTo(cairo_t* cr, const PixelRect& r) {
  cairo_rectangle(cr, r.x, r.y, r.width, r.height);
  cairo_clip(cr);
}

void strokeLine(cairo_t* cr, glm::dvec2 a, glm::dvec2 b, const glm::dvec3& color, double width,
                double alpha = 1.0) {
  cairo_move_to(cr, a.x, a.y);
  cairo_line_to(cr, b.x, b.y);
  setColor(cr, color, alpha);
  cairo_set_line_width(cr, width);
  cairo_stroke(cr);
}

void circle(cairo_t* cr, glm::dvec2 c, double radius) {
  cairo_new_sub_path(cr);
  cairo_arc(cr, c.x, c.y, radius, 0.0, 2.0 * M_PI);
}

// A polyline as a path (not stroked), broken where a point is missing.
void polylinePath(cairo_t* cr, const std::vector<std::optional<glm::dvec2>>& points) {
  bool started = false;
  for (const auto& q : points) {
    if (!q) {
      started = false;
      continue;
    }
    if (started)
      cairo_line_to(cr, q->x, q->y);
    else
      cairo_move_to(cr, q->x, q->y);
    started = true;
  }
}

void ring(cairo_t* cr, glm::dvec2 c, double radius, const glm::dvec3& color, double width) {
  circle(cr, c, radius);
  setColor(cr, color);
  cairo_set_line_width(cr, width);
  cairo_stroke(cr);
}

void arrow(cairo_t* cr, glm::dvec2 from, glm::dvec2 to, const glm::dvec3& color, double width) {
  strokeLine(cr, from, to, color, width);
  const glm::dvec2 d = to - from;
  const double length = glm::length(d);
  if (length < 4.0) return;
  const glm::dvec2 u = d / length;
  const glm::dvec2 n(-u.y, u.x);
  const double head = std::min(7.0, 0.45 * length);
  cairo_move_to(cr, to.x, to.y);
  const glm::dvec2 l = to - head * u + 0.45 * head * n;
  const glm::dvec2 r = to - head * u - 0.45 * head * n;
  cairo_line_to(cr, l.x, l.y);
  cairo_line_to(cr, r.x, r.y);
  cairo_close_path(cr);
  setColor(cr, color);
  cairo_fill(cr);
}

void diamond(cairo_t* cr, glm::dvec2 c, double size, const glm::dvec3& color) {
  cairo_move_to(cr, c.x, c.y - size);
  cairo_line_to(cr, c.x + size, c.y);
  cairo_line_to(cr, c.x, c.y + size);
  cairo_line_to(cr, c.x - size, c.y);
  cairo_close_path(cr);
  setColor(cr, color);
  cairo_fill(cr);
}

void cross(cairo_t* cr, glm::dvec2 c, double size, const glm::dvec3& color, double width) {
  strokeLine(cr, c + glm::dvec2(-size, -size), c + glm::dvec2(size, size), color, width);
  strokeLine(cr, c + glm::dvec2(-size, size), c + glm::dvec2(size, -size), color, width);
}

const TextStyle kTickText{10.0, false, kMutedInk};

// Labels that would overlap one already placed in a panel are left out: frame numbers crowd
// where the camera moves slowly, and a legible subset beats an unreadable smudge.
class LabelPlacer {
 public:
  bool place(const PixelRect& r) {
    for (const PixelRect& p : placed_)
      if (r.x < p.right() && p.x < r.right() && r.y < p.bottom() && p.y < r.bottom()) return false;
    placed_.push_back(r);
    return true;
  }

 private:
  std::vector<PixelRect> placed_;
};

// The box of a one-line label of `style` drawn at `at` with the given alignment.
PixelRect labelBox(cairo_t* cr, const std::string& text, glm::dvec2 at, const TextStyle& style,
                   HAlign h, VAlign v) {
  const double w = textWidth(cr, text, style) + 2.0;
  const double height = style.size * 1.15;
  const double x = h == HAlign::Left ? at.x : h == HAlign::Centre ? at.x - 0.5 * w : at.x - w;
  const double y = v == VAlign::Top      ? at.y
                   : v == VAlign::Middle ? at.y - 0.5 * height
                                         : at.y - 0.8 * height;
  return {x, y, w, height};
}
const TextStyle kLabelText{11.0, false, kInk};
const TextStyle kWaypointText{10.5, true, glm::dvec3(0.6, 0.08, 0.38)};
const TextStyle kPanelTitle{12.0, true, kInk};

// ---- the scene ----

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

PanelView orthoPanelView(const OrthoMapping& m) {
  const SignedAxis toward = m.view.towardViewer;
  return {projectOrtho(m), false, [](const glm::dvec3&) { return 1.0; },
          [toward](const glm::dvec3& p) { return -toward.of(p); },
          [v = toward.vector()](const glm::dvec3&) { return v; }};
}

PanelView perspectivePanelView(const PerspectiveMapping& m) {
  // Clipped a little beyond the projection's own near limit, so clipped points project.
  return {projectPerspective(m), true,
          [m](const glm::dvec3& p) { return m.depth(p) - 2.0 * m.nearDistance; },
          [m](const glm::dvec3& p) { return m.depth(p); },
          [eye = m.eye](const glm::dvec3& p) { return glm::normalize(eye - p); }};
}

// The part of the polygon in front of the near plane (Sutherland-Hodgman against one plane).
std::vector<glm::dvec3> clipToFront(const std::vector<glm::dvec3>& polygon, const PanelView& view) {
  std::vector<glm::dvec3> out;
  for (size_t k = 0; k < polygon.size(); ++k) {
    const glm::dvec3& a = polygon[k];
    const glm::dvec3& b = polygon[(k + 1) % polygon.size()];
    const double da = view.inFront(a), db = view.inFront(b);
    if (da > 0.0) out.push_back(a);
    if ((da > 0.0) != (db > 0.0)) out.push_back(a + (b - a) * (da / (da - db)));
  }
  return out;
}

// A world-space segment, clipped to the near plane, as a path (not stroked).
void segmentPath(cairo_t* cr, glm::dvec3 a, glm::dvec3 b, const PanelView& view) {
  const double da = view.inFront(a), db = view.inFront(b);
  if (da <= 0.0 && db <= 0.0) return;
  if (da <= 0.0) a = a + (b - a) * (da / (da - db));
  if (db <= 0.0) b = b + (a - b) * (db / (db - da));
  const auto p = view.project(a), q = view.project(b);
  if (!p || !q) return;
  cairo_move_to(cr, p->x, p->y);
  cairo_line_to(cr, q->x, q->y);
}

// The objects, flat-shaded in neutral greys with a depth buffer (the nearest triangle of each
// pixel shows; plot/scene_raster.h), into an offscreen image at twice the panel's resolution
// without antialiasing (separately antialiased neighbours would show seams), then scaled down
// with a box filter into the panel: smooth edges, no seams. The cost is the triangles'
// projection plus the pixels they cover, not a path fill per triangle. An image
// rather than paths also keeps an SVG or PDF of a million-triangle scene small. The path is
// drawn over it, never hidden.
//
// Each panel's layer is drawn on its own thread (Cairo objects are not shared between them):
// the layers are the cost of a plot of a large scene.
using SceneLayer = std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)>;
constexpr double kSceneSupersample = 2.0;

SceneLayer renderSceneLayer(const PixelRect& panel, const PanelView& view, const PlotData& data) {
  if (data.input.objects.empty()) return SceneLayer(nullptr, cairo_surface_destroy);
  const int w = std::max(1, static_cast<int>(std::ceil(panel.width * kSceneSupersample)));
  const int h = std::max(1, static_cast<int>(std::ceil(panel.height * kSceneSupersample)));
  SceneRaster raster(w, h);
  // The layer's pixel of a panel point, and the depth key the raster orders by (affine in
  // screen space: depth for parallel projection, -1 / depth for perspective).
  const auto toLayer = [&](const glm::dvec2& q) {
    return (q - glm::dvec2(panel.x, panel.y)) * kSceneSupersample;
  };
  const auto keyOf = [&](const glm::dvec3& p) {
    const double d = view.depth(p);
    return view.perspective ? -1.0 / d : d;
  };
  for (size_t k = 0; k < data.input.objects.size(); ++k) {
    const geometry::TriangleMesh& mesh = *data.input.objects[k].mesh;
    struct Vertex {
      glm::dvec2 pixel;
      double key = 0.0;
      bool drawable = false;
    };
    std::vector<Vertex> vertices(mesh.positions.size());
    for (size_t v = 0; v < mesh.positions.size(); ++v)
      if (view.inFront(mesh.positions[v]) > 0.0)
        if (const auto q = view.project(mesh.positions[v]))
          vertices[v] = Vertex{toLayer(*q), keyOf(mesh.positions[v]), true};
    // Neighbouring objects alternate between two base greys, so they separate.
    const double base = k % 2 == 0 ? kSceneFill.x : kSceneFill.x - 0.06;
    for (const glm::uvec3& tri : mesh.triangles) {
      const glm::dvec3& pa = mesh.positions[tri.x];
      const glm::dvec3& pb = mesh.positions[tri.y];
      const glm::dvec3& pc = mesh.positions[tri.z];
      std::array<glm::dvec2, 4> corners;
      std::array<double, 4> keys;
      int count = 0;
      if (vertices[tri.x].drawable && vertices[tri.y].drawable && vertices[tri.z].drawable) {
        for (unsigned v : {tri.x, tri.y, tri.z}) {
          corners[size_t(count)] = vertices[v].pixel;
          keys[size_t(count++)] = vertices[v].key;
        }
      } else {
        // Across the near plane (a ground plane under the perspective camera): the part in
        // front, rather than nothing.
        for (const glm::dvec3& p : clipToFront({pa, pb, pc}, view))
          if (const auto q = view.project(p); q && count < 4) {
            corners[size_t(count)] = toLayer(*q);
            keys[size_t(count++)] = keyOf(p);
          }
        if (count < 3) continue;
      }
      // Outside the layer: nothing to paint.
      glm::dvec2 lo = corners[0], hi = corners[0];
      for (int c = 1; c < count; ++c) {
        lo = glm::min(lo, corners[size_t(c)]);
        hi = glm::max(hi, corners[size_t(c)]);
      }
      if (hi.x < 0.0 || lo.x > w || hi.y < 0.0 || lo.y > h) continue;
      const glm::dvec3 centroid = (pa + pb + pc) / 3.0;
      const glm::dvec3 n = glm::cross(pb - pa, pc - pa);
      const double length = glm::length(n);
      // Two-sided Lambert under a light at the viewer: faces turned away from the view are
      // darker, so shapes read.
      const double facing =
          length > 0.0 ? std::abs(glm::dot(n / length, view.towardViewer(centroid))) : 1.0;
      const double grey = base * (0.70 + 0.30 * facing);
      raster.fill(corners.data(), keys.data(), count, glm::dvec3(grey, grey, grey + 0.01));
    }
  }
  SceneLayer layer(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h), cairo_surface_destroy);
  cairo_surface_flush(layer.get());
  unsigned char* bytes = cairo_image_surface_get_data(layer.get());
  const int stride = cairo_image_surface_get_stride(layer.get());
  for (int y = 0; y < h; ++y)
    std::memcpy(bytes + std::ptrdiff_t(y) * stride, raster.pixels().data() + std::size_t(y) * w,
                std::size_t(w) * sizeof(std::uint32_t));
  cairo_surface_mark_dirty(layer.get());
  return layer;
}

void paintSceneLayer(cairo_t* cr, const PixelRect& panel, cairo_surface_t* layer) {
  if (!layer) return;
  cairo_save(cr);
  cairo_translate(cr, panel.x, panel.y);
  cairo_scale(cr, 1.0 / kSceneSupersample, 1.0 / kSceneSupersample);
  cairo_set_source_surface(cr, layer, 0.0, 0.0);
  cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_GOOD);
  cairo_paint(cr);
  cairo_restore(cr);
}

// The objects' bounds: a rectangle in an orthographic view, a box in the perspective one.
void drawObjectBounds(cairo_t* cr, const PanelView& view, const PlotData& data) {
  cairo_save(cr);
  const double dash[] = {4.0, 3.0};
  cairo_set_dash(cr, dash, 2, 0.0);
  for (const Bounds3& b : data.objectBounds) {
    if (b.empty()) continue;
    for (int edge = 0; edge < 12; ++edge) {
      // Edge `edge` runs along axis edge / 4; the other two coordinates are lo or hi by the
      // bits of edge % 4.
      const int axis = edge / 4;
      glm::dvec3 p0, p1;
      for (int i = 0, bit = 0; i < 3; ++i) {
        if (i == axis) {
          p0[i] = b.lo[i];
          p1[i] = b.hi[i];
        } else {
          p0[i] = p1[i] = ((edge % 4) >> bit++) & 1 ? b.hi[i] : b.lo[i];
        }
      }
      segmentPath(cr, p0, p1, view);
    }
    setColor(cr, kBoundsLine);
    cairo_set_line_width(cr, 0.8);
    cairo_stroke(cr);
  }
  cairo_restore(cr);
}

// The names the scene file gives its objects (not the "objects[3]" of unnamed ones), at the
// bounds' top-left corner in an orthographic view.
void drawObjectNames(cairo_t* cr, const OrthoMapping& m, const PlotData& data,
                     LabelPlacer& labels) {
  const TextStyle style{9.5, false, kMutedInk};
  for (size_t k = 0; k < data.objectBounds.size(); ++k) {
    const std::string& name = data.input.objects[k].name;
    const Bounds3& b = data.objectBounds[k];
    if (b.empty() || name.empty() || name.rfind("objects[", 0) == 0) continue;
    const auto [lo, hi] = projectedBounds(m.view, b);
    const glm::dvec2 at(m.pixelX(lo.x) + 2.0, m.pixelY(hi.y) - 3.0);
    if (m.panel.contains(at) &&
        labels.place(labelBox(cr, name, at, style, HAlign::Left, VAlign::Baseline)))
      drawText(cr, name, at, style);
  }
}

// ---- the path ----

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

// ---- panels ----

void drawPanelFrame(cairo_t* cr, const PixelRect& r) {
  cairo_rectangle(cr, r.x + 0.5, r.y + 0.5, r.width - 1.0, r.height - 1.0);
  setColor(cr, kFrameLine);
  cairo_set_line_width(cr, 1.0);
  cairo_stroke(cr);
}

// The ticks of both axes of an orthographic panel: one step for both (the scale is the same
// both ways), about one tick per 70 pixels.
std::pair<Ticks, Ticks> orthoTicks(const OrthoMapping& m) {
  const glm::dvec2 hr = m.horizontalRange();
  const glm::dvec2 vr = m.verticalRange();
  const double span = std::max(hr.y - hr.x, vr.y - vr.x);
  const double pixels = std::max(m.panel.width, m.panel.height);
  const double step = niceTicks(0.0, span, std::max(2, static_cast<int>(pixels / 70.0))).step;
  return {ticksWithStep(hr.x, hr.y, step), ticksWithStep(vr.x, vr.y, step)};
}

void drawOrthoGrid(cairo_t* cr, const OrthoMapping& m, const Ticks& h, const Ticks& v) {
  const PixelRect& r = m.panel;
  for (double value : h.values)
    strokeLine(cr, {m.pixelX(value), r.y}, {m.pixelX(value), r.bottom()}, kGridLine, 1.0);
  for (double value : v.values)
    strokeLine(cr, {r.x, m.pixelY(value)}, {r.right(), m.pixelY(value)}, kGridLine, 1.0);
}

// Tick labels give world coordinates: along a negative axis (-z across, for a camera.up of
// -z) they decrease to the right or upward.
void drawOrthoTickLabels(cairo_t* cr, const OrthoMapping& m, const Ticks& h, const Ticks& v) {
  const PixelRect& r = m.panel;
  for (double value : h.values) {
    const double x = m.pixelX(value);
    strokeLine(cr, {x, r.bottom()}, {x, r.bottom() + 4.0}, kFrameLine, 1.0);
    drawText(cr, tickLabel(m.view.horizontal.sign * value, h.step), {x, r.bottom() + 6.0},
             kTickText, HAlign::Centre, VAlign::Top);
  }
  for (double value : v.values) {
    const double y = m.pixelY(value);
    strokeLine(cr, {r.x - 4.0, y}, {r.x, y}, kFrameLine, 1.0);
    drawText(cr, tickLabel(m.view.vertical.sign * value, v.step), {r.x - 6.0, y}, kTickText,
             HAlign::Right, VAlign::Middle);
  }
  const TextStyle axisText{11.0, true, kMutedInk};
  drawText(cr, kAxisNames[m.view.horizontal.axis], {r.right(), r.bottom() + 20.0}, axisText,
           HAlign::Right, VAlign::Top);
  drawText(cr, kAxisNames[m.view.vertical.axis], {r.x - 44.0, r.y}, axisText, HAlign::Left,
           VAlign::Top);
}

void drawPanelTitle(cairo_t* cr, const PixelRect& r, const std::string& title,
                    const std::string& detail) {
  drawText(cr, title, {r.x, r.y - 7.0}, kPanelTitle);
  drawText(cr, detail, {r.x + textWidth(cr, title, kPanelTitle) + 8.0, r.y - 7.0}, kTickText);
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

void drawOrthoPanel(cairo_t* cr, const OrthoMapping& m, const PlotData& data,
                    cairo_surface_t* sceneLayer) {
  const PixelRect& r = m.panel;
  drawPanelTitle(
      cr, r, m.view.name,
      fmt::format("{} right, {} up, looking along {}; scene units", m.view.horizontal.name(),
                  m.view.vertical.name(), (-m.view.towardViewer).name()));
  const auto [h, v] = orthoTicks(m);
  cairo_save(cr);
  clipTo(cr, r);
  drawOrthoGrid(cr, m, h, v);
  const PanelView view = orthoPanelView(m);
  paintSceneLayer(cr, r, sceneLayer);
  drawPathLayers(cr, view, data, &m);
  cairo_restore(cr);
  drawOrthoTickLabels(cr, m, h, v);
  drawPanelFrame(cr, r);
}

// A grid on the ground (the lowest level of the view bounds) for depth, and the world axes
// as a small triad in the corner.
void drawPerspectiveGround(cairo_t* cr, const PanelView& view, const PlotData& data) {
  const Bounds3& b = data.layout.viewBounds;
  const WorldFrame& frame = data.layout.frame;
  const auto range = [&](const SignedAxis& axis) {
    const double p = axis.of(b.lo), q = axis.of(b.hi);
    return glm::dvec2(std::min(p, q), std::max(p, q));
  };
  const glm::dvec2 ra = range(frame.a), rb = range(frame.b);
  const double ground = range(frame.up).x;
  const double step = std::max(niceTicks(ra.x, ra.y, 8).step, niceTicks(rb.x, rb.y, 8).step);
  const double loA = std::floor(ra.x / step) * step, hiA = std::ceil(ra.y / step) * step;
  const double loB = std::floor(rb.x / step) * step, hiB = std::ceil(rb.y / step) * step;
  for (double u = loA; u <= hiA + 1e-9 * step; u += step)
    segmentPath(cr, frame.point(u, loB, ground), frame.point(u, hiB, ground), view);
  for (double v = loB; v <= hiB + 1e-9 * step; v += step)
    segmentPath(cr, frame.point(loA, v, ground), frame.point(hiA, v, ground), view);
  setColor(cr, kGridLine);
  cairo_set_line_width(cr, 1.0);
  cairo_stroke(cr);
}

void drawAxisTriad(cairo_t* cr, const PerspectiveMapping& m) {
  const glm::dvec2 origin(m.panel.x + 34.0, m.panel.bottom() - 30.0);
  for (int axis = 0; axis < 3; ++axis) {
    glm::dvec3 e(0.0);
    e[axis] = 1.0;
    // The axis direction on screen (orthographic at the triad, which is small).
    const glm::dvec2 d(glm::dot(e, m.right), -glm::dot(e, m.up));
    const glm::dvec2 tip = origin + 20.0 * d;
    arrow(cr, origin, tip, kMutedInk, 1.2);
    const double length = glm::length(d);
    const glm::dvec2 labelAt =
        length > 1e-3 ? origin + (20.0 + 8.0) * d : origin + glm::dvec2(6.0, -6.0);
    drawText(cr, kAxisNames[axis], labelAt, TextStyle{10.0, true, kMutedInk}, HAlign::Centre,
             VAlign::Middle);
  }
}

void drawPerspectivePanel(cairo_t* cr, const PlotData& data, cairo_surface_t* sceneLayer) {
  const PerspectiveMapping& m = data.layout.perspective;
  const PixelRect& r = m.panel;
  drawPanelTitle(cr, r, "perspective", "frustums at the gaze frames, ground grid");
  cairo_save(cr);
  clipTo(cr, r);
  drawPerspectiveGround(cr, perspectivePanelView(m), data);
  const PanelView view = perspectivePanelView(m);
  paintSceneLayer(cr, r, sceneLayer);
  drawPathLayers(cr, view, data, nullptr);
  drawAxisTriad(cr, m);
  cairo_restore(cr);
  drawPanelFrame(cr, r);
}

void drawColorBar(cairo_t* cr, const PlotData& data) {
  const PixelRect& r = data.layout.colorBar;
  drawText(cr, "speed", {r.x, r.y - 20.0}, TextStyle{11.0, true, kInk});
  drawText(cr, "units/s", {r.x, r.y - 7.0}, kTickText);
  if (data.constantSpeed()) {
    cairo_rectangle(cr, r.x, r.y, r.width, r.height);
    setColor(cr, viridis(0.5));
    cairo_fill(cr);
    drawText(cr, fmt::format("{:.4g}", data.speedLo), {r.right() + 5.0, r.centre().y}, kTickText,
             HAlign::Left, VAlign::Middle);
    drawText(cr, "constant", {r.right() + 5.0, r.centre().y + 13.0}, kTickText, HAlign::Left,
             VAlign::Middle);
  } else {
    // Cairo interpolates gradient stops linearly in sRGB, as viridis() does between anchors:
    // the bar shows exactly the curve's colours.
    cairo_pattern_t* gradient = cairo_pattern_create_linear(0.0, r.bottom(), 0.0, r.y);
    for (int k = 0; k <= 8; ++k) {
      const glm::dvec3 c = viridis(k / 8.0);
      cairo_pattern_add_color_stop_rgb(gradient, k / 8.0, c.x, c.y, c.z);
    }
    cairo_rectangle(cr, r.x, r.y, r.width, r.height);
    cairo_set_source(cr, gradient);
    cairo_fill(cr);
    cairo_pattern_destroy(gradient);
    const Ticks ticks = niceTicks(data.speedLo, data.speedHi, 8);
    for (double value : ticks.values) {
      const double y =
          r.bottom() - (value - data.speedLo) / (data.speedHi - data.speedLo) * r.height;
      strokeLine(cr, {r.right(), y}, {r.right() + 4.0, y}, kFrameLine, 1.0);
      drawText(cr, tickLabel(value, ticks.step), {r.right() + 6.0, y}, kTickText, HAlign::Left,
               VAlign::Middle);
    }
  }
  cairo_rectangle(cr, r.x + 0.5, r.y + 0.5, r.width - 1.0, r.height - 1.0);
  setColor(cr, kFrameLine);
  cairo_set_line_width(cr, 1.0);
  cairo_stroke(cr);
}

// ---- strip charts ----

struct ChartSeries {
  std::string title;
  std::string unit;
  std::function<double(const CurveSample&)> value;  // NaN: no value
  bool colouredBySpeed = false;
};

void drawStripChart(cairo_t* cr, const PixelRect& r, const ChartSeries& series,
                    const PlotData& data, bool timeLabels) {
  const path::PathSummary& summary = data.input.sampled->summary;
  const double duration = std::max(summary.durationSeconds, 1e-12);
  // The range: from 0 to the largest value, or, where a few values spike far above the rest
  // (the curvature next to a cusp), to twice the 95th percentile, the spikes drawn clipped.
  std::vector<double> values;
  for (const CurveSample& s : data.samples)
    if (const double v = series.value(s); std::isfinite(v)) values.push_back(v);
  std::sort(values.begin(), values.end());
  double top = values.empty() ? 1.0 : values.back();
  bool clipped = false;
  if (!values.empty()) {
    const double p95 = values[static_cast<size_t>(0.95 * (values.size() - 1))];
    if (p95 > 0.0 && top > 10.0 * p95) {
      top = 2.0 * p95;
      clipped = true;
    }
  }
  if (!(top > 0.0)) top = 1.0;
  top *= 1.08;

  drawPanelTitle(cr, r, series.title,
                 series.unit + (clipped ? fmt::format("; clipped at {:.3g}", top) : ""));
  auto xOf = [&](double time) { return r.x + time / duration * r.width; };
  auto yOf = [&](double v) { return r.bottom() - std::min(v, top) / top * r.height; };
  const Ticks tt = niceTicks(0.0, duration, std::max(2, static_cast<int>(r.width / 90.0)));
  // At least two ticks, so the axis has a scale (a step just above `top` would leave "0").
  Ticks tv = niceTicks(0.0, top, std::max(2, static_cast<int>(r.height / 28.0)));
  for (int target = 3; tv.values.size() < 2 && target < 20; ++target)
    tv = niceTicks(0.0, top, target);
  cairo_save(cr);
  clipTo(cr, r);
  for (double t : tt.values) strokeLine(cr, {xOf(t), r.y}, {xOf(t), r.bottom()}, kGridLine, 1.0);
  for (double v : tv.values) strokeLine(cr, {r.x, yOf(v)}, {r.right(), yOf(v)}, kGridLine, 1.0);
  const std::vector<path::CameraFrame>& frames = data.input.sampled->frames;
  for (const auto& [first, last] : frameRuns(summary.nearVerticalFrames)) {
    // A run covers its frames' times, and at least 2 pixels.
    const double x0 = xOf(frames[static_cast<size_t>(first)].timeSeconds);
    const double x1 = std::max(xOf(frames[static_cast<size_t>(last)].timeSeconds), x0 + 2.0);
    cairo_rectangle(cr, x0, r.y, x1 - x0, r.height);
    setColor(cr, kNearVertical, 0.35);
    cairo_fill(cr);
  }
  for (int f : summary.velocityFallbackFrames) {
    const double x = xOf(frames[static_cast<size_t>(f)].timeSeconds);
    strokeLine(cr, {x, r.y}, {x, r.bottom()}, kFallback, 2.0);
  }
  for (int f : summary.gazeJumpFrames) {
    const double x = xOf(frames[static_cast<size_t>(f)].timeSeconds);
    cross(cr, {x, r.y + 6.0}, 4.0, kGaze, 1.6);
  }
  std::vector<std::optional<glm::dvec2>> pixels;
  for (const CurveSample& s : data.samples) {
    const double v = series.value(s);
    pixels.push_back(std::isfinite(v) ? std::optional(glm::dvec2(xOf(s.timeSeconds), yOf(v)))
                                      : std::nullopt);
  }
  if (series.colouredBySpeed) {
    strokeBySpeed(cr, pixels, data, 2.0);
  } else {
    polylinePath(cr, pixels);
    setColor(cr, kInk);
    cairo_set_line_width(cr, 1.8);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_stroke(cr);
  }
  cairo_new_path(cr);
  cairo_restore(cr);
  for (double v : tv.values)
    drawText(cr, tickLabel(v, tv.step), {r.x - 6.0, yOf(v)}, kTickText, HAlign::Right,
             VAlign::Middle);
  if (timeLabels) {
    for (double t : tt.values)
      drawText(cr, tickLabel(t, tt.step), {xOf(t), r.bottom() + 5.0}, kTickText, HAlign::Centre,
               VAlign::Top);
    drawText(cr, "time (s)", {r.right(), r.bottom() + 19.0}, TextStyle{11.0, true, kMutedInk},
             HAlign::Right, VAlign::Top);
  }
  drawPanelFrame(cr, r);
}

// ---- title and legend ----

std::string curveDescription(const path::CameraPath& path) {
  const path::PathCurve& curve = path.curve;
  const size_t n = curve.controlPoints().size();
  switch (curve.type()) {
    case path::CurveType::Bezier:
      return fmt::format("Bezier curve, degree {}, {} control points", n - 1, n);
    case path::CurveType::BSpline:
      return fmt::format("B-spline, order {}, {} control points", curve.order(), n);
    case path::CurveType::Nurbs:
      break;
  }
  return fmt::format("NURBS curve, order {}, {} weighted control points", curve.order(), n);
}

void drawTitle(cairo_t* cr, const PlotData& data) {
  const PixelRect& r = data.layout.title;
  const path::CameraPath& path = *data.input.path;
  const path::PathSummary& s = data.input.sampled->summary;
  std::string title = data.input.pathFile;
  if (!data.input.sceneFile.empty()) title += "   in   " + data.input.sceneFile;
  drawText(cr, title, {r.x, r.y}, TextStyle{18.0, true, kInk}, HAlign::Left, VAlign::Top);
  std::string timing = fmt::format("{} timing", path::timingName(path.timing));
  if (path.easing != path::Easing::None)
    timing += fmt::format(", ease {}", path::easingName(path.easing));
  const std::string line = fmt::format(
      "{}  |  length {} units  |  {} s at {:g} fps  |  {}  |  {}  |  speed {} ... "
      "{} units/s  |  fov {} deg",
      curveDescription(path), quantity(s.length), quantity(s.durationSeconds), s.fps,
      count(size_t(s.frameCount), "frame"), timing, quantity(s.minSpeed), quantity(s.maxSpeed),
      s.minFovYDegrees == s.maxFovYDegrees
          ? fmt::format("{:g}", s.minFovYDegrees)
          : fmt::format("{:g} ... {:g}", s.minFovYDegrees, s.maxFovYDegrees));
  // As large as fits the width, from 12 down to 8 points.
  double size = 12.0;
  while (size > 8.0 && textWidth(cr, line, TextStyle{size, false, kInk}) > r.width) size -= 0.5;
  drawText(cr, line, {r.x, r.y + 28.0}, TextStyle{size, false, kInk}, HAlign::Left, VAlign::Top);
}

void drawLegend(cairo_t* cr, const PlotData& data) {
  const PixelRect& r = data.layout.legend;
  const path::PathSummary& s = data.input.sampled->summary;
  struct Entry {
    std::function<void(glm::dvec2)> glyph;  // drawn in a 22 x 12 box centred at the point
    std::string text;
  };
  std::vector<Entry> entries;
  entries.push_back({[&](glm::dvec2 c) {
                       cairo_save(cr);
                       cairo_set_line_width(cr, kCurveWidth);
                       cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
                       for (int k = 0; k < 4; ++k) {
                         setColor(cr, viridis(k / 3.0));
                         cairo_move_to(cr, c.x - 10.0 + 5.0 * k, c.y);
                         cairo_line_to(cr, c.x - 5.0 + 5.0 * k, c.y);
                         cairo_stroke(cr);
                       }
                       cairo_restore(cr);
                     },
                     "curve, coloured by speed"});
  entries.push_back({[&](glm::dvec2 c) {
                       circle(cr, c, 3.5);
                       setColor(cr, glm::dvec3(1.0));
                       cairo_fill_preserve(cr);
                       setColor(cr, kControl);
                       cairo_set_line_width(cr, 1.1);
                       cairo_stroke(cr);
                     },
                     "control points (area ~ weight)"});
  if (!data.knots.empty())
    entries.push_back({[&](glm::dvec2 c) { diamond(cr, c, 4.0, kInk); }, "knots"});
  entries.push_back({[&](glm::dvec2 c) {
                       strokeLine(cr, c - glm::dvec2(0.0, 5.0), c + glm::dvec2(0.0, 5.0), kInk,
                                  1.0);
                     },
                     fmt::format("frame ticks every {}", data.tickEvery)});
  entries.push_back({[&](glm::dvec2 c) {
                       arrow(cr, c - glm::dvec2(10.0, 0.0), c + glm::dvec2(10.0, 0.0), kGaze, 1.6);
                     },
                     fmt::format("gaze every {} frames", data.gazeEvery)});
  entries.push_back({[&](glm::dvec2 c) {
                       strokeLine(cr, c + glm::dvec2(0.0, 5.0), c - glm::dvec2(0.0, 4.0), kUp, 1.3);
                       circle(cr, c - glm::dvec2(0.0, 4.0), 2.0);
                       setColor(cr, kUp);
                       cairo_fill(cr);
                     },
                     "up"});
  entries.push_back({[&](glm::dvec2 c) { ring(cr, c, 5.0, kFallback, 2.0); },
                     "vanishing velocity: " + count(s.velocityFallbackFrames.size(), "frame")});
  entries.push_back(
      {[&](glm::dvec2 c) {
         strokeLine(cr, c - glm::dvec2(9.0, 0.0), c + glm::dvec2(9.0, 0.0), kNearVertical, 8.0,
                    0.55);
       },
       "up not level (near vertical): " + count(s.nearVerticalFrames.size(), "frame")});
  if (!s.gazeJumpFrames.empty())
    entries.push_back({[&](glm::dvec2 c) { cross(cr, c, 4.5, kGaze, 2.0); },
                       "gaze jumps: " + count(s.gazeJumpFrames.size(), "frame")});
  if (!data.input.objects.empty())
    entries.push_back({[&](glm::dvec2 c) {
                         cairo_rectangle(cr, c.x - 9.0, c.y - 5.0, 18.0, 10.0);
                         setColor(cr, kSceneFill);
                         cairo_fill(cr);
                       },
                       "scene: " + count(data.input.objects.size(), "object")});

  // One row if it fits at 9 points or more, else two rows, the text shrinking until they fit.
  const auto entryWidth = [&](const Entry& e, double size) {
    return 26.0 + textWidth(cr, e.text, TextStyle{size, false, kInk}) + 16.0;
  };
  const auto rowsAt = [&](double size, int maxRows) {
    std::vector<std::vector<const Entry*>> rows(1);
    double x = 0.0;
    for (const Entry& e : entries) {
      const double width = entryWidth(e, size);
      if (x + width > r.width && !rows.back().empty()) {
        if (static_cast<int>(rows.size()) == maxRows)
          return std::vector<std::vector<const Entry*>>{};
        rows.emplace_back();
        x = 0.0;
      }
      rows.back().push_back(&e);
      x += width;
    }
    return rows;
  };
  double size = 11.0;
  std::vector<std::vector<const Entry*>> rows;
  for (; size >= 9.0 && rows.empty(); size -= 0.5) rows = rowsAt(size, 1);
  if (rows.empty())
    for (size = 11.0; size >= 6.0 && rows.empty(); size -= 0.5) rows = rowsAt(size, 2);
  if (rows.empty()) rows = rowsAt(6.0, 99);
  size += 0.5;  // the loops stepped once past the size that fits
  const TextStyle style{size, false, kInk};
  const double rowHeight = r.height / static_cast<double>(std::max<size_t>(rows.size(), 2));
  for (size_t row = 0; row < rows.size(); ++row) {
    double x = r.x;
    const double y = rows.size() == 1 ? r.centre().y : r.y + (row + 0.5) * rowHeight;
    for (const Entry* e : rows[row]) {
      e->glyph({x + 11.0, y});
      drawText(cr, e->text, {x + 26.0, y}, style, HAlign::Left, VAlign::Middle);
      x += entryWidth(*e, size);
    }
  }
}

}  // namespace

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
