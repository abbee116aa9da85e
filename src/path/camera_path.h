#pragma once

// A camera path as authored in paths/*.yaml: the curve, how it is timed, and the camera.

#include <optional>
#include <string>

#include <glm/vec3.hpp>

#include "core/source_loc.h"
#include "path/path_curve.h"

namespace flypath::path {

// How time maps onto the curve.
enum class Timing {
  Parameter,  // t moves uniformly in time over the domain
  ArcLength,  // s moves uniformly in time: constant speed
};

// Optional ease in/out of the progress along the path (over s for arc-length timing, over t
// for parameter timing). The eased curves have zero slope where they ease: the camera starts
// or stops smoothly.
enum class Easing { None, In, Out, InOut };

struct CameraSettings {
  double fovYDegrees = 50.0;            // vertical field of view
  glm::dvec3 worldUp{0.0, 0.0, 1.0};    // unit
  std::optional<glm::dvec3> lookAt;     // look at this point instead of along the velocity
  double rollDegrees = 0.0;             // about the gaze; positive banks right
};

// Where the values that a later, semantic check may object to came from.
struct CameraPathSource {
  SourceLoc file;    // the file itself (line 0)
  SourceLoc curve;   // curve.points
  SourceLoc lookAt;  // camera.look.at
};

struct CameraPath {
  PathCurve curve;
  double fps = 24.0;
  // Frames are numbered 0 ... frameCount-1; frame f is at time f/fps, frame 0 at the start of
  // the curve and the last frame at its end.
  int frameCount = 2;
  Timing timing = Timing::ArcLength;
  Easing easing = Easing::None;
  CameraSettings camera;
  CameraPathSource source;

  // The time of the last frame, the path's duration: (frameCount - 1) / fps.
  double durationSeconds() const { return (frameCount - 1) / fps; }
};

const char* timingName(Timing timing);
const char* easingName(Easing easing);

// The eased progress e(x) for x in [0, 1] (e(0) = 0, e(1) = 1) and its slope de/dx.
double ease(Easing easing, double x);
double easeSlope(Easing easing, double x);

}  // namespace flypath::path
