#include "image/exposure_meter.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace flypath::image {
namespace {

// RGBA pixels of grey value `v` (so luminance v: the BT.709 weights add up to 1).
std::vector<float> grey(const std::vector<float>& values) {
  std::vector<float> rgba;
  for (float v : values) rgba.insert(rgba.end(), {v, v, v, 1.0f});
  return rgba;
}

TEST(ExposureMeter, LuminanceIsBt709) {
  EXPECT_DOUBLE_EQ(luminance(1, 0, 0), 0.2126);
  EXPECT_DOUBLE_EQ(luminance(0, 1, 0), 0.7152);
  EXPECT_DOUBLE_EQ(luminance(0, 0, 1), 0.0722);
  EXPECT_DOUBLE_EQ(luminance(1, 1, 1), 1.0);
}

TEST(ExposureMeter, AUniformSceneIsExposedToMiddleGrey) {
  for (float v : {0.01f, 0.18f, 0.5f, 3.0f, 1000.0f}) {
    ExposureMeter meter;
    const std::vector<float> rgba = grey(std::vector<float>(100, v));
    meter.addPixels(rgba.data(), 100);
    EXPECT_FLOAT_EQ(meter.medianLuminance(), v);
    EXPECT_NEAR(meter.exposureStops(), std::log2(0.18 / double(v)), 1e-6) << "v=" << v;
    // Exposed by those stops, the scene is middle grey.
    EXPECT_NEAR(v * std::exp2(meter.exposureStops()), 0.18, 1e-6) << "v=" << v;
  }
}

TEST(ExposureMeter, TheMedianIgnoresBrightOutliersAndIsTheLowerMiddleElement) {
  ExposureMeter meter;
  // 5 values: the median is the third smallest, whatever the sun disc's value.
  const std::vector<float> odd = grey({0.3f, 5000.0f, 0.1f, 0.2f, 1e9f});
  meter.addPixels(odd.data(), 5);
  EXPECT_FLOAT_EQ(meter.medianLuminance(), 0.3f);
  // One more (6 values): the lower of the two middle ones, 0.3, not their mean.
  const std::vector<float> one = grey({0.25f});
  meter.addPixels(one.data(), 1);
  EXPECT_FLOAT_EQ(meter.medianLuminance(), 0.25f);
  EXPECT_EQ(meter.pixelCount(), 6u);
}

TEST(ExposureMeter, FramesArePooledInAnyOrder) {
  std::mt19937 random(7);
  std::uniform_real_distribution<float> value(0.0f, 4.0f);
  std::vector<float> a(4 * 500), b(4 * 300);
  for (float& x : a) x = value(random);
  for (float& x : b) x = value(random);
  ExposureMeter ab, ba;
  ab.addPixels(a.data(), 500);
  ab.addPixels(b.data(), 300);
  ba.addPixels(b.data(), 300);
  ba.addPixels(a.data(), 500);
  EXPECT_EQ(ab.medianLuminance(), ba.medianLuminance());
  // The reference: sort every luminance and take rank (n - 1) / 2.
  std::vector<double> all;
  for (const std::vector<float>* image : {&a, &b})
    for (size_t i = 0; i < image->size(); i += 4)
      all.push_back(static_cast<float>(0.2126 * (*image)[i] + 0.7152 * (*image)[i + 1] +
                                       0.0722 * (*image)[i + 2]));
  std::sort(all.begin(), all.end());
  EXPECT_DOUBLE_EQ(ab.medianLuminance(), all[(all.size() - 1) / 2]);
}

TEST(ExposureMeter, MostlyBlackFramesMeterTheirLitPixels) {
  ExposureMeter meter;
  std::vector<float> values(90, 0.0f);  // a black background
  for (float v : {0.4f, 0.5f, 0.6f, 0.7f, 0.8f, 0.9f, 1.0f, 1.1f, 1.2f, 1.3f}) values.push_back(v);
  const std::vector<float> rgba = grey(values);
  meter.addPixels(rgba.data(), values.size());
  EXPECT_FLOAT_EQ(meter.medianLuminance(), 0.8f);  // rank 4 of the 10 lit pixels
}

TEST(ExposureMeter, NothingToMeterIsZeroStops) {
  ExposureMeter empty;
  EXPECT_EQ(empty.medianLuminance(), 0.0);
  EXPECT_EQ(empty.exposureStops(), 0.0);
  ExposureMeter black;
  const std::vector<float> rgba = grey({0.0f, 0.0f, -1.0f, NAN});
  black.addPixels(rgba.data(), 4);
  EXPECT_EQ(black.pixelCount(), 3u);  // the NaN pixel is left out; negative counts as black
  EXPECT_EQ(black.exposureStops(), 0.0);
}

TEST(ExposureMeter, StopsAreClampedTo64) {
  ExposureMeter dim, bright;
  const std::vector<float> tiny = grey({1e-30f}), huge = grey({1e30f});
  dim.addPixels(tiny.data(), 1);
  bright.addPixels(huge.data(), 1);
  EXPECT_EQ(dim.exposureStops(), 64.0);
  EXPECT_EQ(bright.exposureStops(), -64.0);
}

}  // namespace
}  // namespace flypath::image
