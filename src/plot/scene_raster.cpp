#include "plot/scene_raster.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace flypath::plot {

namespace {

// As Cairo turns a colour component in [0, 1] into 8 bits (through 16).
std::uint32_t channel(double v) {
  const double clamped = std::clamp(v, 0.0, 1.0);
  return std::uint32_t(clamped * 65535.0 + 0.5) >> 8;
}

double edge(const glm::dvec2& a, const glm::dvec2& b, double x, double y) {
  return (b.x - a.x) * (y - a.y) - (b.y - a.y) * (x - a.x);
}

}  // namespace

SceneRaster::SceneRaster(int width, int height)
    : width_(std::max(1, width)),
      height_(std::max(1, height)),
      depth_(std::size_t(width_) * std::size_t(height_), std::numeric_limits<double>::infinity()),
      pixels_(std::size_t(width_) * std::size_t(height_), 0u) {}

void SceneRaster::fill(const glm::dvec2* corners, const double* keys, int count,
                       const glm::dvec3& color) {
  const std::uint32_t argb =
      0xff000000u | channel(color.x) << 16 | channel(color.y) << 8 | channel(color.z);
  // A convex polygon as a fan from its first corner.
  for (int k = 1; k + 1 < count; ++k)
    fillTriangle(corners[0], corners[k], corners[k + 1], keys[0], keys[k], keys[k + 1], argb);
}

void SceneRaster::fillTriangle(const glm::dvec2& a, const glm::dvec2& b0, const glm::dvec2& c0,
                               double ka, double kb0, double kc0, std::uint32_t argb) {
  // Counter-clockwise in pixel coordinates (y down), so that inside means all edges >= 0.
  glm::dvec2 b = b0, c = c0;
  double kb = kb0, kc = kc0;
  double area = edge(a, b, c.x, c.y);
  if (area < 0.0) {
    std::swap(b, c);
    std::swap(kb, kc);
    area = -area;
  }
  if (!(area > 0.0) || !std::isfinite(area)) return;
  const double lox = std::min({a.x, b.x, c.x}), hix = std::max({a.x, b.x, c.x});
  const double loy = std::min({a.y, b.y, c.y}), hiy = std::max({a.y, b.y, c.y});
  // Pixels whose centre x + 0.5 lies in [lo, hi].
  const int x0 = std::max(0, int(std::ceil(lox - 0.5)));
  const int x1 = std::min(width_ - 1, int(std::floor(hix - 0.5)));
  const int y0 = std::max(0, int(std::ceil(loy - 0.5)));
  const int y1 = std::min(height_ - 1, int(std::floor(hiy - 0.5)));
  if (x0 > x1 || y0 > y1) return;
  const double inverse = 1.0 / area;
  for (int y = y0; y <= y1; ++y) {
    const double py = y + 0.5;
    for (int x = x0; x <= x1; ++x) {
      const double px = x + 0.5;
      const double wa = edge(b, c, px, py);
      const double wb = edge(c, a, px, py);
      const double wc = edge(a, b, px, py);
      if (wa < 0.0 || wb < 0.0 || wc < 0.0) continue;
      const double key = (wa * ka + wb * kb + wc * kc) * inverse;
      const std::size_t i = std::size_t(y) * std::size_t(width_) + std::size_t(x);
      if (!(key < depth_[i])) continue;
      depth_[i] = key;
      pixels_[i] = argb;
    }
  }
}

}  // namespace flypath::plot
