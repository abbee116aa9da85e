#pragma once

// The camera's up vector along a path: parallel transport of the previous up (rotation-
// minimizing) combined with levelling against world up.

#include <limits>

#include <glm/vec3.hpp>

namespace flypath::path {

// `up` (unit, orthogonal to `fromGaze`) carried by the smallest rotation that takes the unit
// vector `fromGaze` to `toGaze`. When the gaze reverses exactly, the rotation is the half
// turn about `up`, which keeps up.
glm::dvec3 carryUp(const glm::dvec3& fromGaze, const glm::dvec3& up, const glm::dvec3& toGaze);

struct LevelledUp {
  glm::dvec3 up;         // unit, orthogonal to the gaze
  bool levelled = true;  // false where the up was not (yet) turned all the way onto the level up
};

// How fast levelling may roll the camera: a carried up that has drifted off level (after the
// gaze passed near vertical) is turned back at most this fast, never in one jump.
inline constexpr double kLevellingDegreesPerSecond = 90.0;

// `carried` (unit, orthogonal to `gaze`) turned about the gaze toward the level up: world up
// projected orthogonal to the gaze, with the sign that agrees with `carried` (so an inverted
// up stays inverted). The turn is the pull times the angle between the two, and at most
// `maxTurnRadians`; the pull is full while the gaze is at least 30 degrees from world up and
// fades smoothly to none at 10 degrees from vertical.
LevelledUp levelUp(const glm::dvec3& gaze, const glm::dvec3& carried, const glm::dvec3& worldUp,
                   double maxTurnRadians = std::numeric_limits<double>::infinity());

// A unit vector orthogonal to the unit `gaze`: world up projected orthogonal to it, or, when
// the gaze is parallel to world up, the world x axis (or y) projected instead.
glm::dvec3 initialUp(const glm::dvec3& gaze, const glm::dvec3& worldUp);

// `up` turned by `degrees` about `gaze` (right-hand rule: positive banks right).
glm::dvec3 applyRoll(const glm::dvec3& gaze, const glm::dvec3& up, double degrees);

}  // namespace flypath::path
