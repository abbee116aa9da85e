// The conventions against values worked out by hand (the README's worked example) and
// round trips.

#include "export/camera_conventions.h"

#include <random>

#include <gtest/gtest.h>

namespace {

using namespace flypath::exporting;

void expectMatrixNear(const glm::dmat3& a, const glm::dmat3& b, double tolerance) {
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r)
      EXPECT_NEAR(a[c][r], b[c][r], tolerance) << "row " << r << " col " << c;
}

// A camera looking along +x, z up: right (0,-1,0), up (0,0,1), back (-1,0,0).
const glm::dmat3 kAlongX(glm::dvec3(0, -1, 0), glm::dvec3(0, 0, 1), glm::dvec3(-1, 0, 0));

TEST(CameraConventions, NukeZxyOfACameraLookingAlongX) {
  // R = Ry(-90) Rx(0) Rz(-90) (the README's worked example): Rz(-90) takes camera x to -y and
  // camera y to +x; Ry(-90) leaves -y and takes +x to +z and camera z to -x.
  const std::array<double, 3> r = nukeEulerZxyDegrees(kAlongX);
  EXPECT_NEAR(r[0], 0.0, 1e-12);
  EXPECT_NEAR(r[1], -90.0, 1e-12);
  EXPECT_NEAR(r[2], -90.0, 1e-12);
  expectMatrixNear(rotationFromNukeEulerZxyDegrees(r), kAlongX, 1e-15);
}

TEST(CameraConventions, NukeZxyAtTheGimbalPoleAndRandomRotations) {
  // Looking along +y, z up: back (0,-1,0) is where rx = +-90.
  const glm::dmat3 alongY(glm::dvec3(1, 0, 0), glm::dvec3(0, 0, 1), glm::dvec3(0, -1, 0));
  const std::array<double, 3> pole = nukeEulerZxyDegrees(alongY);
  EXPECT_NEAR(std::abs(pole[0]), 90.0, 1e-12);
  expectMatrixNear(rotationFromNukeEulerZxyDegrees(pole), alongY, 1e-15);
  std::mt19937_64 random(3);
  std::normal_distribution<double> n;
  for (int i = 0; i < 1000; ++i) {
    const glm::dquat q = glm::normalize(glm::dquat(n(random), n(random), n(random), n(random)));
    const glm::dmat3 rotation = glm::mat3_cast(q);
    expectMatrixNear(rotationFromNukeEulerZxyDegrees(nukeEulerZxyDegrees(rotation)), rotation,
                     1e-13);
  }
}

TEST(CameraConventions, QuaternionsRoundTripWithNonNegativeW) {
  std::mt19937_64 random(5);
  std::normal_distribution<double> n;
  for (int i = 0; i < 1000; ++i) {
    const glm::dquat q = glm::normalize(glm::dquat(n(random), n(random), n(random), n(random)));
    const glm::dquat back = quaternionFromRotation(glm::mat3_cast(q));
    const double sign = q.w < 0 ? -1.0 : 1.0;
    EXPECT_GE(back.w, 0.0);
    EXPECT_NEAR(back.x, sign * q.x, 1e-14);
    EXPECT_NEAR(back.y, sign * q.y, 1e-14);
    EXPECT_NEAR(back.z, sign * q.z, 1e-14);
    EXPECT_NEAR(back.w, sign * q.w, 1e-14);
  }
  // Half turn about z (trace -1): w = 0.
  const glm::dquat half = quaternionFromRotation(
      glm::dmat3(glm::dvec3(-1, 0, 0), glm::dvec3(0, -1, 0), glm::dvec3(0, 0, 1)));
  EXPECT_NEAR(std::abs(half.z), 1.0, 1e-15);
}

TEST(CameraConventions, GltfAxesTakeUpToPlusYAndAreRotations) {
  // z up: (x, y, z) -> (x, z, -y).
  const glm::dvec3 p = gltfFromWorld(glm::dvec3(0, 0, 1)) * glm::dvec3(1, 2, 3);
  EXPECT_EQ(p, glm::dvec3(1, 3, -2));
  EXPECT_EQ(gltfFromWorld(glm::dvec3(0, 1, 0)) * glm::dvec3(1, 2, 3), glm::dvec3(1, 2, 3));
  for (const glm::dvec3 up : {glm::dvec3(1, 0, 0), glm::dvec3(-1, 0, 0), glm::dvec3(0, -1, 0),
                              glm::dvec3(0, 0, -1), glm::dvec3(0.1, 0.2, 0.9)}) {
    const glm::dmat3 m = gltfFromWorld(up);
    EXPECT_DOUBLE_EQ(glm::determinant(m), 1.0) << up.x << " " << up.y << " " << up.z;
    EXPECT_GT((m * up).y, 0.89) << up.x << " " << up.y << " " << up.z;
  }
}

TEST(CameraConventions, OpenCvCameraFromWorld) {
  glm::dmat4 worldFromCamera(kAlongX);
  worldFromCamera[3] = glm::dvec4(1, 2, 3, 1);
  const glm::dmat4 cv = openCvCameraFromWorld(worldFromCamera);
  // A point 5 ahead of the camera, 1 to its right and 2 above: OpenCV (1, -2, 5).
  const glm::dvec3 world = glm::dvec3(1, 2, 3) + 5.0 * glm::dvec3(1, 0, 0) +
                           1.0 * glm::dvec3(0, -1, 0) + 2.0 * glm::dvec3(0, 0, 1);
  const glm::dvec4 c = cv * glm::dvec4(world, 1.0);
  EXPECT_NEAR(c.x, 1.0, 1e-14);
  EXPECT_NEAR(c.y, -2.0, 1e-14);
  EXPECT_NEAR(c.z, 5.0, 1e-14);
}

TEST(CameraConventions, FocalLengthsAndFovs) {
  // 90 degrees over 720 px: f = 360.
  EXPECT_NEAR(focalLengthPixels(90.0, 720), 360.0, 1e-12);
  EXPECT_NEAR(horizontalFovRadians(90.0, 1.0), std::numbers::pi / 2, 1e-15);
  EXPECT_NEAR(horizontalFovRadians(60.0, 16.0 / 9.0),
              2.0 * std::atan(16.0 / 9.0 * std::tan(std::numbers::pi / 6)), 1e-15);
}

}  // namespace
