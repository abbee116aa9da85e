#include "path/track.h"

#include <algorithm>

#include "path/camera_path.h"
#include "spline/monotone_cubic.h"

namespace flypath::path {

const char* keyEaseName(KeyEase ease) {
  switch (ease) {
    case KeyEase::Smooth:
      return "smooth";
    case KeyEase::Linear:
      return "linear";
    case KeyEase::In:
      return "in";
    case KeyEase::Out:
      return "out";
    case KeyEase::InOut:
      return "in_out";
  }
  return "?";
}

Track::Track(double constant) : keys_{{0.0, constant, KeyEase::Smooth}}, smoothSlopes_{0.0} {}

Track::Track(std::vector<TrackKey> keys) : keys_(std::move(keys)) {
  smoothSlopes_.assign(keys_.size(), 0.0);
  if (keys_.size() < 2) return;
  std::vector<double> x, y;
  for (const TrackKey& key : keys_) {
    x.push_back(key.timeSeconds);
    y.push_back(key.value);
  }
  smoothSlopes_ = spline::MonotoneCubic(std::move(x), std::move(y)).slopes();
}

double Track::valueAt(double timeSeconds) const {
  if (timeSeconds <= keys_.front().timeSeconds) return keys_.front().value;
  if (timeSeconds >= keys_.back().timeSeconds) return keys_.back().value;
  const auto next =
      std::upper_bound(keys_.begin(), keys_.end(), timeSeconds,
                       [](double time, const TrackKey& key) { return time < key.timeSeconds; });
  const TrackKey& b = *next;
  const TrackKey& a = *(next - 1);
  const double h = b.timeSeconds - a.timeSeconds;
  const double x = (timeSeconds - a.timeSeconds) / h;
  switch (b.ease) {
    case KeyEase::Smooth: {
      const size_t k = static_cast<size_t>(next - keys_.begin()) - 1;
      const double h00 = (1.0 + 2.0 * x) * (1.0 - x) * (1.0 - x);
      const double h10 = x * (1.0 - x) * (1.0 - x);
      const double h01 = x * x * (3.0 - 2.0 * x);
      const double h11 = x * x * (x - 1.0);
      const double value = h00 * a.value + h10 * h * smoothSlopes_[k] + h01 * b.value +
                           h11 * h * smoothSlopes_[k + 1];
      // Monotone by construction; the clamp only removes rounding beyond the keys.
      return std::clamp(value, std::min(a.value, b.value), std::max(a.value, b.value));
    }
    case KeyEase::Linear:
      return a.value + (b.value - a.value) * x;
    case KeyEase::In:
      return a.value + (b.value - a.value) * ease(Easing::In, x);
    case KeyEase::Out:
      return a.value + (b.value - a.value) * ease(Easing::Out, x);
    case KeyEase::InOut:
      return a.value + (b.value - a.value) * ease(Easing::InOut, x);
  }
  return a.value;
}

bool Track::animated() const {
  return minValue() != maxValue();
}

double Track::minValue() const {
  return std::min_element(keys_.begin(), keys_.end(),
                          [](const TrackKey& a, const TrackKey& b) { return a.value < b.value; })
      ->value;
}

double Track::maxValue() const {
  return std::max_element(keys_.begin(), keys_.end(),
                          [](const TrackKey& a, const TrackKey& b) { return a.value < b.value; })
      ->value;
}

}  // namespace flypath::path
