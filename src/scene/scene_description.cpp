#include "scene/scene_description.h"

#include <cmath>
#include <numbers>

namespace flypath::scene {

glm::dmat4 Transform::worldFromObject() const {
  auto radians = [](double degrees) { return degrees * std::numbers::pi / 180.0; };
  auto rotation = [](int axis, double angle) {
    glm::dmat4 r(1.0);
    const double c = std::cos(angle);
    const double s = std::sin(angle);
    const int i = (axis + 1) % 3;
    const int j = (axis + 2) % 3;
    // Columns i and j of the rotation about `axis` (right-handed).
    r[i][i] = c;
    r[i][j] = s;
    r[j][i] = -s;
    r[j][j] = c;
    return r;
  };
  glm::dmat4 scaleMatrix(1.0);
  scaleMatrix[0][0] = scale.x;
  scaleMatrix[1][1] = scale.y;
  scaleMatrix[2][2] = scale.z;
  glm::dmat4 translation(1.0);
  translation[3] = glm::dvec4(translate, 1.0);
  return translation * rotation(2, radians(rotateDegrees.z)) *
         rotation(1, radians(rotateDegrees.y)) * rotation(0, radians(rotateDegrees.x)) *
         scaleMatrix;
}

}  // namespace flypath::scene
