#pragma once

// A camera setting that may change over time (field of view, roll, and later focus and
// aperture): a constant, or values keyed at times.

#include <vector>

namespace flypath::path {

// How a keyed value moves from the previous key to this one.
enum class KeyEase {
  Smooth,  // the monotone cubic through all the keys (spline::MonotoneCubic): C1, no overshoot
  Linear,  // straight from the previous value
  In,      // eased: starts slowly (the path's `easing: in` curve)
  Out,     // eased: arrives slowly
  InOut,   // eased at both ends (smoothstep)
};
const char* keyEaseName(KeyEase ease);

struct TrackKey {
  double timeSeconds = 0.0;
  double value = 0.0;
  KeyEase ease = KeyEase::Smooth;  // of the segment that ends at this key
};

// A value over time. Between two keys it moves monotonically from the one value to the other
// (never beyond them), by the ease of the later key; before the first key it holds the first
// value and after the last the last value. A constant is a track of one key.
class Track {
 public:
  Track(double constant = 0.0);  // NOLINT: a constant converts to a track
  // At least one key, times strictly increasing (the loader checks both).
  explicit Track(std::vector<TrackKey> keys);

  double valueAt(double timeSeconds) const;
  // True when the value changes: two keys or more with different values.
  bool animated() const;
  const std::vector<TrackKey>& keys() const { return keys_; }
  double minValue() const;
  double maxValue() const;

 private:
  std::vector<TrackKey> keys_;
  std::vector<double> smoothSlopes_;  // the monotone cubic's slope at each key
};

}  // namespace flypath::path
