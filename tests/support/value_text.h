#pragma once

// What every test suite prints in its failure messages: numbers with all 17 digits, so a
// failing case can be pasted back into a test exactly, and the one seed of the random cases.

#include <span>
#include <sstream>
#include <string>

#include <glm/vec3.hpp>

namespace flypath::testing {

inline constexpr unsigned kSeed = 20240611;

inline std::string text(const glm::dvec3& p) {
  std::ostringstream out;
  out.precision(17);
  out << "(" << p.x << ", " << p.y << ", " << p.z << ")";
  return out.str();
}

inline std::string text(std::span<const double> values) {
  std::ostringstream out;
  out.precision(17);
  out << "{";
  for (size_t j = 0; j < values.size(); ++j) out << (j ? ", " : "") << values[j];
  out << "}";
  return out.str();
}

inline std::string text(std::span<const glm::dvec3> points) {
  std::string result = "{";
  for (size_t j = 0; j < points.size(); ++j) result += (j ? ", " : "") + text(points[j]);
  return result + "}";
}

}  // namespace flypath::testing
