#include "plot/colormap.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <glm/geometric.hpp>

namespace flypath::plot {

namespace {

// matplotlib's 256-entry table at k/8.
constexpr std::array<std::array<int, 3>, 9> kViridis = {{{0x44, 0x01, 0x54},
                                                         {0x47, 0x2d, 0x7b},
                                                         {0x3b, 0x52, 0x8b},
                                                         {0x2c, 0x72, 0x8e},
                                                         {0x21, 0x91, 0x8c},
                                                         {0x28, 0xae, 0x80},
                                                         {0x5e, 0xc9, 0x62},
                                                         {0xad, 0xdc, 0x30},
                                                         {0xfd, 0xe7, 0x25}}};

glm::dvec3 anchor(int k) {
  return glm::dvec3(kViridis[k][0], kViridis[k][1], kViridis[k][2]) / 255.0;
}

}  // namespace

glm::dvec3 viridis(double x) {
  if (!(x > 0.0)) return anchor(0);
  if (x >= 1.0) return anchor(8);
  const double scaled = x * 8.0;
  const int k = std::min(7, static_cast<int>(scaled));
  const double f = scaled - k;
  return anchor(k) * (1.0 - f) + anchor(k + 1) * f;
}

double distanceToViridis(const glm::dvec3& rgb255) {
  // Distance to each linear piece of the scale: the closest point on a segment.
  double best = 1e300;
  for (int k = 0; k < 8; ++k) {
    const glm::dvec3 a = anchor(k) * 255.0;
    const glm::dvec3 b = anchor(k + 1) * 255.0;
    const glm::dvec3 ab = b - a;
    const double f = std::clamp(glm::dot(rgb255 - a, ab) / glm::dot(ab, ab), 0.0, 1.0);
    best = std::min(best, glm::length(rgb255 - (a + f * ab)));
  }
  return best;
}

}  // namespace flypath::plot
