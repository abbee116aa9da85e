#pragma once

// From linear radiance to what an 8-bit display file stores (.png, .jpg, .tif):
//
//   display = quantize8(srgbEncode(toneCurve(curve, 2^exposure * linear)))
//
// per color channel. Exposure is in stops (+1 doubles the radiance). The tone curve compresses
// [0, inf) into [0, 1]:
//   filmic (default)  Narkowicz's fit of the ACES filmic curve (RRT + sRGB ODT), "ACES Filmic
//                     Tone Mapping Curve", 2016:  x (2.51 x + 0.03) / (x (2.43 x + 0.59) + 0.14),
//                     clamped to [0, 1]. It is pre-exposed: 1.0 maps to 0.80 and 0.18 (mid grey)
//                     to 0.27; it has a toe and a soft shoulder that reaches 1 at x = 7.24, so
//                     highlights roll off instead of clipping. Applied per channel, so bright
//                     saturated colors drift toward white (a look, not a color-managed ACES
//                     transform).
//   reinhard          x / (1 + x): never reaches 1, flat and low in contrast.
//   clamp             min(x, 1): no tone mapping; everything above 1 clips.
// The sRGB encoding is the exact piecewise transfer function of IEC 61966-2-1: 12.92 v for
// v <= 0.0031308, else 1.055 v^(1/2.4) - 0.055. Quantization rounds to nearest: round(255 v).
// No dithering, so the output is deterministic.
//
// Alpha: the film's alpha is associated (see float_image.h); display files store straight
// (unassociated) alpha, as PNG requires. With alpha the color is divided by alpha before the
// tone curve (a curve must see the surface's own color, not one darkened by coverage); alpha
// itself is stored linearly, round(255 alpha). Without alpha the frame is composited over
// black, which for associated color is the color as it is. A pixel with alpha 0 has no color
// to recover and is stored as 0. Negative and NaN values are black; +inf is white.

#include <array>
#include <bit>
#include <cstdint>
#include <string_view>
#include <vector>

#include "core/source_loc.h"
#include "image/float_image.h"

namespace flypath::image {

enum class ToneCurve { Filmic, Reinhard, Clamp };

struct ToneMapSettings {
  double exposureStops = 0.0;
  ToneCurve curve = ToneCurve::Filmic;
};

// "filmic", "reinhard" or "clamp" (case-sensitive, as typed on the command line). Throws
// Error located at `loc` for anything else.
ToneCurve parseToneCurve(std::string_view name,
                         const SourceLoc& loc = SourceLoc{"--tone-curve", 0, 0});
std::string_view toneCurveName(ToneCurve curve);

// The curve at x >= 0 (negative or NaN x give 0, +inf gives 1); the result is in [0, 1].
double toneCurve(ToneCurve curve, double x);

// The sRGB transfer function (IEC 61966-2-1) on [0, 1]; values outside clamp to 0 or 1.
double srgbEncode(double linear);

// round(255 v) for v in [0, 1], clamped.
std::uint8_t quantize8(double v);

// The display value of one color channel (already unassociated), by the formula above
// evaluated in double precision: the reference DisplayEncoder reproduces.
std::uint8_t displayValue(const ToneMapSettings& settings, double linear);

// displayValue() for many pixels, fast: the whole chain is monotonic, so it is a step function
// with 255 steps; the encoder stores, for each code k, the smallest float input whose display
// value is k or more (found by bisection over the floats with displayValue() itself). To
// encode, a table indexed by the float's top 16 bits (sign, exponent and 7 mantissa bits: a
// bucket 1/128 of an octave wide) gives the code of the bucket's smallest float, and the
// thresholds inside the bucket (rarely more than one) finish the job. So encode(x) ==
// displayValue(settings, x) for every float x, exactly, at the cost of a table load and a
// comparison or two instead of a pow().
class DisplayEncoder {
 public:
  explicit DisplayEncoder(const ToneMapSettings& settings);

  std::uint8_t encode(float linear) const {
    if (!(linear > 0.0f)) return 0;  // also NaN
    const std::uint32_t bits = std::bit_cast<std::uint32_t>(linear);
    unsigned code = bucketCodes_[bits >> kBucketShift];  // +inf lands in the last bucket
    while (code < 255 && linear >= thresholds_[code]) ++code;
    return static_cast<std::uint8_t>(code);
  }

 private:
  static constexpr int kBucketShift = 16;
  // thresholds_[k-1]: the smallest float with display value >= k; NaN if none reaches k (a
  // comparison with NaN is false, so such codes are never chosen).
  std::array<float, 255> thresholds_;
  // bucketCodes_[b]: the display value of the smallest float of bucket b (bits >> 16).
  std::vector<std::uint8_t> bucketCodes_;
};

// An 8-bit display image: width * height * channels values, rows from the top.
struct DisplayImage {
  int width = 0;
  int height = 0;
  int channels = 0;  // 3 (RGB) or 4 (RGBA, straight alpha)
  std::vector<std::uint8_t> pixels;
};

// The display image of `film` as described at the top of this file.
DisplayImage toneMapImage(const FloatImage& film, const ToneMapSettings& settings, bool alpha);

}  // namespace flypath::image
