#pragma once

// Internal to plot/: the plot's colours, text styles and label wording (the parts of `flypath
// plot`, path_plot.h, one drawing per file).

#include <cmath>
#include <cstddef>
#include <string>

#include <fmt/format.h>
#include <glm/vec3.hpp>

#include "plot/canvas.h"

namespace flypath::plot {

// Colours, none of them near the viridis scale (colormap.h), so the curve stays unmistakable.
inline const glm::dvec3 kInk{0.12, 0.12, 0.12};
inline const glm::dvec3 kMutedInk{0.40, 0.40, 0.40};
inline const glm::dvec3 kGridLine{0.90, 0.90, 0.90};
inline const glm::dvec3 kFrameLine{0.55, 0.55, 0.55};
inline const glm::dvec3 kControl{0.50, 0.50, 0.50};
inline const glm::dvec3 kGaze{0.84, 0.15, 0.16};
inline const glm::dvec3 kUp{0.12, 0.47, 0.71};
inline const glm::dvec3 kFallback{1.00, 0.50, 0.05};
inline const glm::dvec3 kNearVertical{0.89, 0.47, 0.76};
inline const glm::dvec3 kLookAt{0.55, 0.34, 0.29};
inline const glm::dvec3 kWaypoint{0.85, 0.15, 0.55};
inline const glm::dvec3 kBoundsLine{0.62, 0.62, 0.64};
// The scene's lightest grey (for the legend; drawSceneLayer shades below it).
inline const glm::dvec3 kSceneFill{0.90, 0.90, 0.91};

constexpr double kCurveWidth = 2.6;

inline const char* const kAxisNames[] = {"x", "y", "z"};

inline const TextStyle kTickText{10.0, false, kMutedInk};
inline const TextStyle kLabelText{11.0, false, kInk};
inline const TextStyle kWaypointText{10.5, true, glm::dvec3(0.6, 0.08, 0.38)};
inline const TextStyle kPanelTitle{12.0, true, kInk};

// A measured value for a label: 3 significant digits below 1000, whole numbers above, never
// an exponent for an ordinary size ("1e+03 s").
inline std::string quantity(double value) {
  if (std::abs(value) >= 1000.0 && std::abs(value) < 1e15) return fmt::format("{:.0f}", value);
  return fmt::format("{:.3g}", value);
}

// "1 frame", "3 frames".
inline std::string count(size_t n, const char* noun) {
  return fmt::format("{} {}{}", n, noun, n == 1 ? "" : "s");
}

}  // namespace flypath::plot
