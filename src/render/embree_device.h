#pragma once

// One Embree device per Renderer, with its error callback registered the moment it exists, so
// that no failure of a later call goes unnoticed, and a memory monitor for the statistics.

#include <atomic>
#include <cstddef>
#include <mutex>
#include <string>

#include <embree3/rtcore.h>

namespace flypath::render {

class EmbreeDevice {
 public:
  // Creates the device. Embree's own thread control (its "threads=" configuration) is left
  // alone on purpose: with TBB tasking it would install a process-wide tbb::global_control.
  // The renderer limits threads with a tbb::task_arena instead. Throws flypath::Error if
  // Embree cannot create a device (for instance, an unsupported CPU).
  // `isa` empty: Embree's own choice (the best the CPU has); else "sse4.2", "avx2" or
  // "avx512" (Embree's device config isa=...; the CPU must have it).
  explicit EmbreeDevice(const std::string& isa = "");
  ~EmbreeDevice();
  EmbreeDevice(const EmbreeDevice&) = delete;
  EmbreeDevice& operator=(const EmbreeDevice&) = delete;

  RTCDevice handle() const { return device_; }

  // Throws the first error Embree reported since the last check, if any, as flypath::Error
  // (IoError for out-of-memory, a failure of the environment) with `what` naming the step
  // ("building the scene"), then clears it. Cheap when there is none.
  void throwIfError(const char* what);

  std::size_t bytesInUse() const { return bytes_.load(std::memory_order_relaxed); }
  std::size_t peakBytes() const { return peakBytes_.load(std::memory_order_relaxed); }

 private:
  static void errorCallback(void* user, RTCError code, const char* message);
  static bool memoryCallback(void* user, ssize_t bytes, bool post);

  RTCDevice device_ = nullptr;
  std::mutex mutex_;
  RTCError firstError_ = RTC_ERROR_NONE;
  std::string firstMessage_;
  std::atomic<bool> hasError_{false};
  std::atomic<std::ptrdiff_t> bytes_{0};
  std::atomic<std::ptrdiff_t> peakBytes_{0};
};

// "RTC_ERROR_OUT_OF_MEMORY" and so on.
const char* embreeErrorName(RTCError code);

}  // namespace flypath::render
