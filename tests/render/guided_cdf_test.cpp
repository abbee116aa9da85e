// GuidedCdfs: the guide-table search returns the index and offset of the binary search over
// the whole table (searchCdf, the environment's sampler before it) bit for bit, at every
// kind of u that could tell them apart: each CDF value and its float neighbours, each bucket
// boundary and its neighbours, 0, the largest float below 1, runs of zero-width entries, and
// u outside [0, 1).

#include "render/guided_cdf.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

namespace flypath::render {
namespace {

// `tables` CDFs of `count` entries with random weights, a third of them zero (so that runs of
// equal CDF values occur), normalized as the environment light does (sums in double, the
// last value exactly 1).
std::vector<float> randomCdfs(std::size_t tables, std::size_t count, std::uint32_t seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> weight(0.0, 1.0);
  std::vector<float> cdfs;
  for (std::size_t table = 0; table < tables; ++table) {
    std::vector<double> w(count);
    double total = 0.0;
    for (double& x : w) {
      x = random() % 3 == 0 ? 0.0 : weight(random);
      total += x;
    }
    if (table % 5 == 4) {  // an all-black row
      std::fill(w.begin(), w.end(), 0.0);
      total = 0.0;
    }
    cdfs.push_back(0.0f);
    double running = 0.0;
    for (std::size_t i = 0; i < count; ++i) {
      running += w[i];
      cdfs.push_back(i + 1 == count ? 1.0f
                     : total > 0.0  ? float(running / total)
                                    : float(i + 1) / float(count));
    }
  }
  return cdfs;
}

// The u values worth trying for one table.
std::vector<float> probes(const float* cdf, std::size_t count) {
  std::vector<float> u = {0.0f, std::numeric_limits<float>::denorm_min(), 0.5f,
                          std::nextafter(1.0f, 0.0f)};
  for (std::size_t i = 0; i <= count; ++i)
    for (float x : {cdf[i], std::nextafter(cdf[i], 0.0f), std::nextafter(cdf[i], 2.0f)})
      if (x >= 0.0f && x < 1.0f) u.push_back(x);
  for (int k = 0; k <= 4096; ++k) {
    const float boundary = float(k) / 4096.0f;  // every bucket boundary of G <= 4096
    for (float x : {boundary, std::nextafter(boundary, 0.0f), std::nextafter(boundary, 2.0f)})
      if (x >= 0.0f && x < 1.0f) u.push_back(x);
  }
  std::mt19937 random(7);
  for (int k = 0; k < 2000; ++k) u.push_back(float(random() >> 8) * (1.0f / 16777216.0f));
  return u;
}

TEST(GuidedCdfs, FindsWhatTheFullBinarySearchFinds) {
  for (std::size_t count : {1u, 2u, 3u, 5u, 8u, 17u, 100u, 512u, 1000u, 4096u}) {
    const std::size_t tables = 7;
    const std::vector<float> cdfs = randomCdfs(tables, count, std::uint32_t(count));
    const GuidedCdfs guided(cdfs, tables, count);
    for (std::size_t table = 0; table < tables; ++table) {
      const float* cdf = &cdfs[table * (count + 1)];
      for (float u : probes(cdf, count)) {
        float expectedOffset = -1.0f, offset = -2.0f;
        const std::size_t expected = searchCdf(cdf, count, u, expectedOffset);
        const std::size_t got = guided.sample(table, u, offset);
        ASSERT_EQ(got, expected) << "count=" << count << " table=" << table << " u=" << u;
        ASSERT_EQ(offset, expectedOffset) << "count=" << count << " u=" << u;
        // What the search promises: u in [cdf[i], cdf[i + 1]) of a non-empty entry.
        ASSERT_LT(got, count);
        if (cdf[got + 1] > cdf[got]) {
          EXPECT_LE(cdf[got], u);
          EXPECT_LT(u, cdf[got + 1]) << "count=" << count << " u=" << u;
        }
        EXPECT_GE(offset, 0.0f);
        EXPECT_LT(offset, 1.0f);
      }
    }
  }
}

TEST(GuidedCdfs, UOutsideTheUnitIntervalIsSearchedInFull) {
  const std::vector<float> cdfs = randomCdfs(1, 10, 3);
  const GuidedCdfs guided(cdfs, 1, 10);
  for (float u : {1.0f, 1.5f, -0.25f, std::numeric_limits<float>::infinity(),
                  -std::numeric_limits<float>::infinity()}) {
    float expectedOffset, offset;
    EXPECT_EQ(guided.sample(0, u, offset), searchCdf(cdfs.data(), 10, u, expectedOffset)) << u;
    EXPECT_EQ(offset, expectedOffset) << u;
  }
  EXPECT_EQ(guided.count(), 10u);
  EXPECT_EQ(guided.value(0, 10), 1.0f);
}

TEST(GuidedCdfs, RefusesTablesOfTheWrongSize) {
  EXPECT_THROW(GuidedCdfs(std::vector<float>(10, 0.0f), 2, 5), std::invalid_argument);
  EXPECT_THROW(GuidedCdfs(std::vector<float>(1, 0.0f), 1, 0), std::invalid_argument);
}

}  // namespace
}  // namespace flypath::render
