#include "plot/projection.h"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace flypath::plot {

void Bounds3::add(const glm::dvec3& p) {
  lo = glm::min(lo, p);
  hi = glm::max(hi, p);
}

void Bounds3::add(const Bounds3& b) {
  if (b.empty()) return;
  add(b.lo);
  add(b.hi);
}

glm::dvec3 SignedAxis::vector() const {
  glm::dvec3 v(0.0);
  v[axis] = sign;
  return v;
}

std::string SignedAxis::name() const {
  const char* names[] = {"x", "y", "z"};
  return (sign < 0.0 ? "-" : "") + std::string(names[axis]);
}

namespace {

// The signed axis along a x b, for signed coordinate axes a and b at right angles.
SignedAxis crossAxes(const SignedAxis& a, const SignedAxis& b) {
  const glm::dvec3 c = glm::cross(a.vector(), b.vector());
  for (int axis = 0; axis < 3; ++axis)
    if (c[axis] != 0.0) return {axis, c[axis] > 0.0 ? 1.0 : -1.0};
  return {};
}

}  // namespace

WorldFrame worldFrameFor(const glm::dvec3& cameraUp) {
  const glm::dvec3 m = glm::abs(cameraUp);
  const int k = m.z >= m.x && m.z >= m.y ? 2 : m.y >= m.x ? 1 : 0;
  WorldFrame frame;
  frame.up = {k, cameraUp[k] < 0.0 ? -1.0 : 1.0};
  frame.a = {k == 0 ? 1 : 0, 1.0};
  frame.b = crossAxes(frame.up, frame.a);
  return frame;
}

OrthoView orthoView(OrthoViewKind kind, const WorldFrame& frame) {
  OrthoView view;
  view.kind = kind;
  switch (kind) {
    case OrthoViewKind::Top:
      view.horizontal = frame.a;
      view.vertical = frame.b;
      view.name = "top";
      break;
    case OrthoViewKind::Front:
      view.horizontal = frame.a;
      view.vertical = frame.up;
      view.name = "front";
      break;
    case OrthoViewKind::Side:
      view.horizontal = frame.b;
      view.vertical = frame.up;
      view.name = "side";
      break;
  }
  view.towardViewer = crossAxes(view.horizontal, view.vertical);
  return view;
}

glm::dvec2 OrthoMapping::horizontalRange() const {
  const double half = 0.5 * panel.width / pixelsPerUnit;
  return {viewCentre.x - half, viewCentre.x + half};
}

glm::dvec2 OrthoMapping::verticalRange() const {
  const double half = 0.5 * panel.height / pixelsPerUnit;
  return {viewCentre.y - half, viewCentre.y + half};
}

std::pair<glm::dvec2, glm::dvec2> projectedBounds(const OrthoView& view, const Bounds3& bounds) {
  const double h0 = view.horizontal.of(bounds.lo), h1 = view.horizontal.of(bounds.hi);
  const double v0 = view.vertical.of(bounds.lo), v1 = view.vertical.of(bounds.hi);
  return {{std::min(h0, h1), std::min(v0, v1)}, {std::max(h0, h1), std::max(v0, v1)}};
}

double fitPixelsPerUnit(const OrthoView& view, const PixelRect& panel, const Bounds3& bounds,
                        double padding) {
  const glm::dvec3 extent = bounds.extent();
  const double w = std::max(1.0, panel.width - 2.0 * padding);
  const double h = std::max(1.0, panel.height - 2.0 * padding);
  const double eu = extent[view.horizontal.axis];
  const double ev = extent[view.vertical.axis];
  double scale = 1e300;
  if (eu > 0.0) scale = std::min(scale, w / eu);
  if (ev > 0.0) scale = std::min(scale, h / ev);
  return scale < 1e300 ? scale : 1.0;  // a single point: any scale
}

std::optional<glm::dvec2> PerspectiveMapping::toPixel(const glm::dvec3& world) const {
  const glm::dvec3 d = world - eye;
  const double z = glm::dot(d, forward);
  if (!(z > nearDistance)) return std::nullopt;
  const glm::dvec2 c = panel.centre();
  return glm::dvec2(c.x + focalPixels * glm::dot(d, right) / z,
                    c.y - focalPixels * glm::dot(d, up) / z);
}

double PerspectiveMapping::depth(const glm::dvec3& world) const {
  return glm::dot(world - eye, forward);
}

PerspectiveMapping fitPerspective(const Bounds3& bounds, const WorldFrame& frame,
                                  const PixelRect& panel, double fovYDegrees) {
  const glm::dvec3 worldUp = frame.up.vector();
  // From the target toward the eye: the front (-b), right (+a) and above.
  const glm::dvec3 from =
      glm::normalize(0.8 * frame.a.vector() - 1.0 * frame.b.vector() + 0.75 * worldUp);

  const double halfFov = 0.5 * fovYDegrees * M_PI / 180.0;
  const double radius = std::max(0.5 * glm::length(bounds.extent()), 1e-9);
  // The enclosing sphere subtends the field of view, with 4% to spare.
  const double distance = 1.04 * radius / std::sin(halfFov);

  PerspectiveMapping m;
  m.panel = panel;
  m.eye = bounds.centre() + distance * from;
  m.forward = -from;
  m.right = glm::normalize(glm::cross(m.forward, worldUp));
  m.up = glm::cross(m.right, m.forward);
  m.focalPixels = 0.5 * std::min(panel.width, panel.height) / std::tan(halfFov);
  m.nearDistance = 1e-3 * distance;
  return m;
}

}  // namespace flypath::plot
