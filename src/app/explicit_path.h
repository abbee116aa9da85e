#pragma once

// `flypath sample PATH --curve`: the path written back as path YAML with its curve explicit.

#include <string>

#include "path/camera_path.h"

namespace flypath::app {

// Path YAML equivalent to `path`, loadable by flypath, whose curve (and moving target's curve)
// is an explicit bspline or nurbs: order, knot list, control points, weights; a loop as
// `closed: true` with its explicit knots; a timed curve's waypoints as `waypoint_params` and
// `times`. Numbers in the shortest form that reads back exactly, so the path samples the same
// frames. Bezier curves are written as the B-spline with the same points (knots 0 ... 0,
// 1 ... 1). `pathFile` is named in the opening comment.
std::string explicitPathYaml(const path::CameraPath& path, const std::string& pathFile);

}  // namespace flypath::app
