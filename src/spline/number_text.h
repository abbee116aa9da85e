#pragma once

#include <sstream>
#include <string>

namespace flypath::spline {

// A number as it would be written back into an input file: shortest round-trip form.
inline std::string numberText(double x) {
  std::ostringstream out;
  out.precision(17);
  out << x;
  std::string text = out.str();
  // Prefer the short form where it reads back the same (0.1 rather than 0.10000000000000001).
  for (int digits = 1; digits < 17; ++digits) {
    std::ostringstream shorter;
    shorter.precision(digits);
    shorter << x;
    if (std::stod(shorter.str()) == x) return shorter.str();
  }
  return text;
}

}  // namespace flypath::spline
