#include "app/render_plan.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>

#include <fmt/format.h>

#include "app/command_support.h"
#include "render/renderer.h"
#include "scene/scene_builder.h"
#include "sequence/shard.h"

namespace flypath::app {

namespace {

// "0, 8, 16, ..., 232" (the first three and the last).
std::string frameSummary(const std::vector<int>& frames) {
  if (frames.empty()) return "none";
  std::string text;
  for (size_t k = 0; k < frames.size() && k < 3; ++k)
    text += (k ? ", " : "") + std::to_string(frames[k]);
  if (frames.size() > 4) text += ", ...";
  if (frames.size() > 3) text += ", " + std::to_string(frames.back());
  return text;
}

}  // namespace

void printRenderPlan(const scene::SceneDescription& description,
                     const render::RenderOptions& options, const path::SampledPath& sampled,
                     const std::vector<int>& frames, int shardCount, bool quiet) {
  using Clock = std::chrono::steady_clock;
  const render::ResolvedSettings full = render::resolveSettings(description.render, options);

  // The probe: a quarter of each side (a sixteenth of the pixels), everything else as asked.
  render::RenderOptions probeOptions = options;
  probeOptions.width = std::max(1, full.width / 4);
  probeOptions.height = std::max(1, full.height / 4);
  std::vector<int> probeFrames;
  if (!frames.empty()) {
    for (size_t k : {size_t(0), frames.size() / 2, frames.size() - 1})
      if (std::find(probeFrames.begin(), probeFrames.end(), frames[k]) == probeFrames.end())
        probeFrames.push_back(frames[k]);
  }
  if (!quiet) std::fprintf(stderr, "plan: building the scene for a probe render\n");
  const scene::Scene scene = scene::buildScene(description);
  render::Renderer renderer(scene, probeOptions);
  const auto probeStart = Clock::now();
  for (int frame : probeFrames) {
    const path::CameraFrame& camera = sampled.frames[static_cast<size_t>(frame)];
    renderer.renderFrame(camera, camera.fovYDegrees, camera.frame);
  }
  const double probeSeconds =
      probeFrames.empty()
          ? 0.0
          : std::chrono::duration<double>(Clock::now() - probeStart).count() / probeFrames.size();
  const render::ResolvedSettings& probe = renderer.settings();
  const double pixelRatio = double(full.width) * full.height / (double(probe.width) * probe.height);
  const double secondsPerFrame = probeSeconds * pixelRatio;

  std::printf(
      "plan: %zu frames at %dx%d, %d spp, %d bounces, in %d shards (interleaved: frame "
      "i of the list goes to shard i mod %d + 1)\n",
      frames.size(), full.width, full.height, full.samplesPerPixel, full.maxBounces, shardCount,
      shardCount);
  std::printf(
      "probe: %zu frames at %dx%d on %d threads, %.3f s each; estimated %s per frame "
      "at %dx%d on such a machine\n",
      probeFrames.size(), probe.width, probe.height, probe.threads, probeSeconds,
      formatDuration(secondsPerFrame).c_str(), full.width, full.height);
  for (int index = 1; index <= shardCount; ++index) {
    const std::vector<int> part = sequence::selectShard(frames, sequence::Shard{index, shardCount});
    std::printf("shard %d/%d: %zu frames (%s), about %s\n", index, shardCount, part.size(),
                frameSummary(part).c_str(), formatDuration(secondsPerFrame * part.size()).c_str());
  }
}

}  // namespace flypath::app
