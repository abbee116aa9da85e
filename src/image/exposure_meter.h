#pragma once

// Metering one exposure for a whole sequence: the median scene luminance of a set of frames
// (pooled, so every frame counts by its pixels) mapped to middle grey, 0.18, before the tone
// curve (tone_map.h). A median rather than a mean, so a sun disc or a lamp does not darken
// everything else; one exposure for all frames, so nothing flickers.

#include <cstddef>
#include <vector>

namespace flypath::image {

// Middle grey, the linear value an average scene is exposed to (an 18% grey card).
inline constexpr double kMiddleGrey = 0.18;
// The range of exposures, in stops (the scene file's render.exposure takes the same).
inline constexpr double kMaxExposureStops = 64.0;

// Relative luminance of linear Rec. 709 / sRGB primaries (ITU-R BT.709-6, item 3.2):
// Y = 0.2126 R + 0.7152 G + 0.0722 B.
double luminance(double r, double g, double b);

class ExposureMeter {
 public:
  // Adds `pixelCount` pixels of an RGBA float image (4 floats each, linear radiance; alpha is
  // ignored: metering films are opaque). Pixels whose luminance is NaN are left out.
  void addPixels(const float* rgba, std::size_t pixelCount);

  std::size_t pixelCount() const { return luminances_.size(); }

  // The median luminance of the pixels added: the lower median, the element of rank
  // floor((n - 1) / 2) in ascending order (an element, so the result does not depend on how
  // two middle values would be averaged). When that is 0 (more than half the pixels are black,
  // a small object against a black background) it is the median of the pixels that are not
  // black. 0 when no pixel has light.
  double medianLuminance() const;

  // The exposure that maps the median luminance to middle grey: log2(0.18 / median), clamped
  // to [-64, 64] stops; 0 when no pixel has light (nothing to meter).
  double exposureStops() const;

 private:
  std::vector<float> luminances_;
};

}  // namespace flypath::image
