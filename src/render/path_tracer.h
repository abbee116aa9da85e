#pragma once

// The path tracer: renders one image tile, every sample of every pixel, as a wavefront. All
// paths of a tile advance one bounce at a time, so that each kind of ray is traced in full
// 16-wide Embree packets: camera rays as coherent 4x4-pixel packets, then per bounce the
// shadow rays of next-event estimation (coherent at the camera-ray hits, incoherent later)
// and the BSDF-sampled rays (incoherent), compacted into packets. (Measured on the probe's
// scene: incoherent packets beat single rays and rtcIntersect1M streams for bounce rays by
// 2-8 %; for camera rays 4x4 packets and 256-ray coherent streams were even.)
//
// Estimator: unidirectional path tracing with next-event estimation at every vertex (each
// sun and point light, one emitting primitive chosen by power, and one direction toward the
// environment) and multiple importance sampling, power heuristic, between light and BSDF
// sampling for sun discs, emitters and the environment
// (PBRT 4th ed., 13.4). max_bounces B: vertices 0 ... B do next-event estimation, and BSDF
// rays leave vertices 0 ... B-1 (B = 0: camera rays and their shadow rays only); the last
// vertex weights its light samples 1, since no BSDF ray leaves it. Russian roulette from
// options.russianRouletteStartBounce on, with survival probability min(1, max throughput).
//
// Determinism: a sample's random numbers depend only on (seed, frame, pixel, sample,
// dimension) (sampler.h); the paths of a tile are processed, and their contributions summed,
// in an order fixed by the tile alone; each pixel sums its samples in sample order. Tiles
// write disjoint pixels, so a frame is bit-identical whatever the threads do.

#include <chrono>
#include <cstdint>
#include <memory>
#include <vector>

#include <embree3/rtcore.h>
#include <glm/vec3.hpp>

#include "image/texture_cache.h"
#include "render/embree_scene.h"
#include "render/environment_light.h"
#include "render/film.h"
#include "render/lens_camera.h"
#include "render/light_sampling.h"
#include "render/material_bsdf.h"
#include "render/render_options.h"
#include "render/sampler.h"

namespace flypath::render {

// Side of the square tiles the frame is cut into, and so the most paths in flight per tile.
inline constexpr int kTileSize = 16;

// What stays the same for every frame of a Renderer.
struct SceneContext {
  RTCScene scene = nullptr;
  const EmbreeScene* geometry = nullptr;
  const std::vector<ShadingMaterial>* materials = nullptr;
  const LightSampler* lights = nullptr;
  // When present, the environment replaces the background.
  const EnvironmentLight* environment = nullptr;
  // The textures materials name (ShadingMaterial's maps), or null when none does.
  const image::TextureCache* textures = nullptr;
  glm::vec3 background{0.0f};
};

// What one frame adds.
struct FrameContext {
  // The camera at each instant of the shutter (one when it is closed); a camera ray takes the
  // instant its hashed time falls in (lens_camera.h).
  const LensCamera* cameras = nullptr;
  int cameraCount = 0;
  int width = 0;
  int height = 0;
  int samplesPerPixel = 1;
  int maxBounces = 0;
  int russianRouletteStartBounce = 3;
  bool transparentBackground = false;  // see RenderOptions
  std::uint64_t frameKey = 0;  // SampleStream::frameKey(seed, frame or 0 for a fixed pattern)
  // The angle one pixel spans at the image centre (radians), 2 tan(fovY / 2) / height: the
  // spread of the ray cone that sets texture footprints.
  float pixelSpread = 0.0f;
  Aovs aovs;  // the first-hit passes to record (film.h)
};

// What rendering tiles cost; summed over the tiles of a frame.
struct TileStats {
  RayCounts rays;
  PhaseSeconds seconds;
};

// One per worker thread: it keeps its buffers from tile to tile.
class PathTracer {
 public:
  explicit PathTracer(const SceneContext& scene);

  // Renders the pixels [x0, x1) x [y0, y1) of `film` (at most kTileSize on a side) and adds
  // its costs to `stats`.
  void renderTile(const FrameContext& frame, int x0, int y0, int x1, int y1, Film& film,
                  TileStats& stats);

 private:
  struct Path {
    SampleStream random;
    glm::vec3 origin{0.0f};
    glm::vec3 direction{0.0f};  // unit
    glm::vec3 throughput{1.0f};
    glm::vec3 radiance{0.0f};
    float bsdfPdf = 0.0f;    // density of the sample that chose `direction`; 0 for camera rays
    float travelled = 0.0f;  // distance from the camera to `origin` along the path
    // The hit of the last traced ray.
    unsigned geomID = RTC_INVALID_GEOMETRY_ID;
    unsigned primID = 0;
    float t = 0.0f;  // hit distance along the unit direction
    float u = 0.0f, v = 0.0f;
    glm::vec3 ng{0.0f};  // Embree's unnormalized geometric normal
    bool cameraHit = false;
    bool inside = false;  // the pixel lies in the image
    // The camera ray's gaze (its shutter instant's) and the AOVs of its first hit.
    glm::vec3 cameraGaze{0.0f};
    bool aovHit = false;
    float aovDepth = 0.0f;
    glm::vec3 aovNormal{0.0f};
    glm::vec3 aovAlbedo{0.0f};
  };

  struct ShadowRay {
    glm::vec3 origin;
    glm::vec3 direction;
    float tfar;
    glm::vec3 contribution;  // added to the path's radiance when the ray is unoccluded
    int path;
  };

  void traceCameraRays(const FrameContext& frame, int sample, int x0, int y0, int x1, int y1);
  void shadeVertices(const FrameContext& frame, int bounce);
  // The environment's light sample of every active path that hit a surface, before shading
  // (its numbers depend only on the path's sample and the bounce).
  void sampleEnvironment(int bounce);
  // Every active path's triangle hit recomputed by render/triangle_hit.h, before shading.
  void recomputeTriangleHits();
  void traceShadowRays(bool coherent);
  void traceBounceRays();
  // What a ray leaving in the unit `direction` sees when it escapes: the environment, MIS-
  // weighted against its light sample (bsdfPdf: the density of the BSDF sample; 0 for camera
  // rays), or the constant background.
  glm::vec3 escapedRadiance(const glm::vec3& direction, float bsdfPdf) const;
  const SceneContext& scene_;
  // This worker's texture lookups' context (scene.textures), or null.
  std::unique_ptr<image::TextureCache::ThreadContext> textureThread_;
  std::vector<Path> paths_;      // one per pixel of the tile, row by row
  std::vector<int> active_;      // paths whose ray has been traced and is to be shaded
  std::vector<int> continuing_;  // paths that go on to the next bounce
  std::vector<ShadowRay> shadowRays_;
  // Per entry of active_: the environment's light sample, and whether there is one.
  std::vector<LightSample> environmentSamples_;
  std::vector<char> environmentSampled_;
  std::vector<glm::vec3> sumRadiance_;  // per pixel of the tile, over its samples
  std::vector<float> sumCoverage_;
  // AOVs per pixel of the tile: the nearest depth, and sums in double (exact for equal
  // values, so a flat surface's normal and colour come out exactly).
  std::vector<float> minDepth_;
  std::vector<glm::dvec3> sumNormal_;
  std::vector<glm::dvec3> sumAlbedo_;
  RayCounts rays_;
};

}  // namespace flypath::render
