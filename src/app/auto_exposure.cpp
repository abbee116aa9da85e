#include "app/auto_exposure.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <fmt/format.h>

#include "app/command_support.h"
#include "core/error.h"
#include "image/exposure_meter.h"
#include "sequence/frame_list.h"

namespace flypath::app {

std::optional<ExposureSetting> parseExposureOption(const std::optional<std::string>& text) {
  if (!text) return std::nullopt;
  if (*text == "auto") return ExposureSetting{true, 0.0};
  char* end = nullptr;
  const double stops = std::strtod(text->c_str(), &end);
  if (text->empty() || end != text->c_str() + text->size() || !std::isfinite(stops) ||
      std::abs(stops) > image::kMaxExposureStops)
    throw Error(SourceLoc{"--exposure", 0, 0},
                fmt::format("'{}' is not an exposure; give auto (metered over the sequence) or a "
                            "number of stops from -64 to 64",
                            *text));
  return ExposureSetting{false, stops};
}

ExposureSetting exposureSetting(const scene::RenderSettings& scene,
                                const std::optional<ExposureSetting>& option) {
  if (option) return *option;
  return ExposureSetting{scene.autoExposure, scene.exposure};
}

MeteredExposure meterExposure(render::Renderer& renderer, const path::SampledPath& sampled,
                              const scene::RenderSettings& scene) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  MeteredExposure result;
  // The size follows the scene's, never the command line's, so that every render of the
  // sequence meters the same pixels.
  result.width = std::min(kMeteringWidth, scene.width);
  result.height =
      std::max(1, static_cast<int>(std::lround(double(result.width) * scene.height / scene.width)));
  result.samplesPerPixel = kMeteringSamplesPerPixel;
  result.maxBounces = scene.maxBounces;
  render::FrameOverrides overrides;
  overrides.width = result.width;
  overrides.height = result.height;
  overrides.samplesPerPixel = result.samplesPerPixel;
  overrides.maxBounces = result.maxBounces;

  image::ExposureMeter meter;
  render::Film film;
  const std::vector<int> frames =
      sequence::evenlySpacedFrames(sampled.summary.frameCount, kMeteredFrames);
  for (int frame : frames) {
    const path::CameraFrame& camera = sampled.frames[static_cast<size_t>(frame)];
    renderer.renderFrame(camera, camera.fovYDegrees, camera.frame, film, overrides);
    meter.addPixels(film.rgba.data(), static_cast<size_t>(film.width) * film.height);
  }
  result.frames = static_cast<int>(frames.size());
  result.medianLuminance = meter.medianLuminance();
  // Rounded to hundredths, as printed: giving the printed stops as a fixed exposure renders
  // the same frames, byte for byte.
  result.stops = std::round(meter.exposureStops() * 100.0) / 100.0;
  result.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return result;
}

double chooseExposure(const ExposureSetting& setting, render::Renderer& renderer,
                      const path::SampledPath& sampled, const scene::RenderSettings& scene,
                      bool quiet) {
  if (!setting.metered) return setting.stops;
  const MeteredExposure metered = meterExposure(renderer, sampled, scene);
  if (!quiet) {
    if (metered.medianLuminance > 0.0)
      std::fprintf(stderr,
                   "exposure: auto, %+.2f stops (median luminance %.4g of %d frames metered at "
                   "%dx%d, %d spp, %d bounces, in %s)\n",
                   metered.stops, metered.medianLuminance, metered.frames, metered.width,
                   metered.height, metered.samplesPerPixel, metered.maxBounces,
                   formatDuration(metered.seconds).c_str());
    else
      std::fprintf(stderr,
                   "exposure: auto, +0.00 stops (the %d metered frames are black: nothing to "
                   "meter)\n",
                   metered.frames);
  }
  return metered.stops;
}

}  // namespace flypath::app
