#pragma once

// How tone-mapped frames (PNG, JPEG, TIFF, contact sheets) are exposed: a fixed number of
// stops, or `auto`, one exposure for the whole sequence metered before the first frame.
//
// The metering pass is defined by the scene and the path alone: the frames
// sequence::evenlySpacedFrames(N, 12) of the whole path (N its frame count, not the --frames
// or --shard selection), rendered through the scene at 160 pixels wide (the scene's width if
// smaller) at the scene's aspect, 4 samples per pixel and the scene's max_bounces, with the
// scene's seed. image::ExposureMeter maps their pooled median luminance to middle grey (0.18
// before the tone curve). So every shard, every --frames subset, --size, --spp, --preview and
// the `preview` command get the same exposure for the same scene and path, on any number of
// threads, and no frame flickers.

#include <optional>
#include <string>

#include "path/frame_sampler.h"
#include "render/renderer.h"
#include "scene/scene.h"

namespace flypath::app {

// What the scene or --exposure asks for.
struct ExposureSetting {
  bool metered = false;  // auto
  double stops = 0.0;    // when not metered
};

// --exposure as typed: "auto" or a number of stops from -64 to 64; nothing when `text` is
// empty (not given). Throws Error located at "--exposure" for anything else.
std::optional<ExposureSetting> parseExposureOption(const std::optional<std::string>& text);

// The setting for a render: the option's when given, else the scene's render.exposure.
ExposureSetting exposureSetting(const scene::RenderSettings& scene,
                                const std::optional<ExposureSetting>& option);

// The metering pass and what it found.
struct MeteredExposure {
  // log2(0.18 / median), clamped to [-64, 64] and rounded to hundredths; 0 if all black.
  double stops = 0.0;
  double medianLuminance = 0.0;  // of the metered pixels; 0 if all black
  int frames = 0;                // how many frames were metered
  int width = 0;                 // their size, samples and bounces
  int height = 0;
  int samplesPerPixel = 0;
  int maxBounces = 0;
  double seconds = 0.0;  // wall-clock time of the pass
};

inline constexpr int kMeteredFrames = 12;
inline constexpr int kMeteringWidth = 160;
inline constexpr int kMeteringSamplesPerPixel = 4;

// Renders the metering pass described above through `renderer` (the scene already built, with
// per-frame overrides for size, samples and bounces) and meters it.
MeteredExposure meterExposure(render::Renderer& renderer, const path::SampledPath& sampled,
                              const scene::RenderSettings& scene);

// The exposure to apply, in stops: the setting's, or the metered one, which is printed on
// stderr unless `quiet` ("exposure: auto, +1.37 stops (median luminance 0.0697 of 12 frames
// metered at 160x90, 4 spp, 3 bounces, in 0.4s)").
double chooseExposure(const ExposureSetting& setting, render::Renderer& renderer,
                      const path::SampledPath& sampled, const scene::RenderSettings& scene,
                      bool quiet);

}  // namespace flypath::app
