#pragma once

// From world space to the pixels of a plot panel: the three orthographic views (top, front,
// side) and the perspective view. Pixel coordinates are Cairo's: x to the right, y down,
// the origin at the top-left corner of the picture, pixel (i, j) covering [i, i+1) x [j, j+1).

#include <optional>
#include <string>
#include <utility>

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

// A coordinate axis with a direction: +x, -z, ...
struct SignedAxis {
  int axis = 0;       // 0, 1, 2: x, y, z
  double sign = 1.0;  // +1 or -1

  // The coordinate of p along this direction.
  double of(const glm::dvec3& p) const { return sign * p[axis]; }
  glm::dvec3 vector() const;
  // "x", "-z".
  std::string name() const;
  SignedAxis operator-() const { return {axis, -sign}; }
};

// The world as the plot sees it: `up`, the coordinate axis closest to camera.up (with its
// sign), and two horizontal axes a, b with a x b = up: a is the lowest-numbered axis other
// than up's, positive, and b = up x a. For z up that is (x, y, z); for y up (x, -z, y), so the
// front view shows x right and y up, looking along -z, as y-up modelling programs do.
struct WorldFrame {
  SignedAxis a{0, 1.0};
  SignedAxis b{1, 1.0};
  SignedAxis up{2, 1.0};

  // The world point with coordinates (ca, cb, cu) along a, b and up.
  glm::dvec3 point(double ca, double cb, double cu) const {
    return ca * a.vector() + cb * b.vector() + cu * up.vector();
  }
};

WorldFrame worldFrameFor(const glm::dvec3& cameraUp);

enum class OrthoViewKind { Top, Front, Side };

// What a view shows, in the world frame:
//   top    looks down (along -up): a to the right, b up the page;
//   front  looks along +b (from the -b side): a to the right, up up;
//   side   looks along -a (from the +a side): b to the right, up up.
// For z up: top shows (x, y), front (x, z), side (y, z). With the top view above the front
// view and the side view to its right, as in a third-angle drawing, and one scale for all
// three, a point lines up across them: top and front share a column, front and side a row.
struct OrthoView {
  OrthoViewKind kind = OrthoViewKind::Top;
  SignedAxis horizontal;    // shown left to right
  SignedAxis vertical;      // shown bottom to top
  SignedAxis towardViewer;  // horizontal x vertical: the view looks along its negative
  std::string name;         // "top", "front", "side"
};

OrthoView orthoView(OrthoViewKind kind, const WorldFrame& frame);

// An orthographic view drawn into a panel at `pixelsPerUnit`, equal in both directions (equal
// aspect: a circle stays a circle), with the point of view coordinates `viewCentre`
// (horizontal, vertical) at the centre of `panel`.
struct OrthoMapping {
  OrthoView view;
  PixelRect panel;
  glm::dvec2 viewCentre{0.0};  // coordinates along view.horizontal and view.vertical
  double pixelsPerUnit = 1.0;

  glm::dvec2 toPixel(const glm::dvec3& world) const {
    return {pixelX(view.horizontal.of(world)), pixelY(view.vertical.of(world))};
  }
  // The pixel column of a horizontal coordinate and the row of a vertical one.
  double pixelX(double horizontal) const {
    return panel.centre().x + pixelsPerUnit * (horizontal - viewCentre.x);
  }
  double pixelY(double vertical) const {
    return panel.centre().y - pixelsPerUnit * (vertical - viewCentre.y);
  }
  // The range of view coordinates the panel shows across and up.
  glm::dvec2 horizontalRange() const;
  glm::dvec2 verticalRange() const;
};

// The view coordinates' bounds of world `bounds`: (lo, hi) along horizontal and vertical.
std::pair<glm::dvec2, glm::dvec2> projectedBounds(const OrthoView& view, const Bounds3& bounds);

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

// A three-quarter view of `bounds` from the front-right and above (from the -b, +a and +up
// sides, the sides the front and side views look from), its up on screen the world's up,
// fitting the bounds' enclosing sphere into the panel.
PerspectiveMapping fitPerspective(const Bounds3& bounds, const WorldFrame& frame,
                                  const PixelRect& panel, double fovYDegrees = 35.0);

}  // namespace flypath::plot
