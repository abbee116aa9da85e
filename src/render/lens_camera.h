#pragma once

// The camera a frame is rendered with: the pinhole camera (pinhole_camera.h) of each instant
// of the shutter, with a thin lens.
//
// Thin lens (PBRT 4th ed. 5.2.3): a camera ray through film point (fx, fy) leaves a uniform
// point on the lens disc of radius `aperture` (in the plane through the camera position
// spanned by right and up) toward the point where the pinhole ray through (fx, fy) meets the
// plane in focus, at depth `focus` along the gaze. Points on that plane are sharp; a point at
// depth d spreads over a disc of diameter 2 aperture |d - focus| / d on it, that is
// 2 aperture |d - focus| / d / (focus 2 tan(fovY / 2) / height) pixels. An aperture of 0 is
// the pinhole camera exactly, ray for ray.
//
// Motion blur: a frame holds the cameras of evenly spread instants of its shutter (exact
// cameras of the path at those times, path::PathCameras::shutterCameras); each camera ray
// takes the instant its hashed time falls in (Dimension::ShutterTime).

#include <vector>

#include <glm/vec3.hpp>

#include "path/camera_frame.h"
#include "render/pinhole_camera.h"

namespace flypath::render {

// One instant of a frame's camera, in single precision for the tracer.
struct LensCamera {
  PinholeCamera::RayBasis pinhole;  // the unnormalized direction's gaze component is 1
  glm::vec3 gaze{0.0f};             // unit
  // The lens disc's axes, aperture x right and aperture x up; zero for a pinhole.
  glm::vec3 lensRight{0.0f};
  glm::vec3 lensUp{0.0f};
  float focusDistance = 0.0f;
  bool pinholeOnly = true;  // aperture 0: no lens sample is drawn
};

// The lens camera of `frame` (its position, gaze, up, apertureRadius and focusDistance) with
// vertical field of view fovYDegrees at width x height pixels. Throws flypath::Error as
// PinholeCamera does, and for a negative or non-finite aperture or, with an open lens, a
// focus distance that is not > 0.
LensCamera makeLensCamera(const path::CameraFrame& frame, double fovYDegrees, int width,
                          int height);

}  // namespace flypath::render
