#include "render/frame_renderer.h"

#include <xmmintrin.h>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace flypath::render {

namespace {

// Flush-to-zero and denormals-are-zero while a tile renders, as Embree recommends for speed
// (denormal arithmetic is slow on x86), restored afterwards for whatever else the thread runs.
// The same mode for every tile keeps the arithmetic, and so the frame, reproducible.
class FlushDenormals {
 public:
  FlushDenormals() : saved_(_mm_getcsr()) { _mm_setcsr(saved_ | 0x8040u); }
  ~FlushDenormals() { _mm_setcsr(saved_); }
  FlushDenormals(const FlushDenormals&) = delete;
  FlushDenormals& operator=(const FlushDenormals&) = delete;

 private:
  unsigned saved_;
};

}  // namespace

FrameRenderer::FrameRenderer(const SceneContext& scene, tbb::task_arena& arena)
    : scene_(scene), arena_(arena), workers_([this] { return Worker(scene_); }) {}

int FrameRenderer::tileCount(int width, int height) {
  return ((width + kTileSize - 1) / kTileSize) * ((height + kTileSize - 1) / kTileSize);
}

TileStats FrameRenderer::render(const FrameContext& frame, Film& film,
                                const std::atomic<bool>* cancel,
                                std::atomic<std::uint64_t>* tilesDone) {
  const int tilesX = (frame.width + kTileSize - 1) / kTileSize;
  const int tilesY = (frame.height + kTileSize - 1) / kTileSize;
  for (Worker& worker : workers_) worker.stats = TileStats{};

  arena_.execute([&] {
    tbb::parallel_for(
        tbb::blocked_range<int>(0, tilesX * tilesY, 1), [&](const tbb::blocked_range<int>& range) {
          const FlushDenormals flush;
          Worker& worker = workers_.local();
          for (int tile = range.begin(); tile < range.end(); ++tile) {
            if (cancel && cancel->load(std::memory_order_relaxed)) return;
            const int x0 = (tile % tilesX) * kTileSize;
            const int y0 = (tile / tilesX) * kTileSize;
            worker.tracer.renderTile(frame, x0, y0, std::min(x0 + kTileSize, frame.width),
                                     std::min(y0 + kTileSize, frame.height), film, worker.stats);
            if (tilesDone) tilesDone->fetch_add(1, std::memory_order_relaxed);
          }
        });
  });

  TileStats total;
  for (const Worker& worker : workers_) {
    total.rays += worker.stats.rays;
    total.seconds += worker.stats.seconds;
  }
  return total;
}

}  // namespace flypath::render
