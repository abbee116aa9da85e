#pragma once

// The camera conventions of the export formats, as functions of flypath's camera (camera
// space x right, y up, looking down -z; see path/camera_frame.h): the axis change of glTF's
// y-up world, unit quaternions, Nuke's ZXY Euler angles, COLMAP's OpenCV world-to-camera
// transform, and focal lengths in pixels.

#include <array>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace flypath::exporting {

// The proper rotation from the path's world to glTF's y-up world: it takes the coordinate axis
// closest to `worldUp` (with its sign) to +y. For z up that is (x, y, z) -> (x, z, -y), the
// inverse of the (x, y, z) -> (x, -z, y) of Blender's glTF importer; for y up, the identity.
glm::dmat3 gltfFromWorld(const glm::dvec3& worldUp);

// The unit quaternion of a rotation matrix (Shepperd's method: the largest of the four
// candidate components first, so no cancellation), with w >= 0.
glm::dquat quaternionFromRotation(const glm::dmat3& rotation);

// The rotation of a quaternion (normalized first).
glm::dmat3 rotationFromQuaternion(const glm::dquat& q);

// Nuke's Euler angles in degrees, rotation order ZXY (Nuke's default for cameras and axes):
// the rotation is R = Ry(ry) Rx(rx) Rz(rz) acting on column vectors, so z is applied first.
// rx in [-90, 90] (from the well-conditioned atan2 of -R[1][2] over the row's other two), rz
// from R[1][0], R[1][1], and ry from R times the inverse of Rx Rz, so the three compose back to
// R to rounding even near the gimbal pole (where rz = 0).
std::array<double, 3> nukeEulerZxyDegrees(const glm::dmat3& rotation);

// Ry(ry) Rx(rx) Rz(rz) from degrees: the inverse of nukeEulerZxyDegrees.
glm::dmat3 rotationFromNukeEulerZxyDegrees(const std::array<double, 3>& degrees);

// The world-to-camera transform in OpenCV axes (x right, y down, z forward), as COLMAP stores
// it: diag(1, -1, -1) times the inverse of worldFromCamera.
glm::dmat4 openCvCameraFromWorld(const glm::dmat4& worldFromCamera);

// The focal length in pixels of a vertical field of view over `heightPixels`:
// (height / 2) / tan(fovY / 2).
double focalLengthPixels(double fovYDegrees, int heightPixels);

// The horizontal field of view in radians for a vertical one and an aspect width / height:
// 2 atan(aspect tan(fovY / 2)).
double horizontalFovRadians(double fovYDegrees, double aspect);

double radians(double degrees);
double degrees(double radians);

}  // namespace flypath::exporting
