#pragma once

// Whether every coordinate of a point or vector is finite (neither inf nor NaN): the check
// every module makes on values that come from files or user arithmetic.

#include <cmath>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace flypath::spline {

inline bool isFinite(const glm::dvec3& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

inline bool isFinite(const glm::dvec2& p) {
  return std::isfinite(p.x) && std::isfinite(p.y);
}

inline bool isFinite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

}  // namespace flypath::spline
