#pragma once

// Requests too big to finish, refused before any work: a frame of more samples than any
// machine renders in days, or whose buffers do not fit in the memory the machine has free.
// So a typo (--spp 65536 for 64) or a farm template with the wrong size is an error in the
// first second, never a render that runs for months or is killed for memory.

#include <cstdint>
#include <optional>

#include "core/source_loc.h"

namespace flypath::app {

// At most 2^38 (2.7e11) camera samples per frame: 8K (7680x4320) at 8192 spp, or 16384^2 at
// 1024 spp. At 4 million samples a second (a fast 2-core rate for a simple scene) that is
// 19 hours per frame.
inline constexpr std::uint64_t kMaxSamplesPerFrame = std::uint64_t(1) << 38;
inline constexpr double kNominalSamplesPerSecond = 4e6;

// What the render of one frame holds in memory besides the scene: the float RGBA film, the
// copy the background writer encodes while the next frame renders, and the encoder's own
// buffer (`extraBytesPerPixel` more for AOV channels).
std::uint64_t frameBufferBytes(int width, int height, int extraBytesPerPixel = 0);

// The memory the machine has free now (MemAvailable of /proc/meminfo), if known.
std::optional<std::uint64_t> availableMemoryBytes();

// Throws Error located at `where` when width x height x spp exceeds kMaxSamplesPerFrame,
// naming the samples, the time that would take at kNominalSamplesPerSecond and the limit;
// throws IoError (exit 1) when frameBufferBytes exceeds `availableBytes` (when known), naming
// both. Nothing is thrown for anything that fits.
void checkRenderBudget(int width, int height, int samplesPerPixel, const SourceLoc& where,
                       std::optional<std::uint64_t> availableBytes, int extraBytesPerPixel = 0);

}  // namespace flypath::app
