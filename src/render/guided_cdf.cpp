#include "render/guided_cdf.h"

#include <algorithm>
#include <bit>
#include <stdexcept>

namespace flypath::render {

namespace {

// From the position `after` of the first value above u to the index and the offset within it.
std::size_t indexBefore(const float* cdf, std::size_t count, const float* after, float u,
                        float& offset) {
  std::size_t i = std::size_t(std::max<std::ptrdiff_t>(after - cdf - 1, 0));
  i = std::min(i, count - 1);
  const float width = cdf[i + 1] - cdf[i];
  offset = width > 0.0f ? std::clamp((u - cdf[i]) / width, 0.0f, 0x1.fffffep-1f) : 0.0f;
  return i;
}

}  // namespace

std::size_t searchCdf(const float* cdf, std::size_t count, float u, float& offset) {
  return indexBefore(cdf, count, std::upper_bound(cdf, cdf + count + 1, u), u, offset);
}

GuidedCdfs::GuidedCdfs(std::vector<float> cdfs, std::size_t tables, std::size_t count)
    : count_(count), cdf_(std::move(cdfs)) {
  if (count == 0 || cdf_.size() != tables * (count + 1) || count >= (std::size_t(1) << 31))
    throw std::invalid_argument("GuidedCdfs: the tables do not have count + 1 values each");
  // About eight CDF values (32 bytes, mostly one cache line) per bucket: the guide of a
  // 512-wide map's rows is 66 kB, which stays in cache where one entry per value (525 kB, as
  // much as the CDFs) would miss it as often as the CDF itself.
  buckets_ = std::max<std::size_t>(1, std::bit_floor(count) / 8);
  guide_.resize(tables * (buckets_ + 1));
  for (std::size_t table = 0; table < tables; ++table) {
    const float* cdf = &cdf_[table * (count + 1)];
    std::uint32_t* guide = &guide_[table * (buckets_ + 1)];
    for (std::size_t j = 0; j <= buckets_; ++j) {
      const float boundary = float(j) / float(buckets_);  // exact: a power of two
      guide[j] = std::uint32_t(std::upper_bound(cdf, cdf + count + 1, boundary) - cdf);
    }
  }
}

std::size_t GuidedCdfs::sample(std::size_t table, float u, float& offset) const {
  const float* cdf = &cdf_[table * (count_ + 1)];
  if (!(u >= 0.0f && u < 1.0f)) return searchCdf(cdf, count_, u, offset);
  // j / G <= u < (j + 1) / G exactly, so the first value above u lies in [guide[j], guide[j + 1]].
  const std::size_t j = std::size_t(u * float(buckets_));
  const std::uint32_t* guide = &guide_[table * (buckets_ + 1) + j];
  const float* after = std::upper_bound(cdf + guide[0], cdf + guide[1], u);
  return indexBefore(cdf, count_, after, u, offset);
}

}  // namespace flypath::render
