#pragma once

// The colour scale of speed along the plotted curve: viridis (van der Walt and Smith,
// matplotlib 1.5, CC0), perceptually uniform, readable in grey and by the colour-blind.
// Nothing else in a plot is drawn in these colours, so a pixel of this scale is the curve.

#include <glm/vec3.hpp>

namespace flypath::plot {

// sRGB in [0, 1] for x in [0, 1] (clamped; NaN gives the colour of 0): piecewise linear
// through matplotlib's viridis at x = 0, 1/8, ..., 1 (#440154, #472d7b, #3b528b, #2c728e,
// #21918c, #28ae80, #5ec962, #addc30, #fde725).
glm::dvec3 viridis(double x);

// The smallest distance, in 8-bit sRGB units (0 ... 255 per channel, Euclidean), from
// `rgb255` to the scale: how far a pixel is from being curve-coloured.
double distanceToViridis(const glm::dvec3& rgb255);

}  // namespace flypath::plot
