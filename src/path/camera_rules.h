#pragma once

// The rules samplePath applies at each frame, shared with the cameras between frames
// (path_cameras.h): where the camera is and where it looks at a time, and its lens.

#include <optional>
#include <vector>

#include "path/camera_frame.h"
#include "path/camera_path.h"
#include "spline/arc_length.h"

namespace flypath::path {

// What the rules need besides the time: the path, its arc-length tables and its scale.
struct CameraRuleContext {
  const CameraPath& path;
  const spline::ArcLengthTable& arcLength;
  const std::optional<spline::ArcLengthTable>& targetArcLength;
  double extent = 1.0;      // the largest distance between the curve's control points
  double speedScale = 1.0;  // typical |dp/dt|: the curve's length / its domain
};

// The largest distance between `points` (control points): a curve's scale, for relative
// thresholds.
double controlExtent(const std::vector<glm::dvec3>& points);

// Fills frame.t, s, speed, position, target, gaze and the flags targetReached and
// velocityFallback at `timeSeconds` (clamped to the path's duration): position by motionAt,
// gaze toward the look-at point or along the velocity, or, where that vanishes, the limit
// direction (frame_sampler.h), else `previousGaze` (when given), else the direction the
// camera first moves in. Throws Error at path.source.lookAt when the camera reaches a fixed
// look-at point (the message names frame.frame). Span hints as in motionAt.
void placeCamera(const CameraRuleContext& context, double timeSeconds,
                 const glm::dvec3* previousGaze, CameraFrame& frame, int* spanHint = nullptr,
                 int* targetSpanHint = nullptr);

// Sets frame.apertureRadius and frame.focusDistance at `timeSeconds` from camera.aperture and
// camera.focus (a distance, a fixed point's depth along the gaze, or the look-at point's),
// for a frame whose position and gaze are placed. Throws Error at path.source.focus when the
// lens is open and the plane in focus is not in front of the camera.
void setLens(const CameraPath& path, double timeSeconds, CameraFrame& frame);

}  // namespace flypath::path
