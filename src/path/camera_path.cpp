#include "path/camera_path.h"

#include <algorithm>

namespace flypath::path {

const char* timingName(Timing timing) {
  return timing == Timing::Parameter ? "parameter" : "arclength";
}

const char* easingName(Easing easing) {
  switch (easing) {
    case Easing::None: return "none";
    case Easing::In: return "in";
    case Easing::Out: return "out";
    case Easing::InOut: return "in_out";
  }
  return "?";
}

// Cubic Hermite easing: smoothstep for in-out, and its halves stretched to [0, 1] for in and
// out, so the eased motion keeps a continuous velocity.
double ease(Easing easing, double x) {
  x = std::clamp(x, 0.0, 1.0);
  switch (easing) {
    case Easing::None: return x;
    case Easing::In: return x * x * (2.0 - x);          // slope 0 at 0, 1 at 1
    case Easing::Out: return x * (1.0 + x - x * x);     // slope 1 at 0, 0 at 1
    case Easing::InOut: return x * x * (3.0 - 2.0 * x);  // slope 0 at both ends
  }
  return x;
}

double easeSlope(Easing easing, double x) {
  x = std::clamp(x, 0.0, 1.0);
  switch (easing) {
    case Easing::None: return 1.0;
    case Easing::In: return x * (4.0 - 3.0 * x);
    case Easing::Out: return 1.0 + 2.0 * x - 3.0 * x * x;
    case Easing::InOut: return 6.0 * x * (1.0 - x);
  }
  return 1.0;
}

}  // namespace flypath::path
