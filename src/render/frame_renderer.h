#pragma once

// One frame over the worker threads: the image is cut into kTileSize x kTileSize tiles, which
// tbb::parallel_for hands to the threads of a task arena of the requested size; every thread
// keeps one PathTracer. Tiles write disjoint pixels, so no locks or atomics touch the film.

#include <atomic>
#include <cstdint>
#include <memory>

#include <tbb/enumerable_thread_specific.h>
#include <tbb/task_arena.h>

#include "render/film.h"
#include "render/path_tracer.h"

namespace flypath::render {

class FrameRenderer {
 public:
  FrameRenderer(const SceneContext& scene, tbb::task_arena& arena);

  // Renders every tile of `film` (already sized frame.width x frame.height) and returns what
  // it cost, summed over the tiles.
  // When `cancel` becomes true, the tiles not yet started are skipped (the film is then
  // incomplete; the caller abandons it). `tilesDone`, when set, counts the finished tiles.
  TileStats render(const FrameContext& frame, Film& film, const std::atomic<bool>* cancel = nullptr,
                   std::atomic<std::uint64_t>* tilesDone = nullptr);

  // The tiles of a width x height frame.
  static int tileCount(int width, int height);

 private:
  struct Worker {
    explicit Worker(const SceneContext& scene) : tracer(scene) {}
    PathTracer tracer;
    TileStats stats;
  };

  const SceneContext& scene_;
  tbb::task_arena& arena_;
  tbb::enumerable_thread_specific<Worker> workers_;
};

}  // namespace flypath::render
