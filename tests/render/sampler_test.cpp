// render::SampleStream: counter-based random numbers that depend on (seed, frame, pixel,
// sample, dimension) and nothing else, and look uniform and independent.

#include "render/sampler.h"

#include <array>
#include <cmath>
#include <set>

#include <gtest/gtest.h>

namespace flypath::render {
namespace {

TEST(SampleStream, SameKeySameNumbers) {
  const SampleStream a(42, 7, 12345, 3), b(42, 7, 12345, 3);
  for (std::uint32_t bounce = 0; bounce < 8; ++bounce) {
    EXPECT_EQ(a.get1D(Dimension::Roulette, bounce), b.get1D(Dimension::Roulette, bounce));
    float au, av, bu, bv;
    a.get2D(Dimension::LightPosition, bounce, 2, au, av);
    b.get2D(Dimension::LightPosition, bounce, 2, bu, bv);
    EXPECT_EQ(au, bu);
    EXPECT_EQ(av, bv);
  }
}

TEST(SampleStream, EveryKeyPartMatters) {
  const float base = SampleStream(1, 2, 3, 4).get1D(Dimension::LobeChoice, 0);
  EXPECT_NE(base, SampleStream(9, 2, 3, 4).get1D(Dimension::LobeChoice, 0));
  EXPECT_NE(base, SampleStream(1, 9, 3, 4).get1D(Dimension::LobeChoice, 0));
  EXPECT_NE(base, SampleStream(1, 2, 9, 4).get1D(Dimension::LobeChoice, 0));
  EXPECT_NE(base, SampleStream(1, 2, 3, 9).get1D(Dimension::LobeChoice, 0));
  EXPECT_NE(base, SampleStream(1, 2, 3, 4).get1D(Dimension::Roulette, 0));
  EXPECT_NE(base, SampleStream(1, 2, 3, 4).get1D(Dimension::LobeChoice, 1));
  EXPECT_NE(base, SampleStream(1, 2, 3, 4).get1D(Dimension::LobeChoice, 0, 1));
}

TEST(SampleStream, KeysDoNotCollideAcrossNeighbouringPixelsAndSamples) {
  std::set<std::uint64_t> keys;
  for (std::uint32_t frame = 0; frame < 4; ++frame)
    for (std::uint32_t pixel = 0; pixel < 256; ++pixel)
      for (std::uint32_t sample = 0; sample < 16; ++sample)
        keys.insert(SampleStream(0, frame, pixel, sample).key());
  EXPECT_EQ(keys.size(), 4u * 256u * 16u);
}

TEST(SampleStream, UniformInUnitIntervalAndUncorrelated) {
  // 64-bin chi-square of 2^18 numbers over pixels, and the correlation of the two halves
  // of get2D.
  constexpr int kBins = 64, kCount = 1 << 18;
  std::array<int, kBins> bins{};
  double sumUV = 0.0, sumU = 0.0, sumV = 0.0;
  for (int i = 0; i < kCount; ++i) {
    const SampleStream s(5, 1, std::uint32_t(i), 0);
    float u, v;
    s.get2D(Dimension::BsdfDirection, 2, 0, u, v);
    ASSERT_GE(u, 0.0f);
    ASSERT_LT(u, 1.0f);
    ASSERT_GE(v, 0.0f);
    ASSERT_LT(v, 1.0f);
    ++bins[int(u * kBins)];
    sumU += u;
    sumV += v;
    sumUV += double(u) * v;
  }
  double chi2 = 0.0;
  const double expected = double(kCount) / kBins;
  for (int b : bins) chi2 += (b - expected) * (b - expected) / expected;
  EXPECT_LT(chi2, 120.0) << "63 degrees of freedom: 120 is beyond the 99.99th percentile";
  const double covariance = sumUV / kCount - (sumU / kCount) * (sumV / kCount);
  EXPECT_NEAR(covariance, 0.0, 4.0 / std::sqrt(double(kCount)) / 12.0);
  EXPECT_NEAR(sumU / kCount, 0.5, 0.005);
}

}  // namespace
}  // namespace flypath::render
