#pragma once

// A camera path as authored in paths/*.yaml: the curve, how it is timed, and the camera.

#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "core/source_loc.h"
#include "path/path_curve.h"
#include "path/track.h"
#include "spline/monotone_cubic.h"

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

// A point an interpolating curve passes through: its position, its curve parameter, and the
// time the camera (or target) is there when the curve has `times`.
struct Waypoint {
  glm::dvec3 position{0.0};
  double t = 0.0;
  std::optional<double> timeSeconds;
};

// How a curve is travelled in time, beyond the path's timing and easing: keyed at its
// waypoints' times, and whether it is a closed loop.
struct CurveTravel {
  // Closed loops: the curve ends where it starts, as smoothly as anywhere else, and the frames
  // cover one loop without repeating the start.
  bool closed = false;
  // The points an interpolating curve passes through (empty for other curves).
  std::vector<Waypoint> waypoints;
  // With `times`: the progress (arc length for arclength timing, t for parameter timing) over
  // time, a monotone cubic through the waypoints' (time, progress), periodic for loops.
  std::optional<spline::MonotoneCubic> keys;
};

// A look-at point that moves along its own curve over the path's duration.
struct LookTarget {
  PathCurve curve;
  CurveTravel travel;
  SourceLoc source;  // camera.look.curve
};

struct CameraSettings {
  Track fovYDegrees{50.0};            // vertical field of view over time
  glm::dvec3 worldUp{0.0, 0.0, 1.0};  // unit
  std::optional<glm::dvec3> lookAt;   // look at this point instead of along the velocity
  std::optional<LookTarget> target;   // or at this moving point
  Track rollDegrees{0.0};             // about the gaze; positive banks right
  // Depth of field: a thin lens of this radius in scene units over time (0: a pinhole, every
  // depth sharp), focused at `focusDistance` along the gaze over time, or on the fixed point
  // `focusAt`, or, with neither, on the look-at point (lookAt or target). The loader insists
  // on one of these three when the aperture is ever above 0.
  Track apertureRadius{0.0};
  std::optional<Track> focusDistance;
  std::optional<glm::dvec3> focusAt;
};

// Where the values that a later, semantic check may object to came from.
struct CameraPathSource {
  SourceLoc file;    // the file itself (line 0)
  SourceLoc curve;   // curve.points
  SourceLoc lookAt;  // camera.look.at (or camera.look.curve)
  SourceLoc focus;   // camera.focus (or, without it, camera.aperture)
};

struct CameraPath {
  PathCurve curve;
  double fps = 24.0;
  // Frames are numbered 0 ... frameCount-1; frame f is at time f/fps, frame 0 at the start of
  // the curve and the last frame at its end, or, on a closed loop, one frame before the end
  // (the end would be frame 0 again).
  int frameCount = 2;
  Timing timing = Timing::ArcLength;
  Easing easing = Easing::None;
  CameraSettings camera;
  CameraPathSource source;
  CurveTravel travel;

  bool closed() const { return travel.closed; }
  // The time the camera takes from start to end: (frameCount - 1) / fps, or frameCount / fps
  // for a loop (the time of the frame after the last, back at the start).
  double durationSeconds() const { return (closed() ? frameCount : frameCount - 1) / fps; }
};

const char* timingName(Timing timing);
const char* easingName(Easing easing);

// The eased progress e(x) for x in [0, 1] (e(0) = 0, e(1) = 1) and its slope de/dx.
double ease(Easing easing, double x);
double easeSlope(Easing easing, double x);

}  // namespace flypath::path
