// path::Track: keyed camera settings (fov, roll) over time.

#include "path/track.h"

#include <algorithm>

#include <gtest/gtest.h>

namespace flypath::path {
namespace {

TEST(Track, ConstantIsTheSameAtEveryTime) {
  const Track track(42.5);
  EXPECT_FALSE(track.animated());
  for (const double t : {-1.0, 0.0, 3.0, 1e6}) EXPECT_EQ(track.valueAt(t), 42.5);
}

TEST(Track, ValuesAtKeysAreExactAndHeldOutside) {
  for (const KeyEase ease :
       {KeyEase::Smooth, KeyEase::Linear, KeyEase::In, KeyEase::Out, KeyEase::InOut}) {
    const Track track({{1.0, 50.0, ease}, {3.0, 30.0, ease}, {4.5, 30.0, ease}, {6.0, 70.0, ease}});
    EXPECT_TRUE(track.animated());
    EXPECT_EQ(track.valueAt(1.0), 50.0) << keyEaseName(ease);
    EXPECT_EQ(track.valueAt(3.0), 30.0) << keyEaseName(ease);
    EXPECT_EQ(track.valueAt(4.5), 30.0) << keyEaseName(ease);
    EXPECT_EQ(track.valueAt(6.0), 70.0) << keyEaseName(ease);
    EXPECT_EQ(track.valueAt(0.0), 50.0) << "held before the first key";
    EXPECT_EQ(track.valueAt(9.0), 70.0) << "held after the last key";
    EXPECT_EQ(track.minValue(), 30.0);
    EXPECT_EQ(track.maxValue(), 70.0);
  }
}

// Between two keys the value moves monotonically from one to the other, never beyond.
TEST(Track, NoOvershootAndMonotoneBetweenKeys) {
  for (const KeyEase ease :
       {KeyEase::Smooth, KeyEase::Linear, KeyEase::In, KeyEase::Out, KeyEase::InOut}) {
    const std::vector<TrackKey> keys = {{0.0, 50.0, ease},
                                        {1.0, 20.0, ease},
                                        {1.2, 80.0, ease},
                                        {5.0, 79.0, ease},
                                        {5.1, 10.0, ease}};
    const Track track(keys);
    for (size_t k = 0; k + 1 < keys.size(); ++k) {
      const double lo = std::min(keys[k].value, keys[k + 1].value);
      const double hi = std::max(keys[k].value, keys[k + 1].value);
      const double direction = keys[k + 1].value > keys[k].value ? 1.0 : -1.0;
      double previous = keys[k].value;
      for (int i = 1; i <= 200; ++i) {
        const double t =
            keys[k].timeSeconds + (keys[k + 1].timeSeconds - keys[k].timeSeconds) * i / 200;
        const double value = track.valueAt(t);
        EXPECT_GE(value, lo) << keyEaseName(ease) << " t=" << t;
        EXPECT_LE(value, hi) << keyEaseName(ease) << " t=" << t;
        EXPECT_GE((value - previous) * direction, -1e-12) << keyEaseName(ease) << " t=" << t;
        previous = value;
      }
    }
  }
}

TEST(Track, EasesShapeTheSegmentEndingAtTheirKey) {
  const Track linear({{0.0, 0.0}, {2.0, 10.0, KeyEase::Linear}});
  EXPECT_DOUBLE_EQ(linear.valueAt(0.5), 2.5);
  const Track inOut({{0.0, 0.0}, {2.0, 10.0, KeyEase::InOut}});
  EXPECT_DOUBLE_EQ(inOut.valueAt(1.0), 5.0);             // smoothstep(1/2) = 1/2
  EXPECT_DOUBLE_EQ(inOut.valueAt(0.5), 10.0 * 0.15625);  // 3x^2 - 2x^3 at 1/4
  // Two smooth keys: the cubic with the secant slope at both ends is the straight line.
  const Track smooth({{0.0, 0.0}, {2.0, 10.0}});
  EXPECT_DOUBLE_EQ(smooth.valueAt(0.5), 2.5);
}

}  // namespace
}  // namespace flypath::path
