#pragma once

// The pinhole camera of one frame: at the path's position p(t), looking along its gaze, with
// its up vector and a vertical field of view. Image x runs to the right and y down; the film
// point (fx, fy) lies in [0, width] x [0, height] and pixel (x, y) covers [x, x+1) x [y, y+1),
// so its centre is (x + 0.5, y + 0.5). Pixels are square.

#include <optional>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "path/camera_frame.h"

namespace flypath::render {

class PinholeCamera {
 public:
  // Throws flypath::Error unless 0 < fovYDegrees < 180, width, height >= 1 and the frame's
  // gaze, up and right are finite and not degenerate.
  PinholeCamera(const path::CameraFrame& frame, double fovYDegrees, int width, int height);

  // The unit direction of the ray through film point (fx, fy), in world space.
  glm::dvec3 direction(double fx, double fy) const;
  glm::dvec3 position() const { return position_; }
  // The camera's orthonormal axes (re-orthonormalized from the frame's).
  glm::dvec3 gaze() const { return gaze_; }
  glm::dvec3 right() const { return right_; }
  glm::dvec3 up() const { return up_; }

  // The film point where `world` appears, or nothing when it lies on or behind the camera
  // plane. Inverse of direction(): project(position() + d * direction(fx, fy)) = (fx, fy).
  std::optional<glm::dvec2> project(const glm::dvec3& world) const;

  // Single-precision ray generation for the tracer: direction(fx, fy) before normalization is
  // topLeft + fx * stepX + fy * stepY.
  struct RayBasis {
    glm::vec3 origin;
    glm::vec3 topLeft;
    glm::vec3 stepX;
    glm::vec3 stepY;
  };
  RayBasis rayBasis() const;

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  glm::dvec3 position_;
  glm::dvec3 gaze_, up_, right_;  // orthonormal
  double tanHalfY_, tanHalfX_;
  int width_, height_;
};

}  // namespace flypath::render
