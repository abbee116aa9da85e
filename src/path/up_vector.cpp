#include "path/up_vector.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

namespace flypath::path {

namespace {

double smoothstep(double edge0, double edge1, double x) {
  const double y = std::clamp((x - edge0) / (edge1 - edge0), 0.0, 1.0);
  return y * y * (3.0 - 2.0 * y);
}

glm::dvec3 orthonormalTo(const glm::dvec3& gaze, const glm::dvec3& v) {
  return glm::normalize(v - glm::dot(v, gaze) * gaze);
}

double degreesToRadians(double degrees) { return degrees * std::numbers::pi / 180.0; }

}  // namespace

glm::dvec3 carryUp(const glm::dvec3& fromGaze, const glm::dvec3& up, const glm::dvec3& toGaze) {
  const glm::dvec3 axis = glm::cross(fromGaze, toGaze);
  const double sinAngle = glm::length(axis);
  const double cosAngle = glm::dot(fromGaze, toGaze);
  glm::dvec3 carried = up;
  if (sinAngle > 1e-15) {
    // Rodrigues' rotation of `up` about axis / sinAngle by the angle between the gazes.
    const glm::dvec3 k = axis / sinAngle;
    carried = up * cosAngle + glm::cross(k, up) * sinAngle + k * glm::dot(k, up) * (1.0 - cosAngle);
  }
  // Remove rounding drift; for an exact reversal (sinAngle 0, cosAngle -1) this keeps up.
  return orthonormalTo(toGaze, carried);
}

LevelledUp levelUp(const glm::dvec3& gaze, const glm::dvec3& carried, const glm::dvec3& worldUp,
                   double maxTurnRadians) {
  const glm::dvec3 projected = worldUp - glm::dot(worldUp, gaze) * gaze;
  const double sinFromVertical = glm::length(projected);
  if (sinFromVertical < 1e-12) return {carried, false};
  glm::dvec3 level = projected / sinFromVertical;
  if (glm::dot(level, carried) < 0) level = -level;
  const double pull =
      smoothstep(std::sin(degreesToRadians(10)), std::sin(degreesToRadians(30)), sinFromVertical);
  // The signed angle from `carried` to `level` about the gaze: both are orthogonal to it and at
  // most 90 degrees apart. Turning by a bounded angle, rather than blending toward level with
  // a per-frame gain, is what keeps a drifted up from snapping back in one frame.
  const double angle =
      std::atan2(glm::dot(glm::cross(carried, level), gaze), glm::dot(carried, level));
  if (pull >= 1.0 && std::abs(angle) <= maxTurnRadians) return {level, true};
  const double turn = std::clamp(pull * angle, -maxTurnRadians, maxTurnRadians);
  return {
      orthonormalTo(gaze, carried * std::cos(turn) + glm::cross(gaze, carried) * std::sin(turn)),
      false};
}

glm::dvec3 initialUp(const glm::dvec3& gaze, const glm::dvec3& worldUp) {
  const glm::dvec3 projected = worldUp - glm::dot(worldUp, gaze) * gaze;
  if (glm::length(projected) > 1e-9) return glm::normalize(projected);
  const glm::dvec3 xAxis(1.0, 0.0, 0.0);
  const glm::dvec3 yAxis(0.0, 1.0, 0.0);
  return orthonormalTo(gaze, std::abs(gaze.x) < 0.9 ? xAxis : yAxis);
}

glm::dvec3 applyRoll(const glm::dvec3& gaze, const glm::dvec3& up, double degrees) {
  if (degrees == 0.0) return up;
  const double angle = degreesToRadians(degrees);
  // Rotation about the gaze: up turns toward right = gaze x up for positive angles, as seen
  // by the camera that is a bank to the right.
  const glm::dvec3 right = glm::cross(gaze, up);
  return orthonormalTo(gaze, up * std::cos(angle) + right * std::sin(angle));
}

}  // namespace flypath::path
