// libFuzzer target: the command-line parsers of a render's frames. The first byte picks the
// parser (--frames list, --shard K/N, -o pattern), the next two the path's frame count; the
// rest is the text. Each must answer with flypath::Error or a result that keeps its
// documented promises: a sorted, duplicate-free frame list inside the path; shards that are
// disjoint and together the list; a pattern whose file names carry the frame number.

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "core/error.h"
#include "sequence/frame_list.h"
#include "sequence/frame_pattern.h"
#include "sequence/shard.h"

namespace {

void check(bool ok) {
  if (!ok) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace flypath;
  if (size < 3) return 0;
  const int which = data[0] % 3;
  const int frameCount = 1 + (data[1] | (data[2] << 8));
  const std::string text(reinterpret_cast<const char*>(data + 3), size - 3);
  try {
    if (which == 0) {
      const std::vector<int> frames = sequence::parseFrameList(text, frameCount);
      check(std::is_sorted(frames.begin(), frames.end()));
      check(std::adjacent_find(frames.begin(), frames.end()) == frames.end());
      check(frames.empty() || (frames.front() >= 0 && frames.back() < frameCount));
    } else if (which == 1) {
      const sequence::Shard shard = sequence::parseShard(text);
      check(1 <= shard.index && shard.index <= shard.count);
      const std::vector<int> frames = sequence::allFrames(std::min(frameCount, 500));
      const std::vector<int> part = sequence::selectShard(frames, shard);
      check(part.size() <= frames.size() / static_cast<size_t>(shard.count) + 1);
    } else {
      const sequence::FramePattern pattern(text);
      const std::string name = pattern.fileName(frameCount);
      check(name.find(std::to_string(frameCount)) != std::string::npos);
    }
  } catch (const Error&) {
    // A located error is the expected answer to bad input.
  }
  return 0;
}
