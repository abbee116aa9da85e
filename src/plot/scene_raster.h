#pragma once

// The scene layer of a plot panel drawn at the panel's resolution: a depth-buffered raster of
// flat-shaded triangles, so a million-triangle scene costs the pixels it covers rather than
// one Cairo path fill per triangle.

#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace flypath::plot {

class SceneRaster {
 public:
  // A raster of width x height pixels, empty (transparent) everywhere.
  SceneRaster(int width, int height);

  int width() const { return width_; }
  int height() const { return height_; }

  // Paints the convex polygon of `count` (3 or 4) corners, in pixel coordinates (pixel (x, y)
  // covers [x, x + 1) x [y, y + 1) and is sampled at its centre), in `color`, at every pixel
  // centre inside it where it is nearer than what is there already. `keys` orders depth per
  // corner (smaller is nearer) and is interpolated linearly across the polygon (use view depth
  // for orthographic views, -1 / depth for perspective ones, both affine in screen space).
  // Pixel centres on an edge belong to the polygon (so neighbours leave no gaps); an equal
  // key keeps what is there. Degenerate polygons paint nothing. The z-buffer algorithm
  // (Catmull 1974) with edge functions (Pineda 1988).
  void fill(const glm::dvec2* corners, const double* keys, int count, const glm::dvec3& color);

  // Cairo's ARGB32 pixel of (x, y): premultiplied, alpha 0 where nothing was painted.
  std::uint32_t argb(int x, int y) const { return pixels_[std::size_t(y) * width_ + x]; }
  const std::vector<std::uint32_t>& pixels() const { return pixels_; }

 private:
  void fillTriangle(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c, double ka,
                    double kb, double kc, std::uint32_t argb);

  int width_;
  int height_;
  std::vector<double> depth_;
  std::vector<std::uint32_t> pixels_;
};

}  // namespace flypath::plot
