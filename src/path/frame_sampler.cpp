#include "path/frame_sampler.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include <glm/geometric.hpp>

#include "core/error.h"
#include "path/camera_rules.h"
#include "path/up_vector.h"
#include "spline/number_text.h"
#include "spline/numeric_range.h"

namespace flypath::path {

namespace {

// The unit direction of the first derivative of order >= 1 that does not vanish at t, taken
// on the polynomial piece on `side` (+1 right, -1 left) of t; nothing if all vanish there.
std::optional<glm::dvec3> limitDirection(const PathCurve& curve, double t, double side,
                                         double speedScale) {
  const spline::ParamRange domain = curve.domain();
  const double range = domain.length();
  // A step far below any knot spacing that matters, but enough to land in the neighbouring
  // piece when t sits on a knot.
  const double probe = std::clamp(t + side * 1e-12 * range, domain.begin, domain.end);
  const int maxOrder = std::max(curve.order() - 1, 1) + 2;  // rational curves go on
  const std::vector<glm::dvec3> derivatives = curve.derivativesUpTo(probe, maxOrder);
  double scale = speedScale;
  for (int k = 1; k <= maxOrder; ++k) {
    const double magnitude = glm::length(derivatives[k]);
    if (magnitude > 1e-9 * scale) {
      const double sign = (side < 0 && k % 2 == 0) ? -1.0 : 1.0;
      return sign * derivatives[k] / magnitude;
    }
    scale /= range;  // d^k p / dt^k scales as length / range^k
  }
  return std::nullopt;
}

// The signed angle about the unit `axis` that turns `from` onto `to` (both orthogonal to it).
double angleAbout(const glm::dvec3& axis, const glm::dvec3& from, const glm::dvec3& to) {
  return std::atan2(glm::dot(glm::cross(from, to), axis), glm::dot(from, to));
}

// On a closed loop: the up that the frame after the last (back at the start) would get,
// carried and levelled like any frame, is turned about the gaze from frame 0's by some angle;
// turn frame f's up by f/N of the way back so the loop closes without a jump. Nothing to do
// when the gaze itself does not come back (a look-at target that does not loop).
void distributeHolonomy(const CameraPath& path, const spline::ArcLengthTable& arcLength,
                        SampledPath& result, const glm::dvec3& lastGaze, const glm::dvec3& lastUp,
                        double maxLevellingTurn) {
  std::vector<CameraFrame>& frames = result.frames;
  const glm::dvec3 firstGaze = frames.front().gaze;
  glm::dvec3 endGaze = firstGaze;
  if (frames.front().target) {
    const glm::dvec3 end = path.curve.evaluate(path.curve.domain().end, 0).position;
    const glm::dvec3 toTarget = frames.front().target.value() - end;
    if (glm::length(toTarget) > 0.0) endGaze = glm::normalize(toTarget);
  } else {
    const glm::dvec3 velocity = motionAt(path, arcLength, path.durationSeconds()).curve.first;
    if (glm::length(velocity) > 0.0) endGaze = glm::normalize(velocity);
  }
  if (glm::dot(endGaze, firstGaze) < std::cos(std::numbers::pi / 180.0)) return;
  glm::dvec3 up = carryUp(lastGaze, lastUp, endGaze);
  up = levelUp(endGaze, up, path.camera.worldUp, maxLevellingTurn).up;
  up = carryUp(endGaze, up, firstGaze);
  const double angle = angleAbout(firstGaze, up, frames.front().up);
  if (std::abs(angle) < 1e-15) return;
  result.loopTurnRadians = angle;
  const double frameCount = static_cast<double>(frames.size());
  for (CameraFrame& frame : frames) {
    const double turn = angle * frame.frame / frameCount * 180.0 / std::numbers::pi;
    frame.up = applyRoll(frame.gaze, frame.up, turn);
  }
}

}  // namespace

double controlExtent(const std::vector<glm::dvec3>& points) {
  glm::dvec3 lo = points.front();
  glm::dvec3 hi = points.front();
  for (const glm::dvec3& p : points) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  return glm::length(hi - lo);
}

PathMotion motionAlong(const PathCurve& curve, const spline::ArcLengthTable& arcLength,
                       const CurveTravel& travel, Timing timing, Easing easing,
                       double durationSeconds, double timeSeconds, int derivCount, int* spanHint) {
  const spline::ParamRange domain = curve.domain();
  const double length = arcLength.length();
  const double time = std::clamp(timeSeconds, 0.0, durationSeconds);
  const bool atEnd = time >= durationSeconds;
  // Progress along the curve (s or t) and its rate per second.
  double progress = 0.0;
  double rate = 0.0;
  if (travel.keys) {
    progress = travel.keys->value(time);
    rate = travel.keys->slope(time);
  } else {
    const double x = time / durationSeconds;
    const double whole = timing == Timing::ArcLength ? length : domain.length();
    progress = ease(easing, x) * whole + (timing == Timing::ArcLength ? 0.0 : domain.begin);
    rate = easeSlope(easing, x) * whole / durationSeconds;
  }
  PathMotion motion;
  if (timing == Timing::ArcLength) {
    motion.s = atEnd ? length : std::clamp(progress, 0.0, length);
    motion.t = atEnd ? domain.end : arcLength.parameterAt(motion.s);
  } else {
    motion.t = atEnd ? domain.end : std::clamp(progress, domain.begin, domain.end);
    motion.s = arcLength.arcLengthAt(motion.t);
  }
  motion.curve = curve.evaluate(motion.t, std::max(derivCount, 1), spanHint);
  motion.speed = timing == Timing::ArcLength ? rate : glm::length(motion.curve.first) * rate;
  return motion;
}

PathMotion motionAt(const CameraPath& path, const spline::ArcLengthTable& arcLength,
                    double timeSeconds, int derivCount, int* spanHint) {
  return motionAlong(path.curve, arcLength, path.travel, path.timing, path.easing,
                     path.durationSeconds(), timeSeconds, derivCount, spanHint);
}

void placeCamera(const CameraRuleContext& context, double timeSeconds,
                 const glm::dvec3* previousGaze, CameraFrame& frame, int* spanHint,
                 int* targetSpanHint) {
  const CameraPath& path = context.path;
  const PathCurve& curve = path.curve;
  const spline::ParamRange domain = curve.domain();
  const std::optional<LookTarget>& target = path.camera.target;
  const double extent = context.extent;
  const double speedScale = context.speedScale;
  const double time = std::clamp(timeSeconds, 0.0, path.durationSeconds());
  const PathMotion motion = motionAt(path, context.arcLength, time, 1, spanHint);
  frame.t = motion.t;
  frame.s = motion.s;
  frame.speed = motion.speed;
  const spline::CurveDerivatives& d = motion.curve;
  frame.position = d.position;
  const double curveSpeed = glm::length(d.first);  // |dp/dt|

  if (target) {
    const PathMotion at =
        motionAlong(target->curve, *context.targetArcLength, target->travel, path.timing,
                    path.easing, path.durationSeconds(), time, 1, targetSpanHint);
    frame.target = at.curve.position;
  } else if (path.camera.lookAt) {
    frame.target = *path.camera.lookAt;
  }
  const glm::dvec3 toTarget = frame.target ? *frame.target - frame.position : glm::dvec3(0.0);
  const bool targetReached = target && !(glm::length(toTarget) > 1e-9 * std::max(extent, 1.0));
  frame.targetReached = targetReached;
  frame.velocityFallback = false;
  if (frame.target && !targetReached) {
    if (!(glm::length(toTarget) > 1e-9 * std::max(extent, 1.0)))
      throw Error(path.source.lookAt,
                  "camera.look.at is on the path: the camera reaches it at frame " +
                      std::to_string(frame.frame) + " (t = " + spline::numberText(frame.t) +
                      "); the look-at point must stay away from the camera");
    frame.gaze = glm::normalize(toTarget);
  } else if (curveSpeed > 1e-9 * speedScale) {
    frame.gaze = d.first / curveSpeed;
  } else {
    frame.velocityFallback = true;
    const double side = frame.t >= domain.end ? -1.0 : 1.0;
    std::optional<glm::dvec3> direction = limitDirection(curve, frame.t, side, speedScale);
    if (!direction) direction = limitDirection(curve, frame.t, -side, speedScale);
    if (direction) {
      frame.gaze = *direction;
    } else if (previousGaze) {
      frame.gaze = *previousGaze;
    } else {
      // Standing still at the start: look where the camera first moves.
      const int steps = 1024;
      for (int j = 1; j <= steps; ++j) {
        const double probe = domain.begin + domain.length() * j / steps;
        const glm::dvec3 velocity = curve.evaluate(probe, 1).first;
        if (glm::length(velocity) > 1e-9 * speedScale) {
          frame.gaze = glm::normalize(velocity);
          break;
        }
      }
    }
  }
}

void setLens(const CameraPath& path, double timeSeconds, CameraFrame& frame) {
  const CameraSettings& camera = path.camera;
  frame.apertureRadius = camera.apertureRadius.valueAt(timeSeconds);
  const std::optional<glm::dvec3> point = camera.focusAt ? camera.focusAt : frame.target;
  if (camera.focusDistance)
    frame.focusDistance = camera.focusDistance->valueAt(timeSeconds);
  else if (point)
    frame.focusDistance = glm::dot(*point - frame.position, frame.gaze);
  else
    frame.focusDistance = 0.0;
  if (frame.apertureRadius > 0.0 && !(frame.focusDistance > 0.0))
    throw Error(path.source.focus,
                std::string(camera.focusAt ? "camera.focus.at" : "the look-at point") +
                    " is not in front of the camera at frame " + std::to_string(frame.frame) +
                    " (time " + spline::numberText(timeSeconds) + " s, depth " +
                    spline::numberText(frame.focusDistance) +
                    " along the gaze), so the lens cannot focus on it; the plane in focus must "
                    "lie in front of the camera");
}

SampledPath samplePath(const CameraPath& path) {
  const PathCurve& curve = path.curve;
  // Numbers that would overflow or have no digits left are reported at the points, with the
  // reason, before they can become an inf or NaN (or a "zero length") downstream.
  if (auto problem = spline::coordinateRangeProblem(curve.controlPoints()))
    throw Error(path.source.curve, "curve.points: " + *problem);
  if (auto problem = spline::weightRangeProblem(curve.weights()))
    throw Error(path.source.curve, "curve.weights: " + *problem);
  const spline::ParamRange domain = curve.domain();
  const spline::ArcLengthTable arcLength = curve.arcLengthTable();
  const double length = arcLength.length();
  const double extent = controlExtent(curve.controlPoints());
  const double tiny = 1e-12 * std::max(extent, 1.0);
  if (!(length > tiny))
    throw Error(path.source.curve,
                extent > tiny
                    ? "the curve has zero length: it stands still at its control points and "
                      "jumps between them (order 1, or knots repeated order times); a camera "
                      "path must move"
                    : "the curve has zero length (its control points coincide); a camera path "
                      "must move");

  const int frameCount = path.frameCount;
  const double duration = path.durationSeconds();
  const double speedScale = length / domain.length();  // typical |dp/dt|
  const double maxLevellingTurn = kLevellingDegreesPerSecond * std::numbers::pi / 180.0 / path.fps;
  const std::optional<LookTarget>& target = path.camera.target;
  std::optional<spline::ArcLengthTable> targetArcLength;
  if (target) targetArcLength = target->curve.arcLengthTable();
  int targetSpanHint = -1;
  SampledPath result;
  result.frames.reserve(static_cast<size_t>(frameCount));
  int spanHint = -1;
  glm::dvec3 previousGaze(0.0);
  glm::dvec3 previousUp(0.0);  // before roll

  const CameraRuleContext rules{path, arcLength, targetArcLength, extent, speedScale};
  for (int f = 0; f < frameCount; ++f) {
    CameraFrame frame;
    frame.frame = f;
    frame.timeSeconds = f / path.fps;
    // The last frame of an open path is exactly the end of the curve.
    const double time = (f == frameCount - 1 && !path.closed()) ? duration : f / path.fps;
    placeCamera(rules, time, f > 0 ? &previousGaze : nullptr, frame, &spanHint, &targetSpanHint);
    if (frame.targetReached) result.summary.targetReachedFrames.push_back(f);

    // Up: carried from the previous frame, then levelled where that is well defined. Where the
    // gaze turns by more than 90 degrees from one frame to the next (a cusp: the motion
    // reverses), carrying up through the turn would tip the camera over, so it starts level
    // again, as on the first frame.
    const bool cusp = f > 0 && glm::dot(previousGaze, frame.gaze) < 0.0;
    if (f > 0 &&
        glm::dot(previousGaze, frame.gaze) < std::cos(kGazeJumpDegrees * std::numbers::pi / 180.0))
      result.summary.gazeJumpFrames.push_back(f);
    glm::dvec3 up = (f == 0 || cusp) ? initialUp(frame.gaze, path.camera.worldUp)
                                     : carryUp(previousGaze, previousUp, frame.gaze);
    const LevelledUp levelled = levelUp(frame.gaze, up, path.camera.worldUp, maxLevellingTurn);
    up = levelled.up;
    frame.nearVertical = !levelled.levelled;
    previousGaze = frame.gaze;
    previousUp = up;
    frame.up = up;  // before the loop's correction and the roll (applied below)
    frame.fovYDegrees = path.camera.fovYDegrees.valueAt(frame.timeSeconds);
    frame.rollDegrees = path.camera.rollDegrees.valueAt(frame.timeSeconds);
    result.levelledUps.push_back(up);

    if (frame.velocityFallback) result.summary.velocityFallbackFrames.push_back(f);
    if (frame.nearVertical) result.summary.nearVerticalFrames.push_back(f);
    result.frames.push_back(frame);
  }

  if (path.closed() && frameCount > 1)
    distributeHolonomy(path, arcLength, result, previousGaze, previousUp, maxLevellingTurn);
  for (CameraFrame& frame : result.frames) {
    frame.up = applyRoll(frame.gaze, frame.up, frame.rollDegrees);
    frame.right = glm::cross(frame.gaze, frame.up);
    setLens(path, frame.timeSeconds, frame);
  }

  PathSummary& summary = result.summary;
  summary.length = length;
  summary.durationSeconds = duration;
  summary.fps = path.fps;
  summary.frameCount = frameCount;
  summary.minSpeed = std::numeric_limits<double>::infinity();
  summary.maxSpeed = 0.0;
  summary.minFovYDegrees = std::numeric_limits<double>::infinity();
  summary.maxFovYDegrees = 0.0;
  for (const CameraFrame& frame : result.frames) {
    summary.minSpeed = std::min(summary.minSpeed, frame.speed);
    summary.maxSpeed = std::max(summary.maxSpeed, frame.speed);
    summary.minFovYDegrees = std::min(summary.minFovYDegrees, frame.fovYDegrees);
    summary.maxFovYDegrees = std::max(summary.maxFovYDegrees, frame.fovYDegrees);
  }
  return result;
}

}  // namespace flypath::path
