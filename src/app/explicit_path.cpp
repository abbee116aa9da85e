#include "app/explicit_path.h"

#include <fmt/format.h>

#include "spline/number_text.h"

namespace flypath::app {

namespace {

using spline::numberText;

std::string vec(const glm::dvec3& v) {
  return "[" + numberText(v.x) + ", " + numberText(v.y) + ", " + numberText(v.z) + "]";
}

std::string list(const std::vector<double>& values) {
  std::string text = "[";
  for (size_t k = 0; k < values.size(); ++k) text += (k ? ", " : "") + numberText(values[k]);
  return text + "]";
}

// The curve mapping, each line indented by `indent`.
std::string curveYaml(const path::PathCurve& curve, const path::CurveTravel& travel,
                      const std::string& indent) {
  const bool rational = curve.type() == path::CurveType::Nurbs;
  std::vector<double> knots = curve.knots();
  if (curve.type() == path::CurveType::Bezier) {
    knots.assign(static_cast<size_t>(curve.order()), 0.0);
    knots.insert(knots.end(), static_cast<size_t>(curve.order()), 1.0);
  }
  std::string text;
  text += indent + "type: " + (rational ? "nurbs" : "bspline") + "\n";
  text += indent + "order: " + std::to_string(curve.order()) + "\n";
  text += indent + "knots: " + list(knots) + "\n";
  text += indent + "points:\n";
  for (const glm::dvec3& p : curve.controlPoints()) text += indent + "  - " + vec(p) + "\n";
  if (rational) text += indent + "weights: " + list(curve.weights()) + "\n";
  if (travel.closed) text += indent + "closed: true\n";
  if (travel.keys) {
    std::vector<double> params, times;
    for (const path::Waypoint& w : travel.waypoints) {
      params.push_back(w.t);
      times.push_back(w.timeSeconds.value_or(0.0));
    }
    if (travel.closed) times.push_back(travel.keys->xs().back());
    text += indent + "waypoint_params: " + list(params) + "\n";
    text += indent + "times: " + list(times) + "\n";
  }
  return text;
}

std::string trackYaml(const path::Track& track) {
  if (track.keys().size() == 1) return numberText(track.keys().front().value);
  std::string text = "[";
  for (size_t k = 0; k < track.keys().size(); ++k) {
    const path::TrackKey& key = track.keys()[k];
    text += fmt::format("{}{{time: {}, value: {}, ease: {}}}", k ? ", " : "",
                        numberText(key.timeSeconds), numberText(key.value),
                        path::keyEaseName(key.ease));
  }
  return text + "]";
}

}  // namespace

std::string explicitPathYaml(const path::CameraPath& path, const std::string& pathFile) {
  std::string text;
  text += "# " + pathFile + " with its curve written out explicitly (flypath sample --curve):\n";
  text += "# the same frames; edit the control points by hand or load the curve elsewhere.\n";
  text += "fps: " + numberText(path.fps) + "\n";
  text += "frames: " + std::to_string(path.frameCount) + "\n";
  text += "curve:\n" + curveYaml(path.curve, path.travel, "  ");
  text += std::string("timing: ") + path::timingName(path.timing) + "\n";
  if (path.easing != path::Easing::None)
    text += std::string("easing: ") + path::easingName(path.easing) + "\n";
  text += "camera:\n";
  text += "  fov: " + trackYaml(path.camera.fovYDegrees) + "\n";
  text += "  up: " + vec(path.camera.worldUp) + "\n";
  text += "  roll: " + trackYaml(path.camera.rollDegrees) + "\n";
  if (path.camera.target) {
    text += "  look:\n    curve:\n" +
            curveYaml(path.camera.target->curve, path.camera.target->travel, "      ");
  } else if (path.camera.lookAt) {
    text += "  look: {at: " + vec(*path.camera.lookAt) + "}\n";
  } else {
    text += "  look: velocity\n";
  }
  if (path.camera.apertureRadius.animated() || path.camera.apertureRadius.maxValue() != 0.0)
    text += "  aperture: " + trackYaml(path.camera.apertureRadius) + "\n";
  if (path.camera.focusDistance)
    text += "  focus: " + trackYaml(*path.camera.focusDistance) + "\n";
  else if (path.camera.focusAt)
    text += "  focus: {at: " + vec(*path.camera.focusAt) + "}\n";
  return text;
}

}  // namespace flypath::app
