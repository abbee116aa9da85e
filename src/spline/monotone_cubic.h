#pragma once

// Monotone piecewise cubic interpolation of scalar data y(x): between two data points it never
// leaves their range (no overshoot), and its slope is continuous at the data points.

#include <cstddef>
#include <vector>

namespace flypath::spline {

// The piecewise cubic Hermite interpolant of (x_k, y_k) with the slopes of Fritsch and Butland
// (1984): at an interior point the weighted harmonic mean of the two neighbouring secants
// (zero where they differ in sign or one is zero), at the ends the one-sided three-point
// formula limited as in Moler's pchip. It is monotone on every interval (Fritsch and
// Carlson 1980) and C1. These are exactly SciPy's PchipInterpolator's slopes. `periodic`:
// the data repeat with period x_n - x_0 and offset y_n - y_0 (a loop travelled again), and
// the end slopes are the interior formula across the seam, so the slope is continuous there.
class MonotoneCubic {
 public:
  // x strictly increasing, at least 2 points; y the same count.
  MonotoneCubic(std::vector<double> x, std::vector<double> y, bool periodic = false);

  // y at x; y_0 before x_0 and y_n after x_n.
  double value(double x) const;
  // dy/dx at x; 0 outside [x_0, x_n].
  double slope(double x) const;

  const std::vector<double>& xs() const { return x_; }
  const std::vector<double>& ys() const { return y_; }
  const std::vector<double>& slopes() const { return d_; }

 private:
  size_t interval(double x) const;

  std::vector<double> x_;
  std::vector<double> y_;
  std::vector<double> d_;  // dy/dx at each x_k
};

}  // namespace flypath::spline
