#include "parse/path_loader.h"

#include <cmath>

#include <glm/geometric.hpp>

#include "spline/number_text.h"

namespace flypath::parse {

namespace {

using spline::numberText;

constexpr std::string_view kPathKeys[] = {"fps",    "duration", "frames", "curve",
                                          "timing", "easing",   "camera", "description"};
constexpr std::string_view kCurveKeys[] = {"type", "order", "knots", "points", "weights"};
constexpr std::string_view kCameraKeys[] = {"fov", "up", "look", "roll"};
// Section keys written at the top level by mistake.
constexpr std::string_view kNestedKeys[] = {"curve.type",   "curve.order",   "curve.knots",
                                            "curve.points", "curve.weights", "camera.fov",
                                            "camera.up",    "camera.look",   "camera.roll"};

// The curve, or nothing after recording its problems.
std::optional<path::PathCurve> parseCurve(YamlDocument& doc, const YAML::Node& node,
                                          path::CameraPathSource& source) {
  MapReader curve(doc, node, "curve", kCurveKeys);
  if (!curve.valid()) return std::nullopt;
  const std::optional<YAML::Node> typeNode = curve.require("type");
  const std::optional<YAML::Node> pointsNode = curve.require("points");
  std::optional<std::string> type;
  if (typeNode) type = readChoice(doc, *typeNode, "curve.type", {"bezier", "bspline", "nurbs"});
  std::optional<std::vector<glm::dvec3>> points;
  if (pointsNode) {
    source.curve = doc.locate(*pointsNode);
    points = readVec3List(doc, *pointsNode, "curve.points");
    if (points && points->empty()) {
      doc.error(*pointsNode, "curve.points is empty; a curve needs at least 2 control points");
      points.reset();
    }
  }
  if (!type) return std::nullopt;
  const int pointCount = points ? static_cast<int>(points->size()) : -1;

  // Keys that only some curve types take.
  if (*type != "nurbs" && curve.has("weights"))
    doc.error(curve.get("weights"),
              "curve.weights is only for type 'nurbs' (this curve is '" + *type + "')");
  if (*type == "bezier" && curve.has("knots"))
    doc.error(curve.get("knots"),
              "curve.knots is not for type 'bezier': a Bezier curve has no "
              "knots (use type 'bspline' for a knot vector)");

  if (*type == "bezier") {
    if (curve.has("order")) {
      const std::optional<int> order = readInteger(doc, curve.get("order"), "curve.order");
      if (order && points && *order != pointCount)
        doc.error(curve.get("order"),
                  "curve.order " + std::to_string(*order) + " does not match the " +
                      std::to_string(pointCount) +
                      " points of the Bezier curve; a Bezier curve's order is its number of "
                      "points (degree = points - 1), so leave 'order' out or set it to " +
                      std::to_string(pointCount));
    }
    if (!points) return std::nullopt;
    if (points->size() < 2) {
      doc.error(*pointsNode, "a Bezier curve needs at least 2 control points, got 1");
      return std::nullopt;
    }
    return path::PathCurve(spline::BezierCurve{*points});
  }

  // B-spline or NURBS.
  std::optional<int> order = 4;
  const YAML::Node orderNode = curve.get("order");
  if (orderNode.IsDefined()) order = readInteger(doc, orderNode, "curve.order");
  const YAML::Node orderAt = orderNode.IsDefined() ? orderNode : curve.node();
  if (order && points) {
    if (auto problem = spline::orderProblem(pointCount, *order)) {
      doc.error(orderAt, "curve." + *problem +
                             (orderNode.IsDefined() ? "" : " (4 is the default; set curve.order)"));
      order.reset();
    } else if (*order == 1 && pointCount > 1) {
      doc.error(orderAt,
                "curve.order 1 makes a piecewise constant curve that jumps from point "
                "to point; a camera path needs order 2 (linear) or more");
      order.reset();
    }
  }

  std::optional<spline::KnotVector> knots;
  const YAML::Node knotsNode = curve.get("knots");
  if (!knotsNode.IsDefined()) {
    if (order && points) knots = spline::standardKnots(pointCount, *order);
  } else if (knotsNode.IsScalar()) {
    const std::optional<std::string> kind =
        readChoice(doc, knotsNode, "curve.knots", {"standard", "uniform"});
    if (kind && order && points)
      knots = *kind == "standard" ? spline::standardKnots(pointCount, *order)
                                  : spline::uniformKnots(pointCount, *order);
  } else if (knotsNode.IsSequence()) {
    knots = readNumberList(doc, knotsNode, "curve.knots");
    if (knots && order && points) {
      if (auto problem = spline::knotVectorProblem(*knots, pointCount, *order)) {
        doc.error(knotsNode, "curve.knots: " + *problem);
        knots.reset();
      }
    }
  } else {
    doc.error(knotsNode,
              "curve.knots must be 'standard', 'uniform' or a list of L+m+1 non-decreasing "
              "numbers");
  }

  std::optional<std::vector<double>> weights;
  if (*type == "nurbs") {
    if (const std::optional<YAML::Node> weightsNode = curve.require("weights")) {
      weights = readNumberList(doc, *weightsNode, "curve.weights");
      if (weights) {
        for (size_t k = 0; k < weights->size(); ++k)
          if (!((*weights)[k] > 0.0)) {
            doc.error((*weightsNode)[k], "curve.weights[" + std::to_string(k) + "] is " +
                                             numberText((*weights)[k]) +
                                             "; weights must be greater than 0");
            weights.reset();
            break;
          }
      }
      if (weights && points && weights->size() != points->size()) {
        doc.error(*weightsNode, "curve.weights has " + std::to_string(weights->size()) +
                                    " values for " + std::to_string(points->size()) +
                                    " control points; give one weight per point");
        weights.reset();
      }
    }
    if (!weights) return std::nullopt;
  }
  if (order && knots && knotsNode.IsDefined() && knotsNode.IsSequence()) {
    // A camera path must be continuous: a knot repeated m times inside the domain breaks the
    // curve there and the camera would jump.
    const spline::ParamRange domain = spline::bsplineDomain(*knots, *order);
    for (size_t k = 0; k < knots->size();) {
      size_t next = k;
      while (next < knots->size() && (*knots)[next] == (*knots)[k]) ++next;
      const double value = (*knots)[k];
      if (value > domain.begin && value < domain.end && next - k >= static_cast<size_t>(*order)) {
        doc.error(knotsNode[k], "curve.knots: knot value " + numberText(value) + " appears " +
                                    std::to_string(next - k) +
                                    " times inside the domain, which breaks the curve; a "
                                    "camera path must be continuous, so an interior knot may "
                                    "repeat at most m-1 = " +
                                    std::to_string(*order - 1) + " times");
        knots.reset();
        break;
      }
      k = next;
    }
  }
  if (!order || !knots || !points) return std::nullopt;
  if (*type == "nurbs")
    return path::PathCurve(spline::NurbsCurve{*order, *knots, *points, *weights});
  return path::PathCurve(spline::BSplineCurve{*order, *knots, *points});
}

void parseCamera(YamlDocument& doc, const YAML::Node& node, path::CameraSettings& camera,
                 path::CameraPathSource& source) {
  MapReader reader(doc, node, "camera", kCameraKeys);
  if (!reader.valid()) return;
  if (reader.has("fov")) {
    const YAML::Node fovNode = reader.get("fov");
    if (const auto fov = readNumber(doc, fovNode, "camera.fov")) {
      if (*fov > 0.0 && *fov < 180.0)
        camera.fovYDegrees = *fov;
      else
        doc.error(fovNode, "camera.fov " + numberText(*fov) +
                               " is out of range; the vertical field of view must be between 0 "
                               "and 180 degrees, exclusive");
    }
  }
  if (reader.has("up")) {
    const YAML::Node upNode = reader.get("up");
    if (const auto up = readVec3(doc, upNode, "camera.up")) {
      if (glm::length(*up) > 0.0)
        camera.worldUp = glm::normalize(*up);
      else
        doc.error(upNode,
                  "camera.up is the zero vector; give the world's up direction, e.g. "
                  "[0, 0, 1]");
    }
  }
  if (reader.has("roll")) {
    if (const auto roll = readNumber(doc, reader.get("roll"), "camera.roll"))
      camera.rollDegrees = *roll;
  }
  if (reader.has("look")) {
    const YAML::Node look = reader.get("look");
    if (look.IsScalar()) {
      readChoice(doc, look, "camera.look", {"velocity"});
    } else if (look.IsMap()) {
      MapReader lookReader(doc, look, "camera.look", {"at"});
      if (const std::optional<YAML::Node> at = lookReader.require("at")) {
        source.lookAt = doc.locate(*at);
        camera.lookAt = readVec3(doc, *at, "camera.look.at");
      }
    } else {
      doc.error(look, "camera.look must be 'velocity' or {at: [x, y, z]}");
    }
  }
}

}  // namespace

path::CameraPath loadCameraPath(const std::string& file) {
  YamlDocument doc = YamlDocument::load(file);
  return parseCameraPath(doc);
}

path::CameraPath parseCameraPath(YamlDocument& doc) {
  path::CameraPathSource source;
  source.file = SourceLoc{doc.fileName(), 0, 0};
  source.curve = source.lookAt = doc.locate(doc.root());
  MapReader top(doc, doc.root(), "the path", kPathKeys, kNestedKeys);
  if (!top.valid()) doc.throwIfErrors();

  std::optional<double> fps;
  if (const std::optional<YAML::Node> fpsNode = top.require("fps")) {
    fps = readNumber(doc, *fpsNode, "fps");
    if (fps && !(*fps > 0.0 && *fps <= 10000.0)) {
      doc.error(*fpsNode, "fps " + numberText(*fps) +
                              " is out of range; frames per second must be greater than 0 (and "
                              "at most 10000)");
      fps.reset();
    }
  }

  // The length of the sequence: duration in seconds or a frame count, not both.
  std::optional<int> frameCount;
  const bool hasDuration = top.has("duration");
  const bool hasFrames = top.has("frames");
  if (hasDuration && hasFrames) {
    doc.error(top.get("frames"),
              "give either 'duration' (seconds) or 'frames' (a frame count), not both");
  } else if (hasDuration) {
    const YAML::Node node = top.get("duration");
    const std::optional<double> duration = readNumber(doc, node, "duration");
    if (duration && !(*duration > 0.0))
      doc.error(node, "duration " + numberText(*duration) + " must be greater than 0 seconds");
    else if (duration && fps) {
      // Frames 0 ... n at f / fps, the last at the end: the duration rounds to whole frames.
      const double intervals = std::round(*duration * *fps);
      if (intervals + 1 > kMaxFrameCount)
        doc.error(node, "duration " + numberText(*duration) + " at " + numberText(*fps) +
                            " fps is more than " + std::to_string(kMaxFrameCount) + " frames");
      else if (intervals < 1)
        doc.error(node, "duration " + numberText(*duration) + " is shorter than one frame at " +
                            numberText(*fps) + " fps");
      else
        frameCount = static_cast<int>(intervals) + 1;
    }
  } else if (hasFrames) {
    const YAML::Node node = top.get("frames");
    const std::optional<int> frames = readInteger(doc, node, "frames");
    if (frames && (*frames < 2 || *frames > kMaxFrameCount))
      doc.error(node, "frames " + std::to_string(*frames) + " is out of range; a path has 2 to " +
                          std::to_string(kMaxFrameCount) + " frames");
    else if (frames)
      frameCount = *frames;
  } else {
    doc.error(doc.root(), "missing key 'duration' (seconds) or 'frames' (a frame count)");
  }

  std::optional<path::PathCurve> curve;
  if (const std::optional<YAML::Node> curveNode = top.require("curve"))
    curve = parseCurve(doc, *curveNode, source);

  path::Timing timing = path::Timing::ArcLength;
  if (top.has("timing")) {
    if (const auto name = readChoice(doc, top.get("timing"), "timing", {"arclength", "parameter"}))
      timing = *name == "parameter" ? path::Timing::Parameter : path::Timing::ArcLength;
  }
  path::Easing easing = path::Easing::None;
  if (top.has("easing")) {
    if (const auto name =
            readChoice(doc, top.get("easing"), "easing", {"none", "in", "out", "in_out"}))
      easing = *name == "in"       ? path::Easing::In
               : *name == "out"    ? path::Easing::Out
               : *name == "in_out" ? path::Easing::InOut
                                   : path::Easing::None;
  }
  if (top.has("description")) readString(doc, top.get("description"), "description");

  path::CameraSettings camera;
  if (top.has("camera")) parseCamera(doc, top.get("camera"), camera, source);

  doc.throwIfErrors();
  if (!curve || !fps || !frameCount)  // every reader that gives nothing records why
    throw Error(doc.locate(doc.root()), "the path is incomplete");
  path::CameraPath result{*curve, *fps, *frameCount, timing, easing, camera, source};
  return result;
}

}  // namespace flypath::parse
