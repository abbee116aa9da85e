#pragma once

// `flypath render ... --plan N`: how N shards would split the frames, and how long each would
// take, estimated from a short probe render. Nothing is written.

#include <vector>

#include "path/frame_sampler.h"
#include "render/render_options.h"
#include "scene/scene_description.h"

namespace flypath::app {

// Builds the scene, renders up to 3 frames of `frames` (the first, the middle and the last)
// at a quarter of the width and height with the full spp and bounces, and prints on stdout
// the seconds per frame scaled to the full pixel count, then one line per shard: its frame
// count, its first frames and its estimated time (frames x seconds per frame; shards are
// interleaved, so each sees every stretch of the path). Progress goes to stderr unless quiet.
void printRenderPlan(const scene::SceneDescription& description,
                     const render::RenderOptions& options, const path::SampledPath& sampled,
                     const std::vector<int>& frames, int shardCount, bool quiet);

}  // namespace flypath::app
