#pragma once

// Progress within a long frame: a frame of 8K at thousands of spp renders for hours, and a
// per-frame progress line alone would say nothing until it ends. While a frame renders, a
// watcher thread prints, every `interval` once the frame has run that long,
//   frame 12: 37% of its tiles, elapsed 1m 50s, ETA 3m 07s
// (the ETA from the tiles done so far). Frames shorter than `interval` print nothing here.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <thread>

namespace flypath::app {

class FrameProgress {
 public:
  // `tilesDone` is the counter the renderer increments (RenderOptions::tilesDone), `tiles`
  // the tiles of one frame. Prints nothing when `quiet`.
  FrameProgress(std::atomic<std::uint64_t>& tilesDone, int tiles, bool quiet,
                std::chrono::milliseconds interval = std::chrono::seconds(10));
  ~FrameProgress();  // stops and joins the watcher
  FrameProgress(const FrameProgress&) = delete;
  FrameProgress& operator=(const FrameProgress&) = delete;

  // Frame `frame` starts rendering now / has finished (or was abandoned).
  void begin(int frame);
  void end();

 private:
  using Clock = std::chrono::steady_clock;
  void watch();

  std::atomic<std::uint64_t>& tilesDone_;
  const int tiles_;
  const bool quiet_;
  const std::chrono::milliseconds interval_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  bool rendering_ = false;
  int frame_ = 0;
  std::uint64_t tilesAtBegin_ = 0;
  Clock::time_point begun_;
  std::thread watcher_;
};

}  // namespace flypath::app
