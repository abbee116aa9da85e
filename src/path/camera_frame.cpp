#include "path/camera_frame.h"

namespace flypath::path {

glm::dmat4 worldFromCamera(const CameraFrame& frame) {
  glm::dmat4 m(1.0);
  m[0] = glm::dvec4(frame.right, 0.0);
  m[1] = glm::dvec4(frame.up, 0.0);
  m[2] = glm::dvec4(-frame.gaze, 0.0);
  m[3] = glm::dvec4(frame.position, 1.0);
  return m;
}

}  // namespace flypath::path
