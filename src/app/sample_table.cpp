#include "app/sample_table.h"

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <nlohmann/json.hpp>

namespace flypath::app {

void writeSampleCsv(std::ostream& out, const path::SampledPath& sampled) {
  out << kSampleCsvHeader << '\n';
  for (const path::CameraFrame& f : sampled.frames)
    fmt::print(out,
               "{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},"
               "{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}\n",
               f.frame, f.timeSeconds, f.t, f.s, f.position.x, f.position.y, f.position.z, f.gaze.x,
               f.gaze.y, f.gaze.z, f.up.x, f.up.y, f.up.z, f.speed, f.fovYDegrees);
}

void writeSampleJson(std::ostream& out, const path::SampledPath& sampled,
                     const path::CameraPath& path, const std::string& pathFile) {
  const path::PathSummary& s = sampled.summary;
  nlohmann::ordered_json json;
  json["path"] = pathFile;
  json["summary"] = {
      {"curve", path::curveTypeName(path.curve.type())},
      {"order", path.curve.order()},
      {"control_points", path.curve.controlPoints().size()},
      {"timing", path::timingName(path.timing)},
      {"easing", path::easingName(path.easing)},
      {"length", s.length},
      {"duration", s.durationSeconds},
      {"fps", s.fps},
      {"frame_count", s.frameCount},
      {"min_speed", s.minSpeed},
      {"max_speed", s.maxSpeed},
      {"closed", path.closed()},
      {"fov", sampled.frames.front().fovYDegrees},
      {"fov_min", s.minFovYDegrees},
      {"fov_max", s.maxFovYDegrees},
      {"waypoints", path.travel.waypoints.size()},
      {"velocity_fallback_frames", s.velocityFallbackFrames},
      {"near_vertical_frames", s.nearVerticalFrames},
      {"gaze_jump_frames", s.gazeJumpFrames},
      {"target_reached_frames", s.targetReachedFrames},
  };
  nlohmann::ordered_json frames = nlohmann::ordered_json::array();
  for (const path::CameraFrame& f : sampled.frames) {
    nlohmann::ordered_json frame = {{"frame", f.frame},
                                    {"time", f.timeSeconds},
                                    {"t", f.t},
                                    {"s", f.s},
                                    {"x", f.position.x},
                                    {"y", f.position.y},
                                    {"z", f.position.z},
                                    {"gx", f.gaze.x},
                                    {"gy", f.gaze.y},
                                    {"gz", f.gaze.z},
                                    {"ux", f.up.x},
                                    {"uy", f.up.y},
                                    {"uz", f.up.z},
                                    {"speed", f.speed},
                                    {"fov", f.fovYDegrees},
                                    {"roll", f.rollDegrees}};
    if (f.apertureRadius > 0.0 || f.focusDistance > 0.0) {
      frame["aperture"] = f.apertureRadius;
      frame["focus"] = f.focusDistance;
    }
    if (f.target) {
      frame["tx"] = f.target->x;
      frame["ty"] = f.target->y;
      frame["tz"] = f.target->z;
    }
    frames.push_back(std::move(frame));
  }
  json["frames"] = std::move(frames);
  // nlohmann writes doubles in the shortest form that reads back exactly.
  out << json.dump(1) << '\n';
}

std::string frameList(const std::vector<int>& frames, size_t maxItems) {
  std::string text;
  size_t items = 0;
  for (size_t i = 0; i < frames.size();) {
    size_t j = i;
    while (j + 1 < frames.size() && frames[j + 1] == frames[j] + 1) ++j;
    if (items == maxItems) {
      text += ", ...";
      break;
    }
    if (!text.empty()) text += ", ";
    text += j > i ? fmt::format("{}-{}", frames[i], frames[j]) : fmt::format("{}", frames[i]);
    ++items;
    i = j + 1;
  }
  return text.empty() ? "none" : text;
}

std::string describeSummary(const path::SampledPath& sampled, const path::CameraPath& path,
                            const std::string& pathFile) {
  const path::PathSummary& s = sampled.summary;
  std::string text;
  text += fmt::format("{}: ok\n", pathFile);
  text += fmt::format(
      "  curve      {}, order {}, {} control points, parameter domain [{:g}, {:g}]\n",
      path::curveTypeName(path.curve.type()), path.curve.order(), path.curve.controlPoints().size(),
      path.curve.domain().begin, path.curve.domain().end);
  if (!path.travel.waypoints.empty())
    text += fmt::format("  waypoints  {}{}\n", path.travel.waypoints.size(),
                        path.travel.keys ? ", timed" : "");
  if (path.closed()) text += "  loop       closed (the frame after the last is frame 0)\n";
  text += fmt::format("  length     {:.6g} units\n", s.length);
  text += fmt::format("  timing     {}, easing {}\n", path::timingName(path.timing),
                      path::easingName(path.easing));
  text += fmt::format("  frames     {} (0-{}) at {:g} fps, duration {:.6g} s\n", s.frameCount,
                      s.frameCount - 1, s.fps, s.durationSeconds);
  text += fmt::format("  speed      {:.6g} to {:.6g} units/s\n", s.minSpeed, s.maxSpeed);
  const auto range = [](const path::Track& track) {
    return track.animated() ? fmt::format("{:g} to {:g} ({} keys)", track.minValue(),
                                          track.maxValue(), track.keys().size())
                            : fmt::format("{:g}", track.minValue());
  };
  text += fmt::format("  camera     fov {} deg, {}, roll {} deg\n", range(path.camera.fovYDegrees),
                      path.camera.target ? std::string("looking at a moving target")
                      : path.camera.lookAt
                          ? fmt::format("looking at [{:g}, {:g}, {:g}]", path.camera.lookAt->x,
                                        path.camera.lookAt->y, path.camera.lookAt->z)
                          : std::string("looking along the velocity"),
                      range(path.camera.rollDegrees));
  if (path.camera.apertureRadius.maxValue() > 0.0)
    text += fmt::format(
        "  lens       aperture {} units, focus {}\n", range(path.camera.apertureRadius),
        path.camera.focusDistance ? range(*path.camera.focusDistance) + " units"
        : path.camera.focusAt     ? fmt::format("at [{:g}, {:g}, {:g}]", path.camera.focusAt->x,
                                                path.camera.focusAt->y, path.camera.focusAt->z)
                                  : std::string("on the look-at point"));
  text += fmt::format("  fallbacks  vanishing velocity: {}; near-vertical gaze: {}\n",
                      frameList(s.velocityFallbackFrames), frameList(s.nearVerticalFrames));
  text += fmt::format("  gaze jumps {} (turns of more than {:g} degrees in one frame)\n",
                      frameList(s.gazeJumpFrames), path::kGazeJumpDegrees);
  return text;
}

}  // namespace flypath::app
