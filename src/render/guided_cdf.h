#pragma once

// Drawing an index from tabulated cumulative distributions, as fast as a table lookup and
// with exactly the result of a binary search over the whole table.
//
// A guide table (the cutpoint method of Chen and Asau, "On generating random variates from an
// empirical distribution", AIIE Transactions 6, 1974; Devroye, "Non-Uniform Random Variate
// Generation", 1986, III.2.4) splits [0, 1) into G = 2^k equal buckets and records, for each
// bucket boundary j / G, the position of the first CDF value above it. A u in bucket
// j = floor(u G) (exact: G is a power of two) has its first CDF value above u between the
// positions of its bucket's two boundaries, since that position only grows with u; the binary
// search runs over that short range (about eight values) instead of the whole table, and
// finds the same index. So the environment's samples, and the frames, are those of the plain
// search bit for bit.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace flypath::render {

class GuidedCdfs {
 public:
  GuidedCdfs() = default;
  // `cdfs` holds `tables` CDFs one after another, each `count` + 1 non-decreasing values from
  // 0 to 1 (count >= 1).
  GuidedCdfs(std::vector<float> cdfs, std::size_t tables, std::size_t count);

  // The index i of CDF `table` with cdf[i] <= u < cdf[i + 1] and cdf[i + 1] > cdf[i], for u
  // in [0, 1); and in `offset` where u lies between the two, in [0, 1). Any other u is
  // searched for over the whole table, with the same clamped result as before.
  std::size_t sample(std::size_t table, float u, float& offset) const;

  std::size_t count() const { return count_; }
  // CDF value i of `table` (0 ... count).
  float value(std::size_t table, std::size_t i) const { return cdf_[table * (count_ + 1) + i]; }

 private:
  std::size_t count_ = 0;
  std::size_t buckets_ = 1;  // G, a power of two
  std::vector<float> cdf_;
  // Per table, G + 1 positions: guide[j] = the first i with cdf[i] > j / G (count + 1 if none).
  std::vector<std::uint32_t> guide_;
};

// The reference: the same index by a binary search over all count + 1 values of `cdf`
// (std::upper_bound), as the environment light drew its samples before the guide table.
std::size_t searchCdf(const float* cdf, std::size_t count, float u, float& offset);

}  // namespace flypath::render
