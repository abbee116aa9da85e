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

int dominantAxis(const glm::dvec3& up) {
  const glm::dvec3 a = glm::abs(up);
  if (a.z >= a.x && a.z >= a.y) return 2;
  return a.y >= a.x ? 1 : 0;
}

OrthoView orthoView(OrthoViewKind kind, int upAxis) {
  const int a = (upAxis + 1) % 3;
  const int b = (upAxis + 2) % 3;
  switch (kind) {
    case OrthoViewKind::Top:
      return {kind, a, b, "top"};
    case OrthoViewKind::Front:
      return {kind, a, upAxis, "front"};
    case OrthoViewKind::Side:
      break;
  }
  return {OrthoViewKind::Side, b, upAxis, "side"};
}

const char* axisName(int axis) {
  return axis == 0 ? "x" : axis == 1 ? "y" : "z";
}

glm::dvec2 OrthoMapping::toPixel(const glm::dvec3& world) const {
  const glm::dvec2 c = panel.centre();
  return {c.x + pixelsPerUnit * (world[view.horizontalAxis] - worldCentre.x),
          c.y - pixelsPerUnit * (world[view.verticalAxis] - worldCentre.y)};
}

glm::dvec2 OrthoMapping::toWorld(const glm::dvec2& pixel) const {
  const glm::dvec2 c = panel.centre();
  return {worldCentre.x + (pixel.x - c.x) / pixelsPerUnit,
          worldCentre.y - (pixel.y - c.y) / pixelsPerUnit};
}

glm::dvec2 OrthoMapping::horizontalRange() const {
  const double half = 0.5 * panel.width / pixelsPerUnit;
  return {worldCentre.x - half, worldCentre.x + half};
}

glm::dvec2 OrthoMapping::verticalRange() const {
  const double half = 0.5 * panel.height / pixelsPerUnit;
  return {worldCentre.y - half, worldCentre.y + half};
}

double fitPixelsPerUnit(const OrthoView& view, const PixelRect& panel, const Bounds3& bounds,
                        double padding) {
  const glm::dvec3 extent = bounds.extent();
  const double w = std::max(1.0, panel.width - 2.0 * padding);
  const double h = std::max(1.0, panel.height - 2.0 * padding);
  const double eu = extent[view.horizontalAxis];
  const double ev = extent[view.verticalAxis];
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

PerspectiveMapping fitPerspective(const Bounds3& bounds, int upAxis, const PixelRect& panel,
                                  double fovYDegrees) {
  const int a = (upAxis + 1) % 3;
  const int b = (upAxis + 2) % 3;
  glm::dvec3 worldUp(0.0);
  worldUp[upAxis] = 1.0;
  glm::dvec3 from(0.0);  // from the target toward the eye
  from[a] = 0.8;
  from[b] = -1.0;
  from[upAxis] = 0.75;
  from = glm::normalize(from);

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
