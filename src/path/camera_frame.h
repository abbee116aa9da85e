#pragma once

#include <optional>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace flypath::path {

// The camera at one frame of a path.
struct CameraFrame {
  int frame = 0;             // 0-based frame number
  double timeSeconds = 0.0;  // frame / fps
  double t = 0.0;            // curve parameter
  double s = 0.0;            // arc length from the start of the curve
  glm::dvec3 position{0.0};
  glm::dvec3 gaze{1.0, 0.0, 0.0};    // unit, where the camera looks
  glm::dvec3 up{0.0, 0.0, 1.0};      // unit, orthogonal to gaze
  glm::dvec3 right{0.0, -1.0, 0.0};  // gaze x up
  double speed = 0.0;                // |dp/dtime|, scene units per second
  double fovYDegrees = 50.0;         // vertical field of view at this frame, edge to edge
  double rollDegrees = 0.0;          // the roll applied to `up`, about the gaze (banks right)
  // The thin lens at this time: its radius in scene units (0: a pinhole) and the distance of
  // the plane in focus along the gaze (> 0 whenever the radius is; 0 when nothing says where
  // a pinhole camera would focus).
  double apertureRadius = 0.0;
  double focusDistance = 0.0;
  // The look-at point at this frame: the fixed camera.look.at, or the moving target's position.
  std::optional<glm::dvec3> target;
  // The camera reached its moving target here (zero distance): the gaze is the velocity's.
  bool targetReached = false;
  // The velocity vanished here and the gaze is its limit direction (see frame_sampler.h).
  bool velocityFallback = false;
  // The up vector is not level: the gaze was near the world up axis, so the up was carried
  // over from the previous frame (rotation-minimizing), or it is still rolling back to level
  // after such a stretch.
  bool nearVertical = false;
};

// The camera-to-world transform: camera space is right-handed with x to the right, y up and
// the camera looking down -z (the OpenGL convention; OpenEXR's worldtocamera looks down +z and is
// written with z flipped, see image/image_writer.h); the origin is the camera.
glm::dmat4 worldFromCamera(const CameraFrame& frame);

}  // namespace flypath::path
