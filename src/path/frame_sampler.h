#pragma once

// Per-frame cameras along a path: position p(t), gaze along the velocity p'(t)/|p'(t)| (the
// seed's rule) or toward a fixed point, and an up vector that stays level with the world
// where it can and is carried along without flipping where it cannot.

#include <vector>

#include "path/camera_frame.h"
#include "path/camera_path.h"

namespace flypath::path {

struct PathSummary {
  double length = 0.0;  // arc length of the whole curve
  double durationSeconds = 0.0;
  double fps = 0.0;
  int frameCount = 0;
  double minSpeed = 0.0;  // over the frames, units per second
  double maxSpeed = 0.0;
  std::vector<int> velocityFallbackFrames;  // frames whose gaze is a limit direction
  std::vector<int> nearVerticalFrames;      // frames whose up was not (fully) levelled
  // Frames whose gaze turned more than kGazeJumpDegrees from the previous frame's: a cusp, or
  // a look-at point the camera passes close to between frames. Not an error, but a jump on
  // screen that a user will want to know about.
  std::vector<int> gazeJumpFrames;
  // Frames where the camera is at its moving look-at target, so it looks along its motion.
  std::vector<int> targetReachedFrames;
  double minFovYDegrees = 0.0;  // over the frames
  double maxFovYDegrees = 0.0;
};

inline constexpr double kGazeJumpDegrees = 45.0;

struct SampledPath {
  std::vector<CameraFrame> frames;  // every frame, 0 ... frameCount-1
  PathSummary summary;
  // What the up vector carries from frame to frame, for the cameras between frames
  // (path_cameras.h): each frame's up before the loop's correction and the roll, and, on a
  // closed loop, the angle about the gaze spread over the frames (frame f turned by f/N of it).
  std::vector<glm::dvec3> levelledUps;
  double loopTurnRadians = 0.0;
};

// Where a traveller on `curve` is at `timeSeconds` (clamped to [0, durationSeconds]). With
// `travel.keys` (a curve timed at its waypoints) the progress is the keys' monotone cubic at
// that time: arc length s for arc-length timing (t by the arc-length inverse), t for parameter
// timing. Otherwise progress x = time / duration is eased to e(x), and arc-length timing puts
// the camera at s = e(x) length, parameter timing at t = begin + e(x) (end - begin). The end
// of the duration is exactly the end of the curve. `speed` is |dp/dtime| in units per second,
// and `curve` the curve's position and derivatives at t, up to derivCount (1 or 2), from the
// one evaluation the speed needs anyway. `arcLength` is curve.arcLengthTable(); `spanHint` as
// in spline::evaluateDerivatives.
struct PathMotion {
  double t = 0.0;
  double s = 0.0;
  double speed = 0.0;
  spline::CurveDerivatives curve;
};
PathMotion motionAlong(const PathCurve& curve, const spline::ArcLengthTable& arcLength,
                       const CurveTravel& travel, Timing timing, Easing easing,
                       double durationSeconds, double timeSeconds, int derivCount = 1,
                       int* spanHint = nullptr);
// The camera's motion on `path` at `timeSeconds`: motionAlong with the path's curve and timing.
PathMotion motionAt(const CameraPath& path, const spline::ArcLengthTable& arcLength,
                    double timeSeconds, int derivCount = 1, int* spanHint = nullptr);

// Samples every frame of `path`: frame f at time f / fps, placed by motionAt.
//
// Gaze where the velocity vanishes (repeated control points, a cusp, a degenerate end): the
// limit direction, from the first non-vanishing derivative p^(k) of the polynomial piece the
// camera moves into next (at the end of the curve, the piece it arrives from, where the
// direction is (-1)^(k-1) p^(k)); if the curve stands still over a whole piece, the gaze of
// the previous frame (or of the first moving point, at the start). Such frames are listed in
// the summary.
//
// Up: each frame's up is the previous frame's carried by the smallest rotation that takes the
// previous gaze to this one (parallel transport: a rotation-minimizing frame, so no flip when
// the path goes vertical or loops), then turned about the gaze toward world up projected
// orthogonal to the gaze, on the side the carried up is on (a loop's inverted top stays
// inverted). The pull fades out within 30 degrees of vertical, and the turn is at most
// kLevellingDegreesPerSecond / fps per frame, so an up that drifted off level near vertical
// rolls back smoothly instead of in one jump. On a closed loop the up carried once round may
// come back turned about the gaze (the holonomy of the loop: a loop that climbs or banks); that
// angle is spread evenly over the frames, frame f turned by f/N of it, so the up of the frame
// after the last meets frame 0's. Roll (camera.roll at the frame's time) is applied last,
// about the gaze. The first
// frame starts level (or, when it looks straight up or down, from the world x axis projected
// orthogonal to the gaze), and so does a frame whose gaze turned by more than 90 degrees from
// the previous one (a cusp).
//
// Gaze toward a look-at point: the fixed camera.look.at, or the moving target at the frame's
// time (its own curve, travelled over the path's duration by the path's timing or its own
// times). Where the camera reaches a moving target the gaze is the velocity's and the frame is
// listed in the summary.
//
// The field of view is camera.fov at the frame's time, and the lens camera.aperture and
// camera.focus (camera_rules.h, setLens).
//
// Throws Error (located at path.source) when the curve has zero length or the camera reaches
// its fixed look-at point.
SampledPath samplePath(const CameraPath& path);

}  // namespace flypath::path
