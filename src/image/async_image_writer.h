#pragma once

// Encoding and writing frames on a background thread, so that the encoding of one frame
// overlaps the rendering of the next (a 1280x720 PNG costs as much as tracing it).

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "image/float_image.h"
#include "image/image_writer.h"

namespace flypath::image {

// One frame to write: what writeImage() takes.
struct ImageWriteJob {
  std::string path;
  FloatImage film;
  ImageWriteOptions options;
  FrameMetadata metadata;
};

// A single background thread writing frames in the order they were submitted, through a
// bounded queue: submit() blocks while `capacity` frames wait, so at most capacity + 1 frames
// (those waiting and the one being written) are held besides the one being rendered. Files
// are the same as writeImage() would write in the calling thread, whatever the timing.
//
// The first error of the worker (an IoError for a full disk, say) is kept; the frames still
// waiting are dropped (they would fail the same way, and the run is ending), and the error
// is rethrown in the calling thread by the next submit() and by finish(), every time after.
// Frames written before it stay on disk, complete.
class AsyncImageWriter {
 public:
  using WriteFunction = std::function<void(const ImageWriteJob&)>;

  static constexpr std::size_t kDefaultCapacity = 2;

  // `write` does the work (writeImage() by default; tests pass their own). Throws
  // std::invalid_argument if capacity is 0.
  explicit AsyncImageWriter(std::size_t capacity = kDefaultCapacity, WriteFunction write = {});
  // Writes what is still waiting and joins the thread; errors are swallowed (a destructor
  // cannot throw, and when one runs early the caller is already failing for another reason).
  // Call finish() to learn whether everything was written.
  ~AsyncImageWriter();
  AsyncImageWriter(const AsyncImageWriter&) = delete;
  AsyncImageWriter& operator=(const AsyncImageWriter&) = delete;

  // Queues a frame, blocking while the queue is full. Rethrows the worker's error, if any,
  // instead of queueing. Throws std::logic_error after finish().
  void submit(ImageWriteJob job);

  // Writes every waiting frame, joins the thread, and rethrows the worker's error if there
  // was one. Idempotent.
  void finish();

  // Frames written so far (for progress reports).
  std::size_t framesWritten() const;

  // The pixel buffer (FloatImage::pixels) of a frame already written, for the next frame to
  // render into instead of allocating and zeroing a new one (a 1280x720 frame is 14.7 MB, and
  // the zeroing runs while the render threads wait); empty when none is free. Its contents
  // are the old frame's: the caller overwrites every value. At most `capacity` + 1 are kept.
  std::vector<float> reusablePixels();

 private:
  void run();

  const std::size_t capacity_;
  const WriteFunction write_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;  // queue, error or closing changed
  std::deque<ImageWriteJob> queue_;
  std::vector<std::vector<float>> spare_;  // pixel buffers of frames written
  std::exception_ptr error_;
  std::size_t written_ = 0;
  bool closing_ = false;
  bool finished_ = false;
  std::thread worker_;  // last: it starts once everything above is initialized
};

}  // namespace flypath::image
