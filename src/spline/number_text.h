#pragma once

#include <charconv>
#include <string>

namespace flypath::spline {

// A number as it would be written in an input file: the shortest text that reads back as the
// same double (190, 0.1, 1e-300, nan, inf).
inline std::string numberText(double x) {
  char buffer[64];
  const std::to_chars_result result = std::to_chars(buffer, buffer + sizeof buffer, x);
  return std::string(buffer, result.ptr);
}

}  // namespace flypath::spline
