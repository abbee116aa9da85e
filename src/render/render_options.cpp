#include "render/render_options.h"

#include <string>

#include <tbb/info.h>

#include "core/error.h"

namespace flypath::render {

namespace {

void checkFrameSettings(const ResolvedSettings& resolved) {
  const SourceLoc where{"render options", 0, 0};
  const auto check = [&](bool ok, const std::string& what, int value, const char* allowed) {
    if (!ok) throw Error(where, what + " is " + std::to_string(value) + "; it must be " + allowed);
  };
  // 2^15 pixels a side keeps width * height * 4 floats and pixel indices well inside 32 bits.
  check(resolved.width >= 1 && resolved.width <= 32768, "the image width", resolved.width,
        "between 1 and 32768");
  check(resolved.height >= 1 && resolved.height <= 32768, "the image height", resolved.height,
        "between 1 and 32768");
  check(resolved.samplesPerPixel >= 1, "the number of samples per pixel", resolved.samplesPerPixel,
        ">= 1");
  check(resolved.maxBounces >= 0 && resolved.maxBounces <= 1024, "max bounces", resolved.maxBounces,
        "between 0 and 1024");
}

}  // namespace

ResolvedSettings applyOverrides(const ResolvedSettings& settings, const FrameOverrides& overrides) {
  ResolvedSettings resolved = settings;
  resolved.width = overrides.width.value_or(settings.width);
  resolved.height = overrides.height.value_or(settings.height);
  resolved.samplesPerPixel = overrides.samplesPerPixel.value_or(settings.samplesPerPixel);
  resolved.maxBounces = overrides.maxBounces.value_or(settings.maxBounces);
  checkFrameSettings(resolved);
  return resolved;
}

ResolvedSettings resolveSettings(const scene::RenderSettings& settings,
                                 const RenderOptions& options) {
  ResolvedSettings resolved;
  resolved.width = options.width.value_or(settings.width);
  resolved.height = options.height.value_or(settings.height);
  resolved.samplesPerPixel = options.samplesPerPixel.value_or(settings.samplesPerPixel);
  resolved.maxBounces = options.maxBounces.value_or(settings.maxBounces);
  resolved.seed = options.seed.value_or(settings.seed);
  resolved.seedMode = options.seedMode.value_or(settings.seedMode);
  resolved.threads = options.threads > 0 ? options.threads : tbb::info::default_concurrency();

  checkFrameSettings(resolved);
  const SourceLoc where{"render options", 0, 0};
  const auto check = [&](bool ok, const std::string& what, int value, const char* allowed) {
    if (!ok) throw Error(where, what + " is " + std::to_string(value) + "; it must be " + allowed);
  };
  check(options.threads >= 0, "the thread count", options.threads, ">= 0 (0: all cores)");
  check(options.russianRouletteStartBounce >= 1, "the first Russian roulette bounce",
        options.russianRouletteStartBounce, ">= 1");
  return resolved;
}

}  // namespace flypath::render
