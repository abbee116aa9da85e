#pragma once

// What a render may change about a scene's own settings: the command-line overrides, the
// sampling seed and the thread count. Unset overrides keep the scene's values.

#include <atomic>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

#include "scene/scene.h"

namespace flypath::render {

// Animated: the frame number enters every sample's random numbers, so the noise changes from
// frame to frame; Fixed: the same pattern every frame (a still camera renders identical
// frames).
using SeedMode = scene::RenderSettings::SeedMode;

// The AOVs a render adds to its films (render --aovs; film.h says what each holds).
struct Aovs {
  bool depth = false;
  bool normal = false;
  bool albedo = false;
  bool any() const { return depth || normal || albedo; }
};

struct RenderOptions {
  std::optional<int> samplesPerPixel;  // >= 1; default scene.render.samplesPerPixel
  std::optional<int> maxBounces;       // >= 0; default scene.render.maxBounces
  std::optional<int> width;            // pixels, >= 1; default scene.render.width
  std::optional<int> height;           // pixels, >= 1; default scene.render.height
  // Any value; with the frame, pixel and sample index it determines every random number.
  std::optional<std::uint64_t> seed;  // default scene.render.seed
  std::optional<SeedMode> seedMode;   // default scene.render.seedMode
  int threads = 0;  // worker threads for building and tracing, >= 0; 0 = all hardware threads
  // Trace SceneObject::sphere exactly (Embree's round points); false traces its tessellation.
  bool exactSpheres = true;
  // The film's alpha (associated, as image/float_image.h expects). false: an opaque film,
  // camera rays that miss show the background (and sun discs), alpha 1 everywhere. true: a
  // transparent film, alpha = coverage, the fraction of a pixel's camera rays that hit
  // geometry, and the colour only what they hit (for compositing). Either way rays that
  // bounce off geometry see the background as light.
  bool transparentBackground = false;
  // Russian roulette may end a path from this bounce on (>= 1); earlier bounces always
  // continue, so short paths, which carry most of the light, are never cut.
  int russianRouletteStartBounce = 3;
  // Draw light samples from the scene's environment (importance sampling, combined with BSDF
  // sampling by MIS). false: only escaping BSDF rays find it (tests and comparisons).
  bool sampleEnvironment = true;
  // Embree's kernels: "" picks the best the CPU has; "sse4.2", "avx2" or "avx512" force one
  // (Embree's device config isa=...), for farms whose machines differ (see README). A CPU
  // that lacks the forced instruction set is an error when the Renderer is made.
  std::string isa;
  // When set, renderFrame checks it between tiles: once true, the frame is abandoned (the
  // remaining tiles are skipped) and renderFrame throws RenderCancelled. For SIGINT/SIGTERM.
  const std::atomic<bool>* cancel = nullptr;
  // When set, incremented after each tile a frame finishes (Renderer::tileCount() tiles a
  // frame), so that a caller can show progress within a long frame. Not reset between frames.
  std::atomic<std::uint64_t>* tilesDone = nullptr;
  // Extra passes of the camera rays' first hits, in Film::depth, normal and albedo.
  Aovs aovs;
};

// Thrown by Renderer::renderFrame when RenderOptions::cancel became true during the frame.
struct RenderCancelled : std::runtime_error {
  RenderCancelled() : std::runtime_error("the frame was abandoned (cancelled)") {}
};

// The --isa names Embree accepts, in the order they are documented.
inline constexpr const char* kEmbreeIsaNames[] = {"sse4.2", "avx2", "avx512"};

// What one frame may change of a Renderer's settings without building the scene again (a fast
// metering pass at another size, samples and bounce count); unset members keep the settings'.
struct FrameOverrides {
  std::optional<int> width;            // pixels, 1 ... 32768
  std::optional<int> height;           // pixels, 1 ... 32768
  std::optional<int> samplesPerPixel;  // >= 1
  std::optional<int> maxBounces;       // 0 ... 1024
};

// The settings a frame is rendered with: the scene's, with the options applied.
struct ResolvedSettings {
  int width = 0;
  int height = 0;
  int samplesPerPixel = 0;
  int maxBounces = 0;
  std::uint64_t seed = 0;
  SeedMode seedMode = SeedMode::Animated;
  int threads = 0;  // the actual worker count (options.threads, or the hardware's)
};

// Applies `options` to `settings` and checks the result. Throws flypath::Error, located at
// "render options", naming the offending value when one is out of range ("the number of
// samples per pixel is 0; it must be >= 1").
ResolvedSettings resolveSettings(const scene::RenderSettings& settings,
                                 const RenderOptions& options);

// `settings` with `overrides` applied, checked as resolveSettings() checks them.
ResolvedSettings applyOverrides(const ResolvedSettings& settings, const FrameOverrides& overrides);

}  // namespace flypath::render
