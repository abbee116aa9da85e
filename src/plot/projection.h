#pragma once

// From world space to the pixels of a plot panel: the three orthographic views (top, front,
// side) and the perspective view. Pixel coordinates are Cairo's: x to the right, y down,
// the origin at the top-left corner of the picture, pixel (i, j) covering [i, i+1) x [j, j+1).

#include <optional>
#include <string>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace flypath::plot {

struct PixelRect {
  double x = 0.0;  // left
  double y = 0.0;  // top
  double width = 0.0;
  double height = 0.0;

  double right() const { return x + width; }
  double bottom() const { return y + height; }
  glm::dvec2 centre() const { return {x + 0.5 * width, y + 0.5 * height}; }
  bool contains(const glm::dvec2& p) const {
    return p.x >= x && p.x <= right() && p.y >= y && p.y <= bottom();
  }
  PixelRect inset(double margin) const {
    return {x + margin, y + margin, width - 2.0 * margin, height - 2.0 * margin};
  }
};

// Axis-aligned world bounds.
struct Bounds3 {
  glm::dvec3 lo{1e300};
  glm::dvec3 hi{-1e300};

  bool empty() const { return !(lo.x <= hi.x && lo.y <= hi.y && lo.z <= hi.z); }
  void add(const glm::dvec3& p);
  void add(const Bounds3& b);
  glm::dvec3 centre() const { return 0.5 * (lo + hi); }
  glm::dvec3 extent() const { return hi - lo; }
};

enum class OrthoViewKind { Top, Front, Side };

// Which world axes a view shows. With the world up axis k (the coordinate axis closest to
// camera.up) and a = (k+1) mod 3, b = (k+2) mod 3, so that (a, b, k) is right-handed:
//   top    looks down -k: a to the right, b up the page;
//   front  looks along +b (from the -b side): a to the right, k up;
//   side   looks along -a (from the +a side): b to the right, k up.
// For z up: top shows (x, y), front (x, z), side (y, z) -- the top view above the front
// view and the side view to its right, as in a third-angle drawing, so the views line up.
struct OrthoView {
  OrthoViewKind kind = OrthoViewKind::Top;
  int horizontalAxis = 0;  // world axis index shown left to right
  int verticalAxis = 1;    // world axis index shown bottom to top
  std::string name;        // "top", "front", "side"
};

// The world axis (0, 1, 2) closest to `up`.
int dominantAxis(const glm::dvec3& up);
OrthoView orthoView(OrthoViewKind kind, int upAxis);
// "x", "y" or "z".
const char* axisName(int axis);

// An orthographic view drawn into a panel at `pixelsPerUnit`, equal in both directions (equal
// aspect: a circle stays a circle), with the world point `worldCentre` (its horizontal and
// vertical coordinates) at the centre of `panel`.
struct OrthoMapping {
  OrthoView view;
  PixelRect panel;
  glm::dvec2 worldCentre{0.0};  // (horizontal, vertical) world coordinates
  double pixelsPerUnit = 1.0;

  glm::dvec2 toPixel(const glm::dvec3& world) const;
  // The world coordinates (horizontal, vertical) shown at a pixel position.
  glm::dvec2 toWorld(const glm::dvec2& pixel) const;
  // The range of world coordinates the panel shows across and up.
  glm::dvec2 horizontalRange() const;
  glm::dvec2 verticalRange() const;
};

// The largest scale at which the view's extent of `bounds` fits `panel` less `padding` pixels
// on every side.
double fitPixelsPerUnit(const OrthoView& view, const PixelRect& panel, const Bounds3& bounds,
                        double padding);

// A pinhole view from `eye` toward `target` with a vertical field of view, drawn into a
// panel (the field of view spans the panel's smaller side).
struct PerspectiveMapping {
  PixelRect panel;
  glm::dvec3 eye{0.0};
  glm::dvec3 forward{0.0, 1.0, 0.0};  // unit
  glm::dvec3 right{1.0, 0.0, 0.0};    // unit
  glm::dvec3 up{0.0, 0.0, 1.0};       // unit
  double focalPixels = 1.0;           // (smaller side / 2) / tan(fov / 2)
  double nearDistance = 1e-6;         // points closer than this along forward are not drawn

  // The pixel of `world`, or nothing if it is behind the near plane.
  std::optional<glm::dvec2> toPixel(const glm::dvec3& world) const;
  double depth(const glm::dvec3& world) const;
};

// A three-quarter view of `bounds` from the front-right and above (along -b, +a and +k, the
// same sides the front and side views look from) that fits the bounds' enclosing sphere into
// the panel.
PerspectiveMapping fitPerspective(const Bounds3& bounds, int upAxis, const PixelRect& panel,
                                  double fovYDegrees = 35.0);

}  // namespace flypath::plot
