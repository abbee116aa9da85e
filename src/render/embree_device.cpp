#include "render/embree_device.h"

#include "core/error.h"

namespace flypath::render {

const char* embreeErrorName(RTCError code) {
  switch (code) {
    case RTC_ERROR_NONE:
      return "RTC_ERROR_NONE";
    case RTC_ERROR_UNKNOWN:
      return "RTC_ERROR_UNKNOWN";
    case RTC_ERROR_INVALID_ARGUMENT:
      return "RTC_ERROR_INVALID_ARGUMENT";
    case RTC_ERROR_INVALID_OPERATION:
      return "RTC_ERROR_INVALID_OPERATION";
    case RTC_ERROR_OUT_OF_MEMORY:
      return "RTC_ERROR_OUT_OF_MEMORY";
    case RTC_ERROR_UNSUPPORTED_CPU:
      return "RTC_ERROR_UNSUPPORTED_CPU";
    case RTC_ERROR_CANCELLED:
      return "RTC_ERROR_CANCELLED";
  }
  return "unknown Embree error";
}

EmbreeDevice::EmbreeDevice(const std::string& isa) {
  // rtcNewDevice reports its own failure only through rtcGetDeviceError(nullptr).
  const std::string config = isa.empty() ? std::string() : "isa=" + isa;
  device_ = rtcNewDevice(config.empty() ? nullptr : config.c_str());
  if (!device_) {
    const RTCError code = rtcGetDeviceError(nullptr);
    if (!isa.empty())
      throw Error(SourceLoc{"--isa", 0, 0}, "Embree cannot use the " + isa +
                                                " kernels on this CPU (" + embreeErrorName(code) +
                                                "); leave --isa out, or choose one it has");
    throw Error(SourceLoc{"embree", 0, 0},
                std::string("cannot create an Embree device (") + embreeErrorName(code) +
                    "); Embree 3 needs an x86-64 CPU with SSE2 or later");
  }
  // At once, before any other call can fail unnoticed.
  rtcSetDeviceErrorFunction(device_, &EmbreeDevice::errorCallback, this);
  rtcSetDeviceMemoryMonitorFunction(device_, &EmbreeDevice::memoryCallback, this);
}

EmbreeDevice::~EmbreeDevice() {
  if (device_) rtcReleaseDevice(device_);
}

void EmbreeDevice::errorCallback(void* user, RTCError code, const char* message) {
  auto* self = static_cast<EmbreeDevice*>(user);
  // Embree may call this from its worker threads; the first error is the informative one.
  std::lock_guard<std::mutex> lock(self->mutex_);
  if (self->firstError_ != RTC_ERROR_NONE) return;
  self->firstError_ = code;
  self->firstMessage_ = message ? message : "";
  self->hasError_.store(true, std::memory_order_release);
}

bool EmbreeDevice::memoryCallback(void* user, ssize_t bytes, bool /*post*/) {
  auto* self = static_cast<EmbreeDevice*>(user);
  const std::ptrdiff_t now = self->bytes_.fetch_add(bytes, std::memory_order_relaxed) + bytes;
  std::ptrdiff_t peak = self->peakBytes_.load(std::memory_order_relaxed);
  while (now > peak && !self->peakBytes_.compare_exchange_weak(peak, now)) {
  }
  return true;  // never veto an allocation: running out is reported as an error instead
}

void EmbreeDevice::throwIfError(const char* what) {
  if (!hasError_.load(std::memory_order_acquire)) return;
  RTCError code;
  std::string message;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    code = firstError_;
    message = std::move(firstMessage_);
    firstError_ = RTC_ERROR_NONE;
    firstMessage_.clear();
    hasError_.store(false, std::memory_order_release);
  }
  std::string text = std::string("Embree failed while ") + what + ": " + embreeErrorName(code);
  if (!message.empty()) text += " (" + message + ")";
  if (code == RTC_ERROR_OUT_OF_MEMORY)
    throw IoError(SourceLoc{"embree", 0, 0}, text + "; the scene needs more memory than there is");
  throw Error(SourceLoc{"embree", 0, 0}, text);
}

}  // namespace flypath::render
