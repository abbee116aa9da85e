#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace flypath::image {

// A rendered frame as the film holds it: linear scene-referred RGBA in float, 4 channels per
// pixel, rows from the top of the image down (row 0 is the top row, as in every OIIO file),
// alpha associated (color premultiplied by coverage, as a renderer accumulates it and as
// OpenEXR stores it).
struct FloatImage {
  static constexpr int kChannels = 4;

  int width = 0;
  int height = 0;
  std::vector<float> pixels;  // width * height * 4, pixel (x, y) at 4 (y width + x)
  // Extra channels (a render's AOVs), written after R G B (A) in EXR files as 32-bit floats:
  // their names, and pixel by pixel one value each (width * height * extraNames.size()
  // values, row by row like `pixels`). An image with no `pixels` but extra channels is an
  // image of those alone (EXR only).
  std::vector<std::string> extraNames;
  std::vector<float> extraValues;

  FloatImage() = default;
  // Black and transparent.
  FloatImage(int width, int height)
      : width(width),
        height(height),
        pixels(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * kChannels,
               0.0f) {}

  float* pixel(int x, int y) { return pixels.data() + offset(x, y); }
  const float* pixel(int x, int y) const { return pixels.data() + offset(x, y); }

 private:
  std::size_t offset(int x, int y) const {
    return (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
            static_cast<std::size_t>(x)) *
           kChannels;
  }
};

}  // namespace flypath::image
