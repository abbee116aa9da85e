#include "plot/colormap.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <glm/geometric.hpp>

namespace flypath::plot {

namespace {

constexpr std::array<std::array<int, 3>, 9> kViridis = {{{68, 1, 84},
                                                         {72, 40, 120},
                                                         {62, 73, 137},
                                                         {49, 104, 142},
                                                         {38, 130, 142},
                                                         {31, 158, 137},
                                                         {53, 183, 121},
                                                         {110, 206, 88},
                                                         {253, 231, 37}}};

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
