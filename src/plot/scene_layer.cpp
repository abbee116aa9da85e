#include "plot/scene_layer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>

#include <cairo.h>
#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "plot/draw_primitives.h"
#include "plot/plot_style.h"
#include "plot/scene_raster.h"

namespace flypath::plot {

namespace {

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

}  // namespace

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

}  // namespace flypath::plot
