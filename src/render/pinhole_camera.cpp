#include "render/pinhole_camera.h"

#include <cmath>
#include <numbers>
#include <string>

#include <glm/geometric.hpp>

#include "core/error.h"
#include "spline/finite.h"

namespace flypath::render {

namespace {}  // namespace

PinholeCamera::PinholeCamera(const path::CameraFrame& frame, double fovYDegrees, int width,
                             int height)
    : position_(frame.position), width_(width), height_(height) {
  const SourceLoc where{"camera", 0, 0};
  if (!(fovYDegrees > 0.0 && fovYDegrees < 180.0))
    throw Error(where, "the vertical field of view is " + std::to_string(fovYDegrees) +
                           " degrees; it must lie strictly between 0 and 180");
  if (width < 1 || height < 1)
    throw Error(where, "the image is " + std::to_string(width) + "x" + std::to_string(height) +
                           " pixels; both sides must be >= 1");
  if (!spline::isFinite(frame.position) || !spline::isFinite(frame.gaze) ||
      !spline::isFinite(frame.up))
    throw Error(where, "frame " + std::to_string(frame.frame) +
                           " has a non-finite camera position, gaze or up vector");
  // Re-orthonormalize: the path gives unit, orthogonal vectors up to rounding, and the image
  // axes must be exactly perpendicular for project() to invert direction().
  gaze_ = glm::normalize(frame.gaze);
  right_ = glm::cross(gaze_, frame.up);
  const double rightLength = glm::length(right_);
  if (!(rightLength > 1e-9))
    throw Error(where, "frame " + std::to_string(frame.frame) +
                           " has an up vector parallel to the gaze; they must differ");
  right_ /= rightLength;
  up_ = glm::cross(right_, gaze_);
  tanHalfY_ = std::tan(0.5 * fovYDegrees * std::numbers::pi / 180.0);
  tanHalfX_ = tanHalfY_ * double(width) / double(height);
}

glm::dvec3 PinholeCamera::direction(double fx, double fy) const {
  const double sx = (2.0 * fx / width_ - 1.0) * tanHalfX_;
  const double sy = (1.0 - 2.0 * fy / height_) * tanHalfY_;
  return glm::normalize(gaze_ + sx * right_ + sy * up_);
}

std::optional<glm::dvec2> PinholeCamera::project(const glm::dvec3& world) const {
  const glm::dvec3 d = world - position_;
  const double depth = glm::dot(d, gaze_);
  if (!(depth > 0.0)) return std::nullopt;
  const double sx = glm::dot(d, right_) / depth;
  const double sy = glm::dot(d, up_) / depth;
  return glm::dvec2((sx / tanHalfX_ + 1.0) * 0.5 * width_, (1.0 - sy / tanHalfY_) * 0.5 * height_);
}

PinholeCamera::RayBasis PinholeCamera::rayBasis() const {
  RayBasis basis;
  basis.origin = glm::vec3(position_);
  basis.topLeft = glm::vec3(gaze_ - tanHalfX_ * right_ + tanHalfY_ * up_);
  basis.stepX = glm::vec3((2.0 * tanHalfX_ / width_) * right_);
  basis.stepY = glm::vec3((-2.0 * tanHalfY_ / height_) * up_);
  return basis;
}

}  // namespace flypath::render
