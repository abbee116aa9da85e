#include "export/camera_conventions.h"

#include <cmath>
#include <numbers>

namespace flypath::exporting {

double radians(double degrees) {
  return degrees * std::numbers::pi / 180.0;
}
double degrees(double radians) {
  return radians * 180.0 / std::numbers::pi;
}

glm::dmat3 gltfFromWorld(const glm::dvec3& worldUp) {
  // The dominant axis of up and its sign.
  int axis = 2;
  if (std::abs(worldUp.x) > std::abs(worldUp[axis])) axis = 0;
  if (std::abs(worldUp.y) >= std::abs(worldUp[axis])) axis = 1;
  const bool negative = worldUp[axis] < 0.0;
  // Columns are the images of the world axes x, y, z (glm is column-major).
  const glm::dvec3 ex(1, 0, 0), ey(0, 1, 0), ez(0, 0, 1);
  switch (axis) {
    case 0:  // +x up: (x, y, z) -> (-y, x, z); -x up: (y, -x, z)
      return negative ? glm::dmat3(-ey, ex, ez) : glm::dmat3(ey, -ex, ez);
    case 1:  // +y up: identity; -y up: (x, -y, -z)
      return negative ? glm::dmat3(ex, -ey, -ez) : glm::dmat3(ex, ey, ez);
    default:  // +z up: (x, y, z) -> (x, z, -y); -z up: (x, -z, y)
      return negative ? glm::dmat3(ex, ez, -ey) : glm::dmat3(ex, -ez, ey);
  }
}

glm::dquat quaternionFromRotation(const glm::dmat3& r) {
  // r[c][row] in glm; m(row, col) below reads as in the textbooks.
  auto m = [&](int row, int col) { return r[col][row]; };
  const double trace = m(0, 0) + m(1, 1) + m(2, 2);
  glm::dquat q;
  if (trace >= m(0, 0) && trace >= m(1, 1) && trace >= m(2, 2)) {
    const double s = std::sqrt(1.0 + trace) * 2.0;  // 4w
    q = glm::dquat(0.25 * s, (m(2, 1) - m(1, 2)) / s, (m(0, 2) - m(2, 0)) / s,
                   (m(1, 0) - m(0, 1)) / s);
  } else if (m(0, 0) >= m(1, 1) && m(0, 0) >= m(2, 2)) {
    const double s = std::sqrt(1.0 + m(0, 0) - m(1, 1) - m(2, 2)) * 2.0;  // 4x
    q = glm::dquat((m(2, 1) - m(1, 2)) / s, 0.25 * s, (m(0, 1) + m(1, 0)) / s,
                   (m(0, 2) + m(2, 0)) / s);
  } else if (m(1, 1) >= m(2, 2)) {
    const double s = std::sqrt(1.0 + m(1, 1) - m(0, 0) - m(2, 2)) * 2.0;  // 4y
    q = glm::dquat((m(0, 2) - m(2, 0)) / s, (m(0, 1) + m(1, 0)) / s, 0.25 * s,
                   (m(1, 2) + m(2, 1)) / s);
  } else {
    const double s = std::sqrt(1.0 + m(2, 2) - m(0, 0) - m(1, 1)) * 2.0;  // 4z
    q = glm::dquat((m(1, 0) - m(0, 1)) / s, (m(0, 2) + m(2, 0)) / s, (m(1, 2) + m(2, 1)) / s,
                   0.25 * s);
  }
  q = glm::normalize(q);
  if (q.w < 0.0) q = -q;
  return q;
}

glm::dmat3 rotationFromQuaternion(const glm::dquat& q) {
  return glm::mat3_cast(glm::normalize(q));
}

namespace {

glm::dmat3 rotationX(double a) {
  const double c = std::cos(a), s = std::sin(a);
  return glm::dmat3(glm::dvec3(1, 0, 0), glm::dvec3(0, c, s), glm::dvec3(0, -s, c));
}
glm::dmat3 rotationY(double a) {
  const double c = std::cos(a), s = std::sin(a);
  return glm::dmat3(glm::dvec3(c, 0, -s), glm::dvec3(0, 1, 0), glm::dvec3(s, 0, c));
}
glm::dmat3 rotationZ(double a) {
  const double c = std::cos(a), s = std::sin(a);
  return glm::dmat3(glm::dvec3(c, s, 0), glm::dvec3(-s, c, 0), glm::dvec3(0, 0, 1));
}

}  // namespace

std::array<double, 3> nukeEulerZxyDegrees(const glm::dmat3& r) {
  auto m = [&](int row, int col) { return r[col][row]; };
  // R = Ry(b) Rx(a) Rz(c): row 1 is (ca sc, ca cc, -sa).
  const double rowLength = std::hypot(m(1, 0), m(1, 1));
  const double a = std::atan2(-m(1, 2), rowLength);
  const double c = rowLength > 1e-12 ? std::atan2(m(1, 0), m(1, 1)) : 0.0;
  // Ry(b) = R (Rx(a) Rz(c))^T: take b from it, so errors of c are absorbed.
  const glm::dmat3 ry = r * glm::transpose(rotationX(a) * rotationZ(c));
  const double b = std::atan2(ry[2][0], ry[0][0]);  // (0,2) = sb, (0,0) = cb
  return {degrees(a), degrees(b), degrees(c)};
}

glm::dmat3 rotationFromNukeEulerZxyDegrees(const std::array<double, 3>& d) {
  return rotationY(radians(d[1])) * rotationX(radians(d[0])) * rotationZ(radians(d[2]));
}

glm::dmat4 openCvCameraFromWorld(const glm::dmat4& worldFromCamera) {
  // The inverse of a rigid transform: R^T and -R^T p.
  const glm::dmat3 rotation(worldFromCamera);
  const glm::dvec3 position(worldFromCamera[3]);
  const glm::dmat3 cameraFromWorld = glm::transpose(rotation);
  const glm::dmat3 flip(glm::dvec3(1, 0, 0), glm::dvec3(0, -1, 0), glm::dvec3(0, 0, -1));
  const glm::dmat3 cv = flip * cameraFromWorld;
  glm::dmat4 m(cv);
  m[3] = glm::dvec4(-(cv * position), 1.0);
  return m;
}

double focalLengthPixels(double fovYDegrees, int heightPixels) {
  return 0.5 * heightPixels / std::tan(0.5 * radians(fovYDegrees));
}

double horizontalFovRadians(double fovYDegrees, double aspect) {
  return 2.0 * std::atan(aspect * std::tan(0.5 * radians(fovYDegrees)));
}

}  // namespace flypath::exporting
