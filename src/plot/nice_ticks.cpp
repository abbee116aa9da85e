#include "plot/nice_ticks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace flypath::plot {

namespace {

// The smallest of 1, 2, 5 (times 10^k) that is >= x > 0.
double niceCeil(double x) {
  const double power = std::pow(10.0, std::floor(std::log10(x)));
  const double fraction = x / power;
  // A little slack so that 2.0000000001 (rounding) does not become 5.
  const double nice = fraction <= 1.0 + 1e-9   ? 1.0
                      : fraction <= 2.0 + 1e-9 ? 2.0
                      : fraction <= 5.0 + 1e-9 ? 5.0
                                               : 10.0;
  return nice * power;
}

}  // namespace

Ticks niceTicks(double lo, double hi, int targetCount) {
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) {
    const double centre = std::isfinite(lo) ? lo : 0.0;
    lo = centre - 0.5;
    hi = centre + 0.5;
  }
  return ticksWithStep(lo, hi, niceCeil((hi - lo) / std::max(1, targetCount)));
}

Ticks ticksWithStep(double lo, double hi, double step) {
  Ticks ticks;
  ticks.step = step;
  const double first = std::ceil(lo / step - 1e-9);
  const double last = std::floor(hi / step + 1e-9);
  for (double k = first; k <= last; k += 1.0) ticks.values.push_back(k * step);
  return ticks;
}

int niceIntegerStep(double minimum) {
  if (!(minimum > 1.0)) return 1;
  return static_cast<int>(std::lround(niceCeil(minimum)));
}

std::string tickLabel(double value, double step) {
  // Decimals: enough for the step (0.05 needs 2), none for steps of 1 and up.
  const int decimals = std::clamp(static_cast<int>(std::ceil(-std::log10(step) - 1e-9)), 0, 12);
  if (std::abs(value) < 0.5 * step * 1e-6) value = 0.0;  // no "-0"
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

}  // namespace flypath::plot
