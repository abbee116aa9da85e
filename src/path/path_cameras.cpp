#include "path/path_cameras.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "path/camera_rules.h"
#include "path/up_vector.h"

namespace flypath::path {

PathCameras::PathCameras(const CameraPath& path)
    : path_(path), sampled_(samplePath(path)), arcLength_(path.curve.arcLengthTable()) {
  if (path.camera.target) targetArcLength_ = path.camera.target->curve.arcLengthTable();
  extent_ = controlExtent(path.curve.controlPoints());
  speedScale_ = arcLength_.length() / path.curve.domain().length();
}

CameraFrame PathCameras::at(double timeSeconds) const {
  const int frameCount = int(sampled_.frames.size());
  const double duration = path_.durationSeconds();
  double time = timeSeconds;
  if (path_.closed()) {
    time = std::fmod(time, duration);
    if (time < 0.0) time += duration;
  } else {
    time = std::clamp(time, 0.0, duration);
  }
  // The frame at or before the time, and how far toward the next the time is (0 ... 1).
  const int f = std::clamp(int(std::floor(time * path_.fps)), 0, frameCount - 1);
  const CameraFrame& previous = sampled_.frames[std::size_t(f)];
  const double fraction = std::clamp(time * path_.fps - f, 0.0, 1.0);
  if (fraction == 0.0) {
    CameraFrame frame = previous;
    frame.timeSeconds = timeSeconds;
    return frame;
  }

  CameraFrame frame;
  frame.frame = f;
  frame.timeSeconds = timeSeconds;
  const CameraRuleContext rules{path_, arcLength_, targetArcLength_, extent_, speedScale_};
  placeCamera(rules, time, &previous.gaze, frame);
  // The up as samplePath carries it from frame f to a frame at this time: the same transport
  // and levelling, the levelling turn limited to the share of a frame interval elapsed.
  const glm::dvec3& previousUp = sampled_.levelledUps[std::size_t(f)];
  const bool cusp = glm::dot(previous.gaze, frame.gaze) < 0.0;
  glm::dvec3 up = cusp ? initialUp(frame.gaze, path_.camera.worldUp)
                       : carryUp(previous.gaze, previousUp, frame.gaze);
  const double maxLevellingTurn =
      kLevellingDegreesPerSecond * std::numbers::pi / 180.0 / path_.fps * fraction;
  const LevelledUp levelled = levelUp(frame.gaze, up, path_.camera.worldUp, maxLevellingTurn);
  up = levelled.up;
  frame.nearVertical = !levelled.levelled;
  // A loop's correction, continued between frames: (f + fraction) / N of the angle.
  if (sampled_.loopTurnRadians != 0.0)
    up = applyRoll(
        frame.gaze, up,
        sampled_.loopTurnRadians * (f + fraction) / double(frameCount) * 180.0 / std::numbers::pi);
  frame.fovYDegrees = path_.camera.fovYDegrees.valueAt(time);
  frame.rollDegrees = path_.camera.rollDegrees.valueAt(time);
  frame.up = applyRoll(frame.gaze, up, frame.rollDegrees);
  frame.right = glm::cross(frame.gaze, frame.up);
  setLens(path_, time, frame);
  return frame;
}

std::vector<CameraFrame> PathCameras::shutterCameras(int frame, double shutterFraction,
                                                     int count) const {
  const CameraFrame& centre = sampled_.frames.at(std::size_t(frame));
  if (!(shutterFraction > 0.0) || count <= 1) return {centre};
  std::vector<CameraFrame> cameras;
  cameras.reserve(std::size_t(count));
  const double open = shutterFraction / path_.fps;
  for (int k = 0; k < count; ++k) {
    const double offset = open * ((k + 0.5) / count - 0.5);
    CameraFrame camera = at(centre.timeSeconds + offset);
    camera.frame = centre.frame;
    cameras.push_back(camera);
  }
  return cameras;
}

}  // namespace flypath::path
