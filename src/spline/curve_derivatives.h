#pragma once

#include <glm/vec3.hpp>

namespace flypath::spline {

// A curve point and its first two derivatives with respect to the curve parameter t.
struct CurveDerivatives {
  glm::dvec3 position{0.0};
  glm::dvec3 first{0.0};   // dP/dt
  glm::dvec3 second{0.0};  // d2P/dt2
};

}  // namespace flypath::spline
