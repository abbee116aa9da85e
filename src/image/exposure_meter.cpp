#include "image/exposure_meter.h"

#include <algorithm>
#include <cmath>

namespace flypath::image {

double luminance(double r, double g, double b) {
  return 0.2126 * r + 0.7152 * g + 0.0722 * b;
}

void ExposureMeter::addPixels(const float* rgba, std::size_t pixelCount) {
  luminances_.reserve(luminances_.size() + pixelCount);
  for (std::size_t i = 0; i < pixelCount; ++i, rgba += 4) {
    const double y = luminance(rgba[0], rgba[1], rgba[2]);
    if (!std::isnan(y)) luminances_.push_back(static_cast<float>(std::max(0.0, y)));
  }
}

double ExposureMeter::medianLuminance() const {
  // The lower median by selection (nth_element), over all pixels, then over the lit ones.
  std::vector<float> values = luminances_;
  auto lowerMedian = [](std::vector<float>& v) -> double {
    if (v.empty()) return 0.0;
    const auto middle = v.begin() + static_cast<std::ptrdiff_t>((v.size() - 1) / 2);
    std::nth_element(v.begin(), middle, v.end());
    return *middle;
  };
  const double median = lowerMedian(values);
  if (median > 0.0) return median;
  values.erase(std::remove(values.begin(), values.end(), 0.0f), values.end());
  return lowerMedian(values);
}

double ExposureMeter::exposureStops() const {
  const double median = medianLuminance();
  if (!(median > 0.0)) return 0.0;
  return std::clamp(std::log2(kMiddleGrey / median), -kMaxExposureStops, kMaxExposureStops);
}

}  // namespace flypath::image
