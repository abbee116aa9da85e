#pragma once

// The renderer's public face: build once from a scene, then render frames along a path.
//
//   render::Renderer renderer(scene, options);          // device, BVH, lights: once
//   for (const path::CameraFrame& frame : sampled.frames)
//     write(renderer.renderFrame(frame, fovYDegrees, frame.frame));
//
// Embree and TBB stay behind this header (callers need neither). A frame depends only on the
// scene, the options (not their thread count), the camera and the frame number: frames may
// be rendered in any order, by any number of threads or processes, and come out
// bit-identical, for the same build on the same kind of CPU (Embree picks its kernels by
// instruction set, and their rounding may differ between, say, AVX2 and AVX-512).
//
// One frame at a time per Renderer: renderFrame uses all of the Renderer's threads itself
// and is not to be called concurrently on one object.

#include <memory>
#include <vector>

#include "path/camera_frame.h"
#include "render/film.h"
#include "render/render_options.h"
#include "scene/scene.h"

namespace flypath::render {

// The instants a frame's shutter is resolved into for motion blur (render.shutter): each
// camera ray takes the exact camera of one of them, by its hashed time. 256 keeps the
// largest step between them below a pixel for a streak of up to 256 pixels.
inline constexpr int kShutterInstants = 256;

// Renderer's tag: free the scene's meshes once they are uploaded.
struct ReleaseMeshes {};

class Renderer {
 public:
  // Checks the options and the scene (materials, lights, meshes), creates the Embree device
  // and builds the scene. Throws flypath::Error naming what is wrong (located at the object
  // for bad geometry), and for any error Embree reports. The scene is copied where the
  // renderer needs it; `scene` may go away afterwards.
  explicit Renderer(const scene::Scene& scene, const RenderOptions& options = {});
  // The same, and frees each object's triangles (scene.objects[i].mesh) as soon as Embree's
  // buffers hold them, before the BVH is built: for a caller that needs the meshes no more,
  // so that a big mesh is not held twice while the BVH's memory grows.
  Renderer(scene::Scene& scene, const RenderOptions& options, ReleaseMeshes);
  ~Renderer();
  Renderer(Renderer&&) noexcept;
  Renderer& operator=(Renderer&&) noexcept;

  // Renders the frame seen by the camera at `camera` (a pinhole, or a thin lens when its
  // apertureRadius is above 0) with vertical field of view fovYDegrees (0 < fov < 180).
  // `frameNumber` (>= 0) seeds the noise when the seed mode is Animated. Throws flypath::Error for
  // a bad camera or field of view, or an Embree error.
  Film renderFrame(const path::CameraFrame& camera, double fovYDegrees, int frameNumber);
  // The same into an existing film, saving the allocation per frame: a film whose rgba holds
  // the frame's 4 x width x height values is rendered into as it is (every value is
  // overwritten; its AOV buffers are resized), any other is replaced by a new one.
  void renderFrame(const path::CameraFrame& camera, double fovYDegrees, int frameNumber,
                   Film& film);

  // The same with some settings changed for this frame only (FrameOverrides: size, samples,
  // bounces), e.g. a small metering pass through the scene already built. The result is the
  // frame a Renderer built with those settings would render.
  void renderFrame(const path::CameraFrame& camera, double fovYDegrees, int frameNumber, Film& film,
                   const FrameOverrides& overrides);

  // Renders the frame over its shutter: `shutter` holds the exact cameras of the path at
  // evenly spread instants of the shutter interval (path::PathCameras::shutterCameras), each
  // with its own field of view and lens (path::CameraFrame::apertureRadius, focusDistance);
  // every camera ray takes one of them by its hashed time (lens_camera.h). One camera is a
  // closed shutter: the same frame as renderFrame(camera, camera.fovYDegrees, ...). With
  // `overrides` as above.
  void renderFrame(const std::vector<path::CameraFrame>& shutter, int frameNumber, Film& film,
                   const FrameOverrides& overrides = {});

  const ResolvedSettings& settings() const;
  // The tiles of a frame at the settings' size (what RenderOptions::tilesDone counts).
  int tileCount() const;
  // Scene build figures, and the last frame's and all frames' costs.
  RenderStats stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace flypath::render
