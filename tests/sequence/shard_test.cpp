#include "sequence/shard.h"

#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/error.h"
#include "sequence/frame_list.h"
#include "sequence_test_support.h"

namespace flypath::sequence {
namespace {

using testing::errorText;

std::string shardError(const std::string& text) {
  return errorText([&] { parseShard(text); });
}

TEST(ParseShard, ReadsKOverN) {
  const Shard shard = parseShard("2/4");
  EXPECT_EQ(shard.index, 2);
  EXPECT_EQ(shard.count, 4);
  const Shard spaced = parseShard(" 3 / 3 ");
  EXPECT_EQ(spaced.index, 3);
  EXPECT_EQ(spaced.count, 3);
  EXPECT_EQ(parseShard("1/1").count, 1);
}

TEST(ParseShard, ErrorNotAShard) {
  for (const std::string text :
       {"", "2", "2/", "/4", "a/b", "2/4/8", "-1/4", "2/+4", "1.5/4", "99999999999/99999999999"}) {
    EXPECT_EQ(shardError(text),
              "--shard: error: '" + text +
                  "' is not a shard; use K/N (the K-th of N parts, 1 <= K <= N), e.g. 2/4")
        << "text=" << text;
  }
}

TEST(ParseShard, ErrorNoParts) {
  EXPECT_EQ(shardError("1/0"),
            "--shard: error: the shard '1/0' has N = 0 parts; N must be at least 1");
}

TEST(ParseShard, ErrorKOutsideOneToN) {
  EXPECT_EQ(shardError("5/4"),
            "--shard: error: the shard '5/4' does not exist; K must be from 1 to 4");
  EXPECT_EQ(shardError("0/4"),
            "--shard: error: the shard '0/4' does not exist; K must be from 1 to 4");
}

TEST(SelectShard, IsInterleaved) {
  const std::vector<int> frames = parseFrameList("1-10", 11);
  EXPECT_EQ(selectShard(frames, {1, 3}), (std::vector<int>{1, 4, 7, 10}));
  EXPECT_EQ(selectShard(frames, {2, 3}), (std::vector<int>{2, 5, 8}));
  EXPECT_EQ(selectShard(frames, {3, 3}), (std::vector<int>{3, 6, 9}));
  EXPECT_EQ(selectShard(frames, {1, 1}), frames);
}

// Positions in the list, not frame numbers, decide: a stepped list splits evenly too.
TEST(SelectShard, InterleavesListPositionsNotFrameNumbers) {
  const std::vector<int> frames = parseFrameList("0-40x4", 41);  // 0, 4, ..., 40
  EXPECT_EQ(selectShard(frames, {1, 2}), (std::vector<int>{0, 8, 16, 24, 32, 40}));
  EXPECT_EQ(selectShard(frames, {2, 2}), (std::vector<int>{4, 12, 20, 28, 36}));
}

TEST(SelectShard, MoreShardsThanFramesLeavesSomeEmpty) {
  const std::vector<int> frames{3, 9};
  EXPECT_EQ(selectShard(frames, {1, 4}), (std::vector<int>{3}));
  EXPECT_EQ(selectShard(frames, {2, 4}), (std::vector<int>{9}));
  EXPECT_TRUE(selectShard(frames, {3, 4}).empty());
  EXPECT_TRUE(selectShard(frames, {4, 4}).empty());
}

// The property the machines rely on: for any list and any N, the N shards are disjoint, their
// union is the list, each keeps the list's order, and their sizes differ by at most one.
TEST(SelectShard, ShardsPartitionTheListForRandomListsAndCounts) {
  std::mt19937 random(424242);
  std::uniform_int_distribution<int> length(0, 300), shardCount(1, 17);
  std::bernoulli_distribution keep(0.6);
  for (int trial = 0; trial < 500; ++trial) {
    std::vector<int> frames;
    for (int f = 0, n = length(random); f < n; ++f)
      if (keep(random)) frames.push_back(f);
    const int count = shardCount(random);
    std::vector<int> owner(frames.empty() ? 0 : static_cast<size_t>(frames.back() + 1), 0);
    size_t total = 0, smallest = frames.size(), largest = 0;
    for (int k = 1; k <= count; ++k) {
      const std::vector<int> part = selectShard(frames, {k, count});
      EXPECT_TRUE(std::is_sorted(part.begin(), part.end()));
      for (int f : part) {
        ASSERT_TRUE(std::binary_search(frames.begin(), frames.end(), f)) << "frame=" << f;
        EXPECT_EQ(owner[static_cast<size_t>(f)], 0)
            << "frame " << f << " is in shards " << owner[static_cast<size_t>(f)] << " and " << k;
        owner[static_cast<size_t>(f)] = k;
      }
      total += part.size();
      smallest = std::min(smallest, part.size());
      largest = std::max(largest, part.size());
    }
    EXPECT_EQ(total, frames.size()) << "trial=" << trial << " count=" << count;
    EXPECT_LE(largest - smallest, 1u) << "trial=" << trial << " count=" << count;
  }
}

TEST(SelectShard, RejectsAShardThatDoesNotExist) {
  EXPECT_THROW(selectShard({1, 2}, {0, 2}), std::invalid_argument);
  EXPECT_THROW(selectShard({1, 2}, {3, 2}), std::invalid_argument);
}

}  // namespace
}  // namespace flypath::sequence
