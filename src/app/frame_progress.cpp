#include "app/frame_progress.h"

#include <algorithm>
#include <cstdio>

#include "app/command_support.h"

namespace flypath::app {

FrameProgress::FrameProgress(std::atomic<std::uint64_t>& tilesDone, int tiles, bool quiet,
                             std::chrono::milliseconds interval)
    : tilesDone_(tilesDone), tiles_(std::max(1, tiles)), quiet_(quiet), interval_(interval) {
  if (!quiet_) watcher_ = std::thread([this] { watch(); });
}

FrameProgress::~FrameProgress() {
  {
    const std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  if (watcher_.joinable()) watcher_.join();
}

void FrameProgress::begin(int frame) {
  {
    const std::lock_guard lock(mutex_);
    rendering_ = true;
    frame_ = frame;
    tilesAtBegin_ = tilesDone_.load(std::memory_order_relaxed);
    begun_ = Clock::now();
  }
  wake_.notify_all();
}

void FrameProgress::end() {
  {
    const std::lock_guard lock(mutex_);
    rendering_ = false;
  }
  wake_.notify_all();
}

void FrameProgress::watch() {
  std::unique_lock lock(mutex_);
  while (!stop_) {
    if (!rendering_) {
      wake_.wait(lock, [this] { return stop_ || rendering_; });
      continue;
    }
    // One line per interval of this frame; a new frame (or the end) wakes the wait early.
    const int frame = frame_;
    const Clock::time_point begun = begun_;
    Clock::time_point next = begun + interval_;
    while (!stop_ && rendering_ && frame_ == frame && begun_ == begun) {
      if (wake_.wait_until(lock, next, [&] {
            return stop_ || !rendering_ || frame_ != frame || begun_ != begun;
          }))
        break;
      const double elapsed = std::chrono::duration<double>(Clock::now() - begun).count();
      const double done = std::min(
          1.0, double(tilesDone_.load(std::memory_order_relaxed) - tilesAtBegin_) / tiles_);
      const double eta = done > 0.0 ? elapsed * (1.0 - done) / done : 0.0;
      std::fprintf(stderr, "frame %d: %.0f%% of its tiles, elapsed %s, ETA %s\n", frame,
                   100.0 * done, formatDuration(elapsed).c_str(),
                   done > 0.0 ? formatDuration(eta).c_str() : "unknown");
      next += interval_;
    }
  }
}

}  // namespace flypath::app
