#pragma once

// The path as a plot draws it: the curve sampled densely between frames (so a path of few
// frames still draws as a smooth curve), with the speed and curvature along it.

#include <vector>

#include <glm/vec3.hpp>

#include "path/camera_path.h"
#include "path/frame_sampler.h"

namespace flypath::plot {

struct CurveSample {
  double timeSeconds = 0.0;
  double t = 0.0;  // curve parameter
  glm::dvec3 position{0.0};
  double speed = 0.0;  // |dp/dtime|, units per second
  // |p' x p''| / |p'|^3, 1 / units, independent of how the curve is parameterized; NaN where
  // the velocity vanishes and the curvature is undefined.
  double curvature = 0.0;
  double fovYDegrees = 0.0;  // camera.fov at this time
};

// At least `minCount` samples from the first frame to the last: every frame as sampled, and
// between frames evenly in time, each exactly where the path's timing puts the camera then
// (path::motionAt).
std::vector<CurveSample> sampleForPlot(const path::CameraPath& path,
                                       const path::SampledPath& sampled, int minCount = 2000);

// The curve's positions at its interior breakpoints (distinct interior knots of a B-spline;
// none for a Bezier curve): where its polynomial pieces join.
std::vector<glm::dvec3> knotPositions(const path::PathCurve& curve);

}  // namespace flypath::plot
