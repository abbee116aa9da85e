#pragma once

// The cameras the export tests write: a camera from its position, gaze and up, and sets of
// random orthonormal cameras (fixed seeds) after the hard cases a test names, with a constant
// or an animated fov and, with it, a keyed thin lens (closed at every third frame, where the
// focus is behind the camera as path::setLens may leave it).

#include <random>
#include <vector>

#include <glm/geometric.hpp>

#include "export/camera_export.h"

namespace flypath::testing {

inline path::CameraFrame cameraLookingAlong(int frame, glm::dvec3 position, glm::dvec3 gaze,
                                            glm::dvec3 up, double fov) {
  path::CameraFrame c;
  c.frame = frame;
  c.timeSeconds = frame / 24.0;
  c.position = position;
  c.gaze = glm::normalize(gaze);
  c.right = glm::normalize(glm::cross(c.gaze, up));
  c.up = glm::cross(c.right, c.gaze);
  c.fovYDegrees = fov;
  return c;
}

struct RandomCameraSet {
  std::vector<path::CameraFrame> fixed;  // first, as they are
  int endFrame = 40;                     // random cameras follow up to this frame (excluded)
  unsigned seed = 12;
  double extent = 100.0;  // positions in [-extent, extent]^3
  // Animated: the fov in [30, 70] degrees (else 50) and the lens keyed: radius in
  // [0.01, 0.5] and focus in [0.5, 40.5], closed (radius 0, focus -1.5) at every third frame.
  bool animated = false;
};

// 640x360 at 24 fps from "test.yaml": the fixed cameras, then random ones at the next frames.
inline exporting::CameraExport randomCameras(const RandomCameraSet& set) {
  exporting::CameraExport cameras;
  cameras.fps = 24.0;
  cameras.width = 640;
  cameras.height = 360;
  cameras.sourceName = "test.yaml";
  cameras.frames = set.fixed;
  std::mt19937_64 random(set.seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int first = cameras.frames.empty() ? 0 : cameras.frames.back().frame + 1;
  for (int f = first; f < set.endFrame; ++f) {
    // One draw a statement: the order of the draws is fixed.
    glm::dvec3 gaze, up, position;
    for (int k = 0; k < 3; ++k) gaze[k] = u(random);
    for (int k = 0; k < 3; ++k) up[k] = u(random);
    for (int k = 0; k < 3; ++k) position[k] = set.extent * u(random);
    path::CameraFrame c = cameraLookingAlong(f, position, gaze, up, 50.0);
    if (set.animated) {
      c.fovYDegrees = 30.0 + 20.0 * (u(random) + 1.0);
      const double aperture = 0.01 + 0.245 * (u(random) + 1.0);
      const double focus = 0.5 + 20.0 * (u(random) + 1.0);
      const bool closed = f % 3 == 0;
      c.apertureRadius = closed ? 0.0 : aperture;
      c.focusDistance = closed ? -1.5 : focus;
    }
    cameras.frames.push_back(c);
  }
  return cameras;
}

}  // namespace flypath::testing
