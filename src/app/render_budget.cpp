#include "app/render_budget.h"

#include <fstream>
#include <sstream>
#include <string>

#include <fmt/format.h>

#include "core/error.h"

namespace flypath::app {
namespace {

// "52 days", "19 hours", "40 minutes": the time in the largest unit that is at least 1.
std::string duration(double seconds) {
  const double minutes = seconds / 60.0, hours = minutes / 60.0, days = hours / 24.0;
  const double years = days / 365.25;
  if (years >= 2.0) return fmt::format("{:.0f} years", years);
  if (days >= 2.0) return fmt::format("{:.0f} days", days);
  if (hours >= 2.0) return fmt::format("{:.0f} hours", hours);
  return fmt::format("{:.0f} minutes", minutes);
}

std::string gigabytes(std::uint64_t bytes) {
  return fmt::format("{:.1f} GB", double(bytes) / 1e9);
}

}  // namespace

std::uint64_t frameBufferBytes(int width, int height, int extraBytesPerPixel) {
  const std::uint64_t pixels = std::uint64_t(width) * std::uint64_t(height);
  // Film (4 floats), the writer's copy (4 floats), the encoder's buffer (up to 4 floats).
  return pixels * std::uint64_t(3 * 16 + extraBytesPerPixel);
}

std::optional<std::uint64_t> availableMemoryBytes() {
  std::ifstream meminfo("/proc/meminfo");
  std::string line;
  while (std::getline(meminfo, line)) {
    std::istringstream fields(line);
    std::string key;
    std::uint64_t kilobytes = 0;
    if (fields >> key >> kilobytes && key == "MemAvailable:") return kilobytes * 1024;
  }
  return std::nullopt;
}

void checkRenderBudget(int width, int height, int samplesPerPixel, const SourceLoc& where,
                       std::optional<std::uint64_t> availableBytes, int extraBytesPerPixel) {
  const std::uint64_t samples =
      std::uint64_t(width) * std::uint64_t(height) * std::uint64_t(samplesPerPixel);
  if (samples > kMaxSamplesPerFrame)
    throw Error(where,
                fmt::format("{}x{} pixels at {} spp is {:.2g} samples per frame, about {} per "
                            "frame at {:.0f} million samples a second; at most {:.2g} (2^38) "
                            "samples per frame: lower the spp or the size",
                            width, height, samplesPerPixel, double(samples),
                            duration(double(samples) / kNominalSamplesPerSecond),
                            kNominalSamplesPerSecond / 1e6, double(kMaxSamplesPerFrame)));
  const std::uint64_t bytes = frameBufferBytes(width, height, extraBytesPerPixel);
  if (availableBytes && bytes > *availableBytes)
    throw IoError(where, fmt::format("the buffers of a {}x{} frame take {} and this machine has "
                                     "{} of memory free; lower the size or free memory",
                                     width, height, gigabytes(bytes), gigabytes(*availableBytes)));
}

}  // namespace flypath::app
