#include "image/tone_map.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <string>

#include "core/error.h"

namespace flypath::image {

ToneCurve parseToneCurve(std::string_view name, const SourceLoc& loc) {
  if (name == "filmic") return ToneCurve::Filmic;
  if (name == "reinhard") return ToneCurve::Reinhard;
  if (name == "clamp") return ToneCurve::Clamp;
  throw Error(loc, "unknown tone curve '" + std::string(name) + "'; use filmic, reinhard or clamp");
}

std::string_view toneCurveName(ToneCurve curve) {
  switch (curve) {
    case ToneCurve::Filmic:
      return "filmic";
    case ToneCurve::Reinhard:
      return "reinhard";
    case ToneCurve::Clamp:
      return "clamp";
  }
  return "unknown";
}

double toneCurve(ToneCurve curve, double x) {
  if (!(x > 0.0)) return 0.0;  // also NaN
  if (std::isinf(x)) return 1.0;
  switch (curve) {
    case ToneCurve::Filmic: {
      // Narkowicz 2016; monotonic on x >= 0 (the derivative's numerator,
      // (ad - bc) x^2 + 2ae x + be, has only positive coefficients).
      constexpr double a = 2.51, b = 0.03, c = 2.43, d = 0.59, e = 0.14;
      return std::min(1.0, x * (a * x + b) / (x * (c * x + d) + e));
    }
    case ToneCurve::Reinhard:
      return x / (1.0 + x);
    case ToneCurve::Clamp:
      return std::min(1.0, x);
  }
  return 0.0;
}

double srgbEncode(double linear) {
  if (!(linear > 0.0)) return 0.0;
  if (linear >= 1.0) return 1.0;  // exactly, where the formula gives 1 - 2^-53
  if (linear <= 0.0031308) return 12.92 * linear;
  return 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
}

std::uint8_t quantize8(double v) {
  if (!(v > 0.0)) return 0;
  if (v >= 1.0) return 255;
  return static_cast<std::uint8_t>(std::floor(255.0 * v + 0.5));
}

std::uint8_t displayValue(const ToneMapSettings& settings, double linear) {
  const double exposed = linear * std::exp2(settings.exposureStops);
  return quantize8(srgbEncode(toneCurve(settings.curve, exposed)));
}

DisplayEncoder::DisplayEncoder(const ToneMapSettings& settings) {
  // Non-negative floats are ordered like their bit patterns, so bisect over the patterns from
  // +0 to +inf: 31 steps per code, 255 codes, a few thousand pow() calls in all.
  constexpr std::uint32_t kPositiveInfinity = 0x7f800000u;
  for (int code = 1; code <= 255; ++code) {
    std::uint32_t low = 0, high = kPositiveInfinity + 1;  // high: "no float reaches the code"
    while (low < high) {
      const std::uint32_t mid = low + (high - low) / 2;
      if (displayValue(settings, std::bit_cast<float>(mid)) >= code)
        high = mid;
      else
        low = mid + 1;
    }
    thresholds_[static_cast<std::size_t>(code - 1)] = low > kPositiveInfinity
                                                          ? std::numeric_limits<float>::quiet_NaN()
                                                          : std::bit_cast<float>(low);
  }
  // The code at each bucket's first float, counted from the thresholds so the table and the
  // thresholds agree by construction.
  bucketCodes_.resize((kPositiveInfinity >> kBucketShift) + 1);
  unsigned code = 0;
  for (std::uint32_t bucket = 0; bucket < bucketCodes_.size(); ++bucket) {
    const float first = std::bit_cast<float>(bucket << kBucketShift);
    while (code < 255 && first >= thresholds_[code]) ++code;
    bucketCodes_[bucket] = static_cast<std::uint8_t>(code);
  }
}

DisplayImage toneMapImage(const FloatImage& film, const ToneMapSettings& settings, bool alpha) {
  const DisplayEncoder encoder(settings);
  DisplayImage image;
  image.width = film.width;
  image.height = film.height;
  image.channels = alpha ? 4 : 3;
  const std::size_t pixelCount =
      static_cast<std::size_t>(film.width) * static_cast<std::size_t>(film.height);
  image.pixels.resize(pixelCount * static_cast<std::size_t>(image.channels));
  std::uint8_t* out = image.pixels.data();
  const float* in = film.pixels.data();
  for (std::size_t i = 0; i < pixelCount; ++i, in += FloatImage::kChannels) {
    if (alpha) {
      // Straight alpha: recover the surface color from the associated one (in float, c / a).
      const float a = in[3];
      for (int c = 0; c < 3; ++c)
        *out++ = encoder.encode(a >= 1.0f ? in[c] : (a > 0.0f ? in[c] / a : 0.0f));
      *out++ = quantize8(a);
    } else {
      for (int c = 0; c < 3; ++c) *out++ = encoder.encode(in[c]);
    }
  }
  return image;
}

}  // namespace flypath::image
