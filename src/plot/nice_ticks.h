#pragma once

// Axis ticks at "nice" numbers: multiples of 1, 2 or 5 times a power of ten, the steps a
// reader can add up at a glance (Heckbert, "Nice numbers for graph labels", Graphics Gems,
// 1990).

#include <string>
#include <vector>

namespace flypath::plot {

struct Ticks {
  double step = 1.0;
  std::vector<double> values;  // the multiples of step in [lo, hi], ascending
};

// The nice step closest to (hi - lo) / targetCount from above (so at most about targetCount
// ticks), and its multiples in [lo, hi] (both ends included within a 1e-9 step). An empty or
// reversed range gives the ticks of a unit-wide range around lo.
Ticks niceTicks(double lo, double hi, int targetCount);

// The multiples of `step` (> 0) in [lo, hi].
Ticks ticksWithStep(double lo, double hi, double step);

// The smallest nice integer step (1, 2, 5, 10, 20, 50, ...) that is at least `minimum`.
int niceIntegerStep(double minimum);

// A tick value written with as many decimals as `step` needs ("0.25" for step 0.05, "20" for
// step 10), and "0" rather than "-0".
std::string tickLabel(double value, double step);

}  // namespace flypath::plot
