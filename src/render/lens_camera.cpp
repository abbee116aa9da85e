#include "render/lens_camera.h"

#include <cmath>
#include <string>

#include "core/error.h"

namespace flypath::render {

LensCamera makeLensCamera(const path::CameraFrame& frame, double fovYDegrees, int width,
                          int height) {
  const PinholeCamera pinhole(frame, fovYDegrees, width, height);
  const SourceLoc where{"camera", 0, 0};
  if (!(frame.apertureRadius >= 0.0 && std::isfinite(frame.apertureRadius)))
    throw Error(where, "frame " + std::to_string(frame.frame) + " has the aperture " +
                           std::to_string(frame.apertureRadius) +
                           "; the lens radius must be finite and >= 0");
  LensCamera camera;
  camera.pinhole = pinhole.rayBasis();
  camera.gaze = glm::vec3(pinhole.gaze());
  if (frame.apertureRadius > 0.0) {
    if (!(frame.focusDistance > 0.0 && std::isfinite(frame.focusDistance)))
      throw Error(where, "frame " + std::to_string(frame.frame) + " has the focus distance " +
                             std::to_string(frame.focusDistance) +
                             " with an open lens; it must be > 0");
    camera.lensRight = glm::vec3(frame.apertureRadius * pinhole.right());
    camera.lensUp = glm::vec3(frame.apertureRadius * pinhole.up());
    camera.focusDistance = float(frame.focusDistance);
    camera.pinholeOnly = false;
  }
  return camera;
}

}  // namespace flypath::render
