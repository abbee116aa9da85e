#pragma once

// Splitting a sequence across machines with no coordination: --shard K/N.

#include <string_view>
#include <vector>

#include "core/source_loc.h"

namespace flypath::sequence {

// The K-th of N parts of a frame list, 1 <= index <= count.
struct Shard {
  int index = 1;
  int count = 1;
};

// Parses "K/N" (spaces allowed around the numbers), 1 <= K <= N. Throws Error located at
// `loc` naming the text and the allowed form.
Shard parseShard(std::string_view text, const SourceLoc& loc = SourceLoc{"--shard", 0, 0});

// The frames of `shard`: interleaved, the i-th frame of `frames` (0-based position in the
// list, not the frame number) goes to shard (i mod N) + 1. So 1-10 in 3 shards is
// {1,4,7,10}, {2,5,8}, {3,6,9}.
//
// Why interleaved rather than contiguous blocks: the cost of a frame follows the path (the
// camera flies into a detailed part of the scene for a while), so contiguous blocks would
// give one machine all the expensive frames; interleaving spreads every stretch of the path
// over all machines, so they finish at about the same time, and the first frames written by
// all shards together already cover the whole flythrough. Shard sizes differ by at most one.
//
// The shards of one list are disjoint and together are the list, in its order. Every machine
// must pass the same --frames; apply the shard before skipping completed frames (--resume),
// so the partition never depends on what is already on disk.
std::vector<int> selectShard(const std::vector<int>& frames, const Shard& shard);

}  // namespace flypath::sequence
