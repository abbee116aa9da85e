#pragma once

// The image a frame renders into, and what rendering it cost.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace flypath::render {

// A float RGBA image, row by row from the top, x to the right, alpha associated (the layout
// and convention of image::FloatImage). RGB is linear radiance, the mean over the pixel's
// samples. An opaque film (the default) includes the background where camera rays miss and
// has alpha 1; a transparent one (RenderOptions::transparentBackground) leaves misses black
// and has alpha = coverage, the fraction of the pixel's camera rays that hit geometry. Pixel
// (x, y) covers [x, x+1) x [y, y+1) in film coordinates.
struct Film {
  int width = 0;
  int height = 0;
  std::vector<float> rgba;  // 4 * width * height floats

  // AOVs (RenderOptions::aovs), empty unless asked for; row by row like rgba, one value per
  // pixel for depth and three (x y z, r g b) for normal and albedo. depth: the camera-space
  // depth along the gaze of the nearest first hit among the pixel's camera rays (+inf where
  // none hits; the nearest rather than a mean, which would invent depths between objects at
  // their edges); normal: the world-space shading normal of the first hits, facing the
  // camera, averaged over the hits and normalized (0 where none hits); albedo: the first
  // hit's base colour (textured), the mean over all the pixel's camera rays (misses count as
  // black, like associated alpha).
  std::vector<float> depth;
  std::vector<float> normal;
  std::vector<float> albedo;

  Film() = default;
  Film(int width, int height)
      : width(width), height(height), rgba(4 * std::size_t(width) * std::size_t(height), 0.0f) {}

  float* pixel(int x, int y) { return &rgba[4 * (std::size_t(y) * std::size_t(width) + x)]; }
  const float* pixel(int x, int y) const {
    return &rgba[4 * (std::size_t(y) * std::size_t(width) + x)];
  }
};

// Ray counts of one frame. Integers, so that they add up the same in any order.
struct RayCounts {
  std::uint64_t primary = 0;         // camera rays
  std::uint64_t shadow = 0;          // next-event shadow rays
  std::uint64_t bounce = 0;          // indirect (BSDF-sampled) rays
  std::uint64_t droppedSamples = 0;  // non-finite path radiance, left out of the mean

  RayCounts& operator+=(const RayCounts& other) {
    primary += other.primary;
    shadow += other.shadow;
    bounce += other.bounce;
    droppedSamples += other.droppedSamples;
    return *this;
  }
  std::uint64_t total() const { return primary + shadow + bounce; }
};

// Where a frame's time went, summed over the worker threads (thread-seconds), so that
// phase / threads approximates the phase's share of the frame's wall-clock time.
struct PhaseSeconds {
  double primary = 0.0;  // camera ray generation and tracing (coherent packets)
  double shading = 0.0;  // hit points, materials, light and BSDF sampling, film
  double shadow = 0.0;   // tracing shadow rays (occlusion packets)
  double bounce = 0.0;   // tracing BSDF-sampled rays (incoherent packets)

  PhaseSeconds& operator+=(const PhaseSeconds& other) {
    primary += other.primary;
    shading += other.shading;
    shadow += other.shadow;
    bounce += other.bounce;
    return *this;
  }
};

// What the renderer measured. Times are wall-clock seconds unless they say otherwise.
struct RenderStats {
  double sceneBuildSeconds = 0.0;  // geometry upload and BVH build (once per Renderer)
  std::size_t triangles = 0;       // triangles in the Embree scene
  std::size_t spheres = 0;         // exact spheres in the Embree scene
  std::size_t emissivePrimitives = 0;
  std::size_t embreeBytes = 0;      // memory Embree holds now (its memory monitor)
  std::size_t embreePeakBytes = 0;  // the most it has held
  int threads = 0;
  // Textures (OpenImageIO's TextureSystem): files open, tile requests and the tiles read or
  // MIP-mapped to answer them (the misses), the tile cache's memory now.
  int textures = 0;
  std::uint64_t textureTileRequests = 0;
  std::uint64_t textureTilesCreated = 0;
  std::size_t textureCacheBytes = 0;

  // The last frame.
  double frameSeconds = 0.0;
  PhaseSeconds threadSeconds;
  RayCounts rays;

  // Over all frames of this Renderer.
  int frames = 0;
  double totalFrameSeconds = 0.0;
  RayCounts totalRays;
};

}  // namespace flypath::render
