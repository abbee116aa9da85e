#include "image/tone_map.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/error.h"

namespace flypath::image {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// IEC 61966-2-1's decoding, written out here independently of the encoder.
double srgbDecodeReference(double v) {
  return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}

TEST(SrgbEncode, ClosedForms) {
  EXPECT_EQ(srgbEncode(0.0), 0.0);
  EXPECT_EQ(srgbEncode(1.0), 1.0);
  // The end of the linear segment: 12.92 * 0.0031308.
  EXPECT_DOUBLE_EQ(srgbEncode(0.0031308), 0.040449936);
  EXPECT_DOUBLE_EQ(srgbEncode(0.001), 0.01292);
  // 1.055 * 0.5^(1/2.4) - 0.055 and the same for mid grey.
  EXPECT_NEAR(srgbEncode(0.5), 0.7353569830524495, 1e-15);
  EXPECT_NEAR(srgbEncode(0.18), 0.46135612950044164, 1e-15);
  EXPECT_NEAR(srgbEncode(0.2140), 0.5, 1e-4);  // the familiar "50% sRGB is 21.4% linear"
}

TEST(SrgbEncode, ClampsOutsideZeroToOne) {
  EXPECT_EQ(srgbEncode(-0.5), 0.0);
  EXPECT_EQ(srgbEncode(2.0), 1.0);
  EXPECT_EQ(srgbEncode(kInf), 1.0);
  EXPECT_EQ(srgbEncode(kNaN), 0.0);
}

// The two pieces meet at 0.0031308 to within the standard's rounding of its constants.
TEST(SrgbEncode, IsContinuousAtTheKnee) {
  const double knee = 0.0031308;
  EXPECT_NEAR(srgbEncode(knee), srgbEncode(std::nextafter(knee, 1.0)), 2e-6);
}

TEST(SrgbEncode, InvertsTheStandardsDecoding) {
  for (int i = 0; i <= 1000; ++i) {
    const double v = i / 1000.0;
    EXPECT_NEAR(srgbEncode(srgbDecodeReference(v)), v, 2e-6) << "v=" << v;
  }
}

TEST(Quantize8, RoundsToNearest) {
  for (int k = 0; k <= 255; ++k) {
    EXPECT_EQ(quantize8(k / 255.0), k) << "k=" << k;
    if (k < 255) {
      EXPECT_EQ(quantize8((k + 0.49) / 255.0), k) << "k=" << k;
      EXPECT_EQ(quantize8((k + 0.51) / 255.0), k + 1) << "k=" << k;
    }
  }
  EXPECT_EQ(quantize8(-1.0), 0);
  EXPECT_EQ(quantize8(7.0), 255);
  EXPECT_EQ(quantize8(kNaN), 0);
}

TEST(ToneCurve, ClosedForms) {
  // Narkowicz's fit at 1 and at mid grey, and its saturation.
  EXPECT_DOUBLE_EQ(toneCurve(ToneCurve::Filmic, 1.0), 2.54 / 3.16);
  EXPECT_DOUBLE_EQ(toneCurve(ToneCurve::Filmic, 0.18),
                   0.18 * (2.51 * 0.18 + 0.03) / (0.18 * (2.43 * 0.18 + 0.59) + 0.14));
  EXPECT_LT(toneCurve(ToneCurve::Filmic, 7.0), 1.0);
  EXPECT_EQ(toneCurve(ToneCurve::Filmic, 8.0), 1.0);
  EXPECT_EQ(toneCurve(ToneCurve::Filmic, 1e30), 1.0);
  EXPECT_DOUBLE_EQ(toneCurve(ToneCurve::Reinhard, 1.0), 0.5);
  EXPECT_DOUBLE_EQ(toneCurve(ToneCurve::Reinhard, 3.0), 0.75);
  EXPECT_EQ(toneCurve(ToneCurve::Clamp, 0.25), 0.25);
  EXPECT_EQ(toneCurve(ToneCurve::Clamp, 2.0), 1.0);
  for (ToneCurve curve : {ToneCurve::Filmic, ToneCurve::Reinhard, ToneCurve::Clamp}) {
    EXPECT_EQ(toneCurve(curve, 0.0), 0.0);
    EXPECT_EQ(toneCurve(curve, -1.0), 0.0);
    EXPECT_EQ(toneCurve(curve, kNaN), 0.0);
    EXPECT_EQ(toneCurve(curve, kInf), 1.0);
  }
}

TEST(ToneCurve, IsMonotonicAndInZeroToOne) {
  for (ToneCurve curve : {ToneCurve::Filmic, ToneCurve::Reinhard, ToneCurve::Clamp}) {
    double previous = 0.0;
    for (int i = 0; i <= 100000; ++i) {
      const double x = 1e-6 * std::pow(1e8, i / 100000.0);  // 1e-6 ... 100, log-spaced
      const double y = toneCurve(curve, x);
      EXPECT_GE(y, previous) << "curve=" << toneCurveName(curve) << " x=" << x;
      EXPECT_LE(y, 1.0) << "curve=" << toneCurveName(curve) << " x=" << x;
      previous = y;
    }
  }
}

TEST(ToneCurve, NamesRoundTrip) {
  for (ToneCurve curve : {ToneCurve::Filmic, ToneCurve::Reinhard, ToneCurve::Clamp})
    EXPECT_EQ(parseToneCurve(toneCurveName(curve)), curve);
}

TEST(ToneCurve, UnknownNameError) {
  try {
    parseToneCurve("aces");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(),
                 "--tone-curve: error: unknown tone curve 'aces'; use filmic, reinhard or clamp");
  }
}

TEST(DisplayValue, ExposureIsInStops) {
  const ToneMapSettings plain{0.0, ToneCurve::Clamp};
  EXPECT_EQ(displayValue(plain, 0.5), 188);  // round(255 * 0.73536)
  EXPECT_EQ(displayValue({1.0, ToneCurve::Clamp}, 0.25), 188);
  EXPECT_EQ(displayValue({-2.0, ToneCurve::Clamp}, 2.0), 188);
  EXPECT_EQ(displayValue(plain, 0.18), 118);  // round(255 * 0.46136)
  EXPECT_EQ(displayValue(plain, 1.0), 255);
  EXPECT_EQ(displayValue(plain, 0.0031308), 10);
  // filmic: 1.0 -> 0.8038 -> sRGB 0.9085 -> 232.
  EXPECT_EQ(displayValue({0.0, ToneCurve::Filmic}, 1.0), quantize8(srgbEncode(2.54 / 3.16)));
  EXPECT_EQ(displayValue({0.0, ToneCurve::Filmic}, 1.0), 232);
}

// The encoder's table reproduces the formula for every float: random bit patterns, a log sweep,
// and the floats right at each rounding boundary of the clamp curve (found from the standard's
// decoding, independently of the encoder), for several curves and exposures.
TEST(DisplayEncoder, EqualsTheFormulaForEveryFloatTried) {
  std::mt19937 random(1234);
  std::uniform_int_distribution<std::uint32_t> bits(0, 0x7f800000u);
  for (ToneCurve curve : {ToneCurve::Filmic, ToneCurve::Reinhard, ToneCurve::Clamp}) {
    for (double exposure : {-3.0, 0.0, 1.5}) {
      const ToneMapSettings settings{exposure, curve};
      const DisplayEncoder encoder(settings);
      auto check = [&](float x) {
        ASSERT_EQ(encoder.encode(x), displayValue(settings, x))
            << "curve=" << toneCurveName(curve) << " exposure=" << exposure << " x=" << x
            << " bits=" << std::bit_cast<std::uint32_t>(x);
      };
      for (int i = 0; i < 200000; ++i) check(std::bit_cast<float>(bits(random)));
      for (int i = 0; i <= 200000; ++i)
        check(static_cast<float>(1e-5 * std::pow(1e7, i / 200000.0)));
      for (int k = 1; k <= 255; ++k) {
        const double boundary =
            srgbDecodeReference((k - 0.5) / 255.0) / std::exp2(exposure);  // clamp's boundary
        float x = static_cast<float>(boundary);
        for (int step = 0; step < 4; ++step) x = std::nextafter(x, 0.0f);
        for (int step = 0; step < 8; ++step, x = std::nextafter(x, 1e30f)) check(x);
      }
      check(0.0f);
      check(-0.0f);
      check(-1.0f);
      check(std::numeric_limits<float>::infinity());
      check(std::numeric_limits<float>::max());
      check(std::numeric_limits<float>::denorm_min());
    }
  }
  EXPECT_EQ(DisplayEncoder(ToneMapSettings{}).encode(std::numeric_limits<float>::quiet_NaN()), 0);
}

TEST(ToneMapImage, StraightAlphaAndCompositingOverBlack) {
  FloatImage film(5, 1);
  const float pixels[5][4] = {{0.25f, 0.09f, 0.5f, 0.5f},  // half covered
                              {0.5f, 0.18f, 1.0f, 1.0f},   // opaque
                              {0.3f, 0.3f, 0.3f, 0.0f},    // no coverage, stray color
                              {-1.0f, std::numeric_limits<float>::quiet_NaN(),
                               std::numeric_limits<float>::infinity(), 1.0f},
                              {0.0f, 0.0f, 0.0f, 0.25f}};
  for (int x = 0; x < 5; ++x)
    for (int c = 0; c < 4; ++c) film.pixel(x, 0)[c] = pixels[x][c];
  const ToneMapSettings settings{0.0, ToneCurve::Clamp};

  const DisplayImage withAlpha = toneMapImage(film, settings, true);
  EXPECT_EQ(withAlpha.width, 5);
  EXPECT_EQ(withAlpha.height, 1);
  EXPECT_EQ(withAlpha.channels, 4);
  const std::vector<std::uint8_t> expectedWithAlpha = {
      188, 118, 255, 128,  // color / 0.5 = (0.5, 0.18, 1); alpha round(127.5) = 128
      188, 118, 255, 255,  //
      0,   0,   0,   0,    // nothing to recover
      0,   0,   255, 255,  // negative and NaN are black, +inf white
      0,   0,   0,   64};  // round(63.75)
  EXPECT_EQ(withAlpha.pixels, expectedWithAlpha);

  const DisplayImage overBlack = toneMapImage(film, settings, false);
  EXPECT_EQ(overBlack.channels, 3);
  const std::vector<std::uint8_t> expectedOverBlack = {displayValue(settings, 0.25),
                                                       displayValue(settings, 0.09),
                                                       188,  // associated as is
                                                       188,
                                                       118,
                                                       255,  //
                                                       displayValue(settings, 0.3),
                                                       displayValue(settings, 0.3),
                                                       displayValue(settings, 0.3),
                                                       0,
                                                       0,
                                                       255,  //
                                                       0,
                                                       0,
                                                       0};
  EXPECT_EQ(overBlack.pixels, expectedOverBlack);
}

}  // namespace
}  // namespace flypath::image
