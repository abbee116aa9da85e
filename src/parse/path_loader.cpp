#include "parse/path_loader.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>

#include <glm/geometric.hpp>

#include "spline/circular_arc.h"
#include "spline/interpolation.h"
#include "spline/number_text.h"

namespace flypath::parse {

namespace {

using spline::numberText;

constexpr std::string_view kPathKeys[] = {"fps",    "duration", "frames", "curve",
                                          "timing", "easing",   "camera", "description"};
constexpr std::string_view kCameraKeys[] = {"fov", "up", "look", "roll", "aperture", "focus"};
// Section keys written at the top level by mistake.
constexpr std::string_view kNestedKeys[] = {
    "curve.type",    "curve.order",  "curve.knots",     "curve.points",
    "curve.weights", "curve.times",  "curve.closed",    "curve.tangents",
    "curve.center",  "curve.radius", "camera.fov",      "camera.up",
    "camera.look",   "camera.roll",  "camera.aperture", "camera.focus"};

// Every key any curve type takes; each type's entry below says which are its own.
constexpr std::string_view kAllCurveKeys[] = {
    "type",     "order",          "knots",  "points", "weights", "closed", "parameterization",
    "tangents", "times",          "center", "radius", "axis",    "turns",  "start_angle",
    "climb",    "waypoint_params"};

// A curve as read, before timing: the curve, whether it loops, the points it passes through,
// and the times at them when given.
struct ParsedCurve {
  explicit ParsedCurve(path::PathCurve c) : curve(std::move(c)) {}
  path::PathCurve curve;
  bool closed = false;
  std::vector<path::Waypoint> waypoints;
  std::optional<std::vector<double>> times;
  YAML::Node timesNode;
};

// What a curve type's parser reads from: the mapping and the document.
struct CurveInput {
  YamlDocument& doc;
  const MapReader& reader;
  const std::string& type;
  SourceLoc& pointsLoc;  // receives where the points are (for later semantic errors)
  std::string key(std::string_view name) const { return reader.keyName(name); }
  YAML::Node get(std::string_view name) const { return reader.get(name); }
  bool has(std::string_view name) const { return reader.has(name); }
};

// The control points or waypoints, or nothing after recording why.
std::optional<std::vector<glm::dvec3>> readPoints(const CurveInput& in) {
  const std::optional<YAML::Node> node = in.reader.require("points");
  if (!node) return std::nullopt;
  in.pointsLoc = in.doc.locate(*node);
  std::optional<std::vector<glm::dvec3>> points = readVec3List(in.doc, *node, in.key("points"));
  if (points && points->empty()) {
    in.doc.error(*node, in.key("points") + " is empty; a curve needs at least 2 control points");
    points.reset();
  }
  return points;
}

std::optional<bool> readClosed(const CurveInput& in) {
  if (!in.has("closed")) return false;
  return readBool(in.doc, in.get("closed"), in.key("closed"));
}

std::optional<ParsedCurve> parseBezier(const CurveInput& in) {
  const std::optional<std::vector<glm::dvec3>> points = readPoints(in);
  const int pointCount = points ? static_cast<int>(points->size()) : -1;
  if (in.has("order")) {
    const std::optional<int> order = readInteger(in.doc, in.get("order"), in.key("order"));
    if (order && points && *order != pointCount)
      in.doc.error(in.get("order"),
                   in.key("order") + " " + std::to_string(*order) + " does not match the " +
                       std::to_string(pointCount) +
                       " points of the Bezier curve; a Bezier curve's order is its number of "
                       "points (degree = points - 1), so leave 'order' out or set it to " +
                       std::to_string(pointCount));
  }
  if (!points) return std::nullopt;
  if (points->size() < 2) {
    in.doc.error(in.get("points"), "a Bezier curve needs at least 2 control points, got 1");
    return std::nullopt;
  }
  return ParsedCurve(path::PathCurve(spline::BezierCurve{*points}));
}

// The order of a B-spline-like curve (default 4) checked against the control point count.
std::optional<int> readOrder(const CurveInput& in, int pointCount) {
  std::optional<int> order = 4;
  const YAML::Node orderNode = in.get("order");
  if (orderNode.IsDefined()) order = readInteger(in.doc, orderNode, in.key("order"));
  const YAML::Node orderAt = orderNode.IsDefined() ? orderNode : in.reader.node();
  if (order && pointCount >= 0) {
    if (auto problem = spline::orderProblem(pointCount, *order)) {
      in.doc.error(orderAt, in.key(*problem) + (orderNode.IsDefined() ? ""
                                                                      : " (4 is the default; set " +
                                                                            in.key("order") + ")"));
      order.reset();
    } else if (*order == 1 && pointCount > 1) {
      in.doc.error(orderAt, in.key("order") +
                                " 1 makes a piecewise constant curve that jumps from point "
                                "to point; a camera path needs order 2 (linear) or more");
      order.reset();
    }
  }
  return order;
}

// The knot vector of a B-spline-like curve over `pointCount` points (after any wrapping).
std::optional<spline::KnotVector> readKnots(const CurveInput& in, std::optional<int> order,
                                            int pointCount, bool closed) {
  const YAML::Node knotsNode = in.get("knots");
  if (!order || pointCount < 0) {
    if (knotsNode.IsDefined() && knotsNode.IsSequence())
      readNumberList(in.doc, knotsNode, in.key("knots"));
    return std::nullopt;
  }
  if (closed) {
    // A periodic curve: uniform knots over the wrapped points.
    if (knotsNode.IsDefined() && !(knotsNode.IsScalar() && knotsNode.Scalar() == "uniform")) {
      in.doc.error(knotsNode, in.key("knots") +
                                  " must be 'uniform' (or left out) for a closed curve: a "
                                  "periodic B-spline has uniform knots");
      return std::nullopt;
    }
    return spline::uniformKnots(pointCount, *order);
  }
  if (!knotsNode.IsDefined()) return spline::standardKnots(pointCount, *order);
  if (knotsNode.IsScalar()) {
    const std::optional<std::string> kind =
        readChoice(in.doc, knotsNode, in.key("knots"), {"standard", "uniform"});
    if (!kind) return std::nullopt;
    return *kind == "standard" ? spline::standardKnots(pointCount, *order)
                               : spline::uniformKnots(pointCount, *order);
  }
  if (!knotsNode.IsSequence()) {
    in.doc.error(knotsNode, in.key("knots") +
                                " must be 'standard', 'uniform' or a list of L+m+1 "
                                "non-decreasing numbers");
    return std::nullopt;
  }
  std::optional<spline::KnotVector> knots = readNumberList(in.doc, knotsNode, in.key("knots"));
  if (!knots) return std::nullopt;
  if (auto problem = spline::knotVectorProblem(*knots, pointCount, *order)) {
    in.doc.error(knotsNode, in.key("knots") + ": " + *problem);
    return std::nullopt;
  }
  // A camera path must be continuous: a knot repeated m times inside the domain breaks the
  // curve there and the camera would jump.
  const spline::ParamRange domain = spline::bsplineDomain(*knots, *order);
  for (size_t k = 0; k < knots->size();) {
    size_t next = k;
    while (next < knots->size() && (*knots)[next] == (*knots)[k]) ++next;
    const double value = (*knots)[k];
    if (value > domain.begin && value < domain.end && next - k >= static_cast<size_t>(*order)) {
      in.doc.error(knotsNode[k], in.key("knots") + ": knot value " + numberText(value) +
                                     " appears " + std::to_string(next - k) +
                                     " times inside the domain, which breaks the curve; a "
                                     "camera path must be continuous, so an interior knot may "
                                     "repeat at most m-1 = " +
                                     std::to_string(*order - 1) + " times");
      return std::nullopt;
    }
    k = next;
  }
  return knots;
}

std::optional<std::vector<double>> readWeights(const CurveInput& in, int pointCount) {
  const std::optional<YAML::Node> node = in.reader.require("weights");
  if (!node) return std::nullopt;
  std::optional<std::vector<double>> weights = readNumberList(in.doc, *node, in.key("weights"));
  if (!weights) return std::nullopt;
  for (size_t k = 0; k < weights->size(); ++k)
    if (!((*weights)[k] > 0.0)) {
      in.doc.error((*node)[k], in.key("weights") + "[" + std::to_string(k) + "] is " +
                                   numberText((*weights)[k]) + "; weights must be greater than 0");
      return std::nullopt;
    }
  if (pointCount >= 0 && static_cast<int>(weights->size()) != pointCount) {
    in.doc.error(*node, in.key("weights") + " has " + std::to_string(weights->size()) +
                            " values for " + std::to_string(pointCount) +
                            " control points; give one weight per point");
    return std::nullopt;
  }
  return weights;
}

// bspline and nurbs: control points, order, knots, weights. `closed` wraps the first m-1
// points (and weights) after the last and takes uniform knots: a periodic curve; with an
// explicit knot list instead, the curve as given must end where it starts (the form `sample
// --curve` writes loops in). `waypoint_params` names parameters the camera passes at `times`.
std::optional<ParsedCurve> parseBSplineLike(const CurveInput& in) {
  const bool rational = in.type == "nurbs";
  std::optional<std::vector<glm::dvec3>> points = readPoints(in);
  const std::optional<bool> closed = readClosed(in);
  const bool explicitKnots = in.has("knots") && in.get("knots").IsSequence();
  const int pointCount = points ? static_cast<int>(points->size()) : -1;
  const std::optional<int> order = readOrder(in, pointCount);
  std::optional<std::vector<double>> weights;
  if (rational) weights = readWeights(in, pointCount);
  if (closed && *closed && order && points && !explicitKnots) {
    if (pointCount < 3) {
      in.doc.error(in.get("points"), "a closed curve needs at least 3 control points, got " +
                                         std::to_string(pointCount));
      return std::nullopt;
    }
    for (int i = 0; i < *order - 1; ++i) {
      points->push_back((*points)[static_cast<size_t>(i % pointCount)]);
      if (weights) weights->push_back((*weights)[static_cast<size_t>(i % pointCount)]);
    }
  }
  const int wrappedCount = points ? static_cast<int>(points->size()) : -1;
  const std::optional<spline::KnotVector> knots =
      readKnots(in, order, wrappedCount, closed.value_or(false) && !explicitKnots);
  std::optional<std::vector<double>> params;
  if (in.has("waypoint_params"))
    params = readNumberList(in.doc, in.get("waypoint_params"), in.key("waypoint_params"));
  std::optional<std::vector<double>> times;
  if (in.has("times")) times = readNumberList(in.doc, in.get("times"), in.key("times"));
  if (!order || !knots || !points || !closed || (rational && !weights)) return std::nullopt;
  ParsedCurve parsed(rational
                         ? path::PathCurve(spline::NurbsCurve{*order, *knots, *points, *weights})
                         : path::PathCurve(spline::BSplineCurve{*order, *knots, *points}));
  parsed.closed = *closed;
  const spline::ParamRange domain = parsed.curve.domain();
  if (*closed && explicitKnots) {
    const glm::dvec3 start = parsed.curve.evaluate(domain.begin, 0).position;
    const glm::dvec3 end = parsed.curve.evaluate(domain.end, 0).position;
    double extent = 0.0;
    for (const glm::dvec3& p : *points) extent = std::max(extent, glm::length(p - points->front()));
    if (!(glm::length(end - start) <= 1e-9 * std::max(extent, 1.0))) {
      in.doc.error(in.get("closed"), in.key("closed") +
                                         " with explicit knots: the curve must end where it "
                                         "starts, but it starts at [" +
                                         numberText(start.x) + ", " + numberText(start.y) + ", " +
                                         numberText(start.z) + "] and ends at [" +
                                         numberText(end.x) + ", " + numberText(end.y) + ", " +
                                         numberText(end.z) + "]");
      return std::nullopt;
    }
  }
  if (params) {
    const YAML::Node node = in.get("waypoint_params");
    for (size_t k = 0; k < params->size(); ++k) {
      const double t = (*params)[k];
      const bool first = k == 0, last = k + 1 == params->size();
      if ((first && t != domain.begin) || (!first && !(t > (*params)[k - 1])) ||
          (last && !*closed && t != domain.end) || t > domain.end ||
          (last && *closed && !(t < domain.end))) {
        in.doc.error(node[k], in.key("waypoint_params") + "[" + std::to_string(k) + "] is " +
                                  numberText(t) +
                                  "; waypoint parameters increase from the start of the "
                                  "domain, " +
                                  numberText(domain.begin) +
                                  (*closed ? ", and stay before its end, " : ", to its end, ") +
                                  numberText(domain.end));
        return std::nullopt;
      }
      parsed.waypoints.push_back({parsed.curve.evaluate(t, 0).position, t, std::nullopt});
    }
  }
  if (times) {
    if (!params) {
      in.doc.error(in.get("times"), in.key("times") + " needs " + in.key("waypoint_params") +
                                        " on a '" + in.type +
                                        "' curve: the parameters the times belong to");
      return std::nullopt;
    }
    parsed.times = times;
    parsed.timesNode = in.get("times");
  }
  return parsed;
}

// interpolate: a curve through waypoints (spline::interpolate).
std::optional<ParsedCurve> parseInterpolate(const CurveInput& in) {
  using Where = spline::InterpolationProblem::Where;
  spline::InterpolationInput input;
  const std::optional<std::vector<glm::dvec3>> points = readPoints(in);
  const std::optional<bool> closed = readClosed(in);
  bool ok = points && closed;
  std::optional<int> order;
  if (in.has("order")) {
    order = readInteger(in.doc, in.get("order"), in.key("order"));
    ok = ok && order;
  }
  if (in.has("parameterization")) {
    const std::optional<std::string> name =
        readChoice(in.doc, in.get("parameterization"), in.key("parameterization"),
                   {"uniform", "chord", "centripetal"});
    ok = ok && name;
    if (name)
      input.parameterization = *name == "uniform" ? spline::Parameterization::Uniform
                               : *name == "chord" ? spline::Parameterization::Chord
                                                  : spline::Parameterization::Centripetal;
  }
  std::vector<YAML::Node> tangentNodes;
  if (in.has("tangents")) {
    const YAML::Node node = in.get("tangents");
    if (!node.IsMap()) {
      in.doc.error(node,
                   in.key("tangents") +
                       " must be a mapping from point index to a vector, e.g. {0: [1, 0, 0]}");
      ok = false;
    } else {
      std::vector<std::pair<int, std::pair<glm::dvec3, YAML::Node>>> tangents;
      for (const auto& entry : node) {
        const std::optional<int> index =
            readInteger(in.doc, entry.first, in.key("tangents") + " index");
        const std::optional<glm::dvec3> vector =
            readVec3(in.doc, entry.second, in.key("tangents") + "." + entry.first.Scalar());
        if (!index || !vector) {
          ok = false;
          continue;
        }
        tangents.push_back({*index, {*vector, entry.first}});
      }
      std::sort(tangents.begin(), tangents.end(),
                [](const auto& a, const auto& b) { return a.first < b.first; });
      for (const auto& [index, value] : tangents) {
        input.tangents.push_back({index, value.first});
        tangentNodes.push_back(value.second);
      }
    }
  }
  ParsedCurve parsed(path::PathCurve(spline::BezierCurve{{glm::dvec3(0.0), glm::dvec3(1.0)}}));
  if (in.has("times")) {
    parsed.timesNode = in.get("times");
    parsed.times = readNumberList(in.doc, parsed.timesNode, in.key("times"));
    ok = ok && parsed.times;
  }
  if (!ok) return std::nullopt;
  input.points = *points;
  input.closed = *closed;
  // Cubic by default, or as high as the waypoints allow (2 points make a line).
  const int conditions = static_cast<int>(input.points.size() + input.tangents.size());
  input.order = order ? *order : std::clamp(conditions, 2, 4);
  if (const std::optional<spline::InterpolationProblem> problem =
          spline::interpolationProblem(input)) {
    const YAML::Node at = problem->where == Where::Order && in.has("order") ? in.get("order")
                          : problem->where == Where::Order                  ? in.reader.node()
                          : problem->where == Where::Point   ? in.get("points")[problem->index]
                          : problem->where == Where::Tangent ? tangentNodes[problem->index]
                                                             : in.get("points");
    in.doc.error(at, in.key(problem->where == Where::Order     ? "order"
                            : problem->where == Where::Tangent ? "tangents"
                                                               : "points") +
                         ": " + problem->message);
    return std::nullopt;
  }
  const spline::Interpolant interpolant = spline::interpolate(input);
  parsed.curve = path::PathCurve(interpolant.curve);
  parsed.closed = input.closed;
  for (size_t k = 0; k < input.points.size(); ++k)
    parsed.waypoints.push_back({input.points[k], interpolant.parameters[k], std::nullopt});
  return parsed;
}

// orbit: a circle (or helix) about an axis, as an exact rational curve.
std::optional<ParsedCurve> parseOrbit(const CurveInput& in) {
  const std::optional<YAML::Node> centerNode = in.reader.require("center");
  const std::optional<YAML::Node> radiusNode = in.reader.require("radius");
  std::optional<glm::dvec3> center;
  if (centerNode) center = readVec3(in.doc, *centerNode, in.key("center"));
  if (centerNode) in.pointsLoc = in.doc.locate(*centerNode);
  std::optional<double> radius;
  if (radiusNode) {
    radius = readNumber(in.doc, *radiusNode, in.key("radius"));
    if (radius && !(*radius > 0.0)) {
      in.doc.error(*radiusNode,
                   in.key("radius") + " " + numberText(*radius) + " must be greater than 0");
      radius.reset();
    }
  }
  std::optional<glm::dvec3> axis = glm::dvec3(0, 0, 1);
  if (in.has("axis")) {
    axis = readVec3(in.doc, in.get("axis"), in.key("axis"));
    if (axis && !(glm::length(*axis) > 0.0)) {
      in.doc.error(in.get("axis"), in.key("axis") +
                                       " is the zero vector; give the direction "
                                       "the orbit turns about, e.g. [0, 0, 1]");
      axis.reset();
    }
  }
  std::optional<double> turns = 1.0;
  if (in.has("turns")) {
    turns = readNumber(in.doc, in.get("turns"), in.key("turns"));
    if (turns && (*turns == 0.0 || std::abs(*turns) > 1000.0)) {
      in.doc.error(in.get("turns"), in.key("turns") + " " + numberText(*turns) +
                                        " is out of range; give a non-zero number of turns "
                                        "(negative turns clockwise), at most 1000");
      turns.reset();
    }
  }
  std::optional<double> startAngle = 0.0;
  if (in.has("start_angle"))
    startAngle = readNumber(in.doc, in.get("start_angle"), in.key("start_angle"));
  std::optional<double> climb = 0.0;
  if (in.has("climb")) climb = readNumber(in.doc, in.get("climb"), in.key("climb"));
  if (!center || !radius || !axis || !turns || !startAngle || !climb) return std::nullopt;

  // The orbit's plane: angle 0 along world x projected onto it (world y where the axis is
  // x), angle 90 degrees along axis x that.
  const glm::dvec3 a = glm::normalize(*axis);
  glm::dvec3 reference = std::abs(a.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  const glm::dvec3 xAxis = glm::normalize(reference - glm::dot(reference, a) * a);
  const glm::dvec3 yAxis = glm::cross(a, xAxis);
  const double start = *startAngle * std::numbers::pi / 180.0;
  const double end = start + *turns * 2.0 * std::numbers::pi;
  // Quarter circles are exact; a climbing orbit takes eighths, which keep the helix's height
  // error small (README).
  const double maxArc = (*climb == 0.0 ? 0.5 : 0.25) * std::numbers::pi;
  ParsedCurve parsed(path::PathCurve(
      spline::circularArc({*center, xAxis, yAxis}, *radius, start, end, maxArc, *climb)));
  parsed.closed = *climb == 0.0 && *turns == std::round(*turns);
  return parsed;
}

using CurveParser = std::optional<ParsedCurve> (*)(const CurveInput&);

// One entry per curve type: its name, its keys and its parser. Keys of other types are
// errors naming the type they belong to.
struct CurveTypeEntry {
  std::string_view name;
  std::initializer_list<std::string_view> keys;
  CurveParser parse;
};

const CurveTypeEntry kCurveTypes[] = {
    {"bezier", {"type", "order", "points"}, parseBezier},
    {"bspline",
     {"type", "order", "knots", "points", "closed", "waypoint_params", "times"},
     parseBSplineLike},
    {"nurbs",
     {"type", "order", "knots", "points", "weights", "closed", "waypoint_params", "times"},
     parseBSplineLike},
    {"interpolate",
     {"type", "order", "points", "parameterization", "closed", "tangents", "times"},
     parseInterpolate},
    {"orbit", {"type", "center", "radius", "axis", "turns", "start_angle", "climb"}, parseOrbit},
};

std::vector<std::string_view> curveTypeNames() {
  std::vector<std::string_view> names;
  for (const CurveTypeEntry& entry : kCurveTypes) names.push_back(entry.name);
  return names;
}

// The types whose keys include `key`, as "'nurbs'" or "'bspline', 'nurbs'".
std::string typesWithKey(std::string_view key) {
  std::vector<std::string_view> types;
  for (const CurveTypeEntry& entry : kCurveTypes)
    if (std::find(entry.keys.begin(), entry.keys.end(), key) != entry.keys.end())
      types.push_back(entry.name);
  return listChoices(KeyList(types.data(), types.size()));
}

// A curve mapping (`what`: "curve" or "camera.look.curve"), or nothing after recording its
// problems.
std::optional<ParsedCurve> parseCurve(YamlDocument& doc, const YAML::Node& node,
                                      const std::string& what, SourceLoc& pointsLoc) {
  MapReader reader(doc, node, what, kAllCurveKeys);
  if (!reader.valid()) return std::nullopt;
  const std::optional<YAML::Node> typeNode = reader.require("type");
  if (!typeNode) {
    if (reader.has("points")) readPoints({doc, reader, std::string(), pointsLoc});
    return std::nullopt;
  }
  const std::vector<std::string_view> names = curveTypeNames();
  const std::optional<std::string> type =
      readChoice(doc, *typeNode, reader.keyName("type"), KeyList(names.data(), names.size()));
  if (!type) {
    if (reader.has("points")) readPoints({doc, reader, std::string(), pointsLoc});
    return std::nullopt;
  }
  const CurveTypeEntry& entry =
      *std::find_if(std::begin(kCurveTypes), std::end(kCurveTypes),
                    [&](const CurveTypeEntry& e) { return e.name == *type; });
  // Keys of other curve types.
  for (const auto& item : node) {
    const std::string key = item.first.Scalar();
    if (std::find(entry.keys.begin(), entry.keys.end(), key) != entry.keys.end()) continue;
    if (std::find(std::begin(kAllCurveKeys), std::end(kAllCurveKeys), key) ==
        std::end(kAllCurveKeys))
      continue;  // an unknown key, which the reader reported
    if (key == "knots" && *type == "bezier")
      doc.error(item.second, reader.keyName("knots") +
                                 " is not for type 'bezier': a Bezier curve has no knots (use "
                                 "type 'bspline' for a knot vector)");
    else if (key == "weights")
      doc.error(item.second, reader.keyName("weights") +
                                 " is only for type 'nurbs' (this curve is '" + *type + "')");
    else
      doc.error(item.second, reader.keyName(key) + " is not a key of type '" + *type +
                                 "'; it is for type " + typesWithKey(key));
  }
  return entry.parse({doc, reader, *type, pointsLoc});
}

// The times at a curve's waypoints as the keys of its progress over time, checked: one per
// waypoint (closed: one more, the return to the start), the first 0, strictly increasing.
std::optional<spline::MonotoneCubic> timeKeys(YamlDocument& doc, const ParsedCurve& curve,
                                              const std::string& what, path::Timing timing) {
  const std::vector<double>& times = *curve.times;
  const size_t expected = curve.waypoints.size() + (curve.closed ? 1 : 0);
  if (times.size() != expected) {
    doc.error(curve.timesNode, what + " has " + std::to_string(times.size()) + " values for " +
                                   std::to_string(curve.waypoints.size()) +
                                   " waypoints; give one time per waypoint" +
                                   (curve.closed ? " and one more for the return to the start (" +
                                                       std::to_string(expected) + " in all)"
                                                 : std::string()));
    return std::nullopt;
  }
  if (times.front() != 0.0) {
    doc.error(curve.timesNode[0],
              what + "[0] is " + numberText(times.front()) + "; the first waypoint is at time 0");
    return std::nullopt;
  }
  for (size_t k = 1; k < times.size(); ++k)
    if (!(times[k] > times[k - 1])) {
      doc.error(curve.timesNode[k],
                what + "[" + std::to_string(k) + "] is " + numberText(times[k]) + ", not after " +
                    numberText(times[k - 1]) + "; times must increase from waypoint to waypoint");
      return std::nullopt;
    }
  const spline::ArcLengthTable arcLength = curve.curve.arcLengthTable();
  std::vector<double> progress;
  for (const path::Waypoint& waypoint : curve.waypoints)
    progress.push_back(timing == path::Timing::ArcLength ? arcLength.arcLengthAt(waypoint.t)
                                                         : waypoint.t);
  if (curve.closed)
    progress.push_back(timing == path::Timing::ArcLength ? arcLength.length()
                                                         : curve.curve.domain().end);
  return spline::MonotoneCubic(times, std::move(progress), curve.closed);
}

// The travel of a parsed curve: its loop flag, waypoints with their times, and time keys.
std::optional<path::CurveTravel> travelOf(YamlDocument& doc, const ParsedCurve& curve,
                                          const std::string& what, path::Timing timing) {
  path::CurveTravel travel;
  travel.closed = curve.closed;
  travel.waypoints = curve.waypoints;
  if (curve.times) {
    travel.keys = timeKeys(doc, curve, what, timing);
    if (!travel.keys) return std::nullopt;
    for (size_t k = 0; k < travel.waypoints.size(); ++k)
      travel.waypoints[k].timeSeconds = (*curve.times)[k];
  }
  return travel;
}

// A camera setting that is a number or keys over time: `value` or
// [{time: 0, value: 50}, {time: 3, value: 30, ease: in_out}]. `check` returns why a value is
// not allowed, or an empty string.
std::optional<path::Track> readTrack(YamlDocument& doc, const YAML::Node& node,
                                     const std::string& what,
                                     const std::function<std::string(double)>& check) {
  auto checked = [&](const YAML::Node& at, const std::string& name) -> std::optional<double> {
    const std::optional<double> value = readNumber(doc, at, name);
    if (!value) return std::nullopt;
    if (const std::string problem = check(*value); !problem.empty()) {
      doc.error(at, name + " " + numberText(*value) + " " + problem);
      return std::nullopt;
    }
    return value;
  };
  if (!node.IsSequence()) {
    if (node.IsMap()) {
      doc.error(node, what + " must be a number or a list of keys [{time: 0, value: ...}, ...]");
      return std::nullopt;
    }
    const std::optional<double> value = checked(node, what);
    if (!value) return std::nullopt;
    return path::Track(*value);
  }
  if (node.size() == 0) {
    doc.error(node, what + " has no keys; give a number or at least one {time, value}");
    return std::nullopt;
  }
  std::vector<path::TrackKey> keys;
  bool ok = true;
  for (size_t k = 0; k < node.size(); ++k) {
    const std::string name = what + "[" + std::to_string(k) + "]";
    MapReader key(doc, node[k], name, {"time", "value", "ease"});
    if (!key.valid()) {
      ok = false;
      continue;
    }
    const std::optional<YAML::Node> timeNode = key.require("time");
    const std::optional<YAML::Node> valueNode = key.require("value");
    std::optional<double> time;
    if (timeNode) {
      time = readNumber(doc, *timeNode, name + ".time");
      if (time && *time < 0.0) {
        doc.error(*timeNode, name + ".time " + numberText(*time) +
                                 " is before the path starts; "
                                 "key times are seconds >= 0");
        time.reset();
      } else if (time && !keys.empty() && !(*time > keys.back().timeSeconds)) {
        doc.error(*timeNode, name + ".time " + numberText(*time) +
                                 " is not after the previous "
                                 "key's " +
                                 numberText(keys.back().timeSeconds) + "; key times must increase");
        time.reset();
      }
    }
    std::optional<double> value;
    if (valueNode) value = checked(*valueNode, name + ".value");
    path::KeyEase ease = path::KeyEase::Smooth;
    if (key.has("ease")) {
      const std::optional<std::string> easeName = readChoice(
          doc, key.get("ease"), name + ".ease", {"smooth", "linear", "in", "out", "in_out"});
      if (!easeName)
        ok = false;
      else
        ease = *easeName == "linear"   ? path::KeyEase::Linear
               : *easeName == "in"     ? path::KeyEase::In
               : *easeName == "out"    ? path::KeyEase::Out
               : *easeName == "in_out" ? path::KeyEase::InOut
                                       : path::KeyEase::Smooth;
    }
    if (!time || !value) {
      ok = false;
      continue;
    }
    keys.push_back({*time, *value, ease});
  }
  if (!ok) return std::nullopt;
  return path::Track(std::move(keys));
}

// camera.aperture (the thin lens's radius, a number or keys) and camera.focus (a distance
// along the gaze, keys, or {at: [x, y, z]}); an open lens needs something to focus on.
void parseLens(YamlDocument& doc, const MapReader& reader, path::CameraSettings& camera,
               path::CameraPathSource& source) {
  std::optional<YAML::Node> apertureNode;
  if (reader.has("aperture")) {
    apertureNode = reader.get("aperture");
    source.focus = doc.locate(*apertureNode);
    const std::optional<path::Track> aperture =
        readTrack(doc, *apertureNode, "camera.aperture", [](double radius) {
          return radius >= 0.0 ? std::string()
                               : std::string(
                                     "is negative; the aperture is the lens radius in scene "
                                     "units, >= 0 (0: a pinhole camera, everything sharp)");
        });
    if (aperture) camera.apertureRadius = *aperture;
  }
  bool focusGiven = false;
  if (reader.has("focus")) {
    const YAML::Node focus = reader.get("focus");
    source.focus = doc.locate(focus);
    focusGiven = true;
    if (focus.IsMap()) {
      MapReader focusReader(doc, focus, "camera.focus", {"at"});
      // An unknown key is error enough; only an empty map misses 'at'.
      if (focusReader.has("at"))
        camera.focusAt = readVec3(doc, focusReader.get("at"), "camera.focus.at");
      else if (focus.size() == 0)
        focusReader.require("at");
    } else {
      camera.focusDistance = readTrack(doc, focus, "camera.focus", [](double distance) {
        return distance > 0.0 ? std::string()
                              : std::string(
                                    "is not in front of the camera; the focus distance is "
                                    "in scene units along the gaze, > 0");
      });
    }
  }
  const bool looksAtPoint =
      camera.lookAt || camera.target || (reader.has("look") && !reader.get("look").IsScalar());
  if (apertureNode && !focusGiven && !looksAtPoint && camera.apertureRadius.maxValue() > 0.0)
    doc.error(*apertureNode,
              "camera.aperture opens the lens but nothing says where it focuses; give "
              "camera.focus (a distance along the gaze, keys [{time, value}], or {at: [x, y, "
              "z]}), or a look-at point (camera.look) to focus on");
}

void parseCamera(YamlDocument& doc, const YAML::Node& node, path::CameraSettings& camera,
                 path::CameraPathSource& source, path::Timing timing) {
  MapReader reader(doc, node, "camera", kCameraKeys);
  if (!reader.valid()) return;
  if (reader.has("fov")) {
    const std::optional<path::Track> fov =
        readTrack(doc, reader.get("fov"), "camera.fov", [](double fov) {
          return fov > 0.0 && fov < 180.0
                     ? std::string()
                     : std::string(
                           "is out of range; the vertical field of view must be between "
                           "0 and 180 degrees, exclusive");
        });
    if (fov) camera.fovYDegrees = *fov;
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
    const std::optional<path::Track> roll =
        readTrack(doc, reader.get("roll"), "camera.roll", [](double) { return std::string(); });
    if (roll) camera.rollDegrees = *roll;
  }
  if (reader.has("look")) {
    const YAML::Node look = reader.get("look");
    if (look.IsScalar()) {
      readChoice(doc, look, "camera.look", {"velocity"});
    } else if (look.IsMap()) {
      MapReader lookReader(doc, look, "camera.look", {"at", "curve"});
      if (lookReader.has("at") && lookReader.has("curve")) {
        doc.error(lookReader.get("curve"),
                  "give camera.look either 'at' (a fixed point) or 'curve' (a moving target), "
                  "not both");
      } else if (lookReader.has("curve")) {
        SourceLoc targetLoc = doc.locate(lookReader.get("curve"));
        std::optional<ParsedCurve> target =
            parseCurve(doc, lookReader.get("curve"), "camera.look.curve", targetLoc);
        source.lookAt = doc.locate(lookReader.get("curve"));
        if (target) {
          const std::optional<path::CurveTravel> travel =
              travelOf(doc, *target, "camera.look.curve.times", timing);
          if (travel) camera.target = path::LookTarget{target->curve, *travel, source.lookAt};
        }
      } else if (const std::optional<YAML::Node> at = lookReader.require("at")) {
        source.lookAt = doc.locate(*at);
        camera.lookAt = readVec3(doc, *at, "camera.look.at");
      }
    } else {
      doc.error(look, "camera.look must be 'velocity', {at: [x, y, z]} or {curve: {...}}");
    }
  }
  parseLens(doc, reader, camera, source);
}

// The frame count from `duration` or `frames`, or from the last of the curve's times; a
// closed loop's frames stop one frame short of the end (which is frame 0 again).
std::optional<int> readFrameCount(YamlDocument& doc, const MapReader& top,
                                  std::optional<double> fps,
                                  const std::optional<ParsedCurve>& curve) {
  const bool closed = curve && curve->closed;
  const std::optional<double> timed = curve && curve->times && !curve->times->empty()
                                          ? std::optional(curve->times->back())
                                          : std::nullopt;
  const int extra = closed ? 0 : 1;  // frames = intervals + 1, or intervals for a loop
  const bool hasDuration = top.has("duration");
  const bool hasFrames = top.has("frames");
  std::optional<int> frameCount;
  if (hasDuration && hasFrames) {
    doc.error(top.get("frames"),
              "give either 'duration' (seconds) or 'frames' (a frame count), not both");
    return std::nullopt;
  }
  auto fromDuration = [&](double duration, const YAML::Node& node,
                          const std::string& what) -> std::optional<int> {
    const double intervals = std::round(duration * *fps);
    if (intervals + extra > kMaxFrameCount)
      doc.error(node, what + " " + numberText(duration) + " at " + numberText(*fps) +
                          " fps is more than " + std::to_string(kMaxFrameCount) + " frames");
    else if (intervals < 2 - extra || intervals < 1)
      doc.error(node, what + " " + numberText(duration) + " is shorter than " +
                          (closed ? "two frames" : "one frame") + " at " + numberText(*fps) +
                          " fps");
    else
      return static_cast<int>(intervals) + extra;
    return std::nullopt;
  };
  if (hasDuration) {
    const YAML::Node node = top.get("duration");
    const std::optional<double> duration = readNumber(doc, node, "duration");
    if (duration && !(*duration > 0.0))
      doc.error(node, "duration " + numberText(*duration) + " must be greater than 0 seconds");
    else if (duration && timed && std::abs(*duration - *timed) > 1e-9 * *timed)
      doc.error(node, "duration " + numberText(*duration) +
                          " does not agree with the last of "
                          "curve.times, " +
                          numberText(*timed) +
                          " s; leave duration out (it follows from the times) or make them agree");
    else if (duration && fps)
      frameCount = fromDuration(*duration, node, "duration");
  } else if (hasFrames) {
    const YAML::Node node = top.get("frames");
    const std::optional<int> frames = readInteger(doc, node, "frames");
    if (frames && (*frames < 2 || *frames > kMaxFrameCount)) {
      doc.error(node, "frames " + std::to_string(*frames) + " is out of range; a path has 2 to " +
                          std::to_string(kMaxFrameCount) + " frames");
    } else if (frames && timed && fps) {
      const double intervals = std::round(*timed * *fps);
      if (*frames != static_cast<int>(intervals) + extra)
        doc.error(node, "frames " + std::to_string(*frames) +
                            " does not agree with the last of "
                            "curve.times, " +
                            numberText(*timed) + " s at " + numberText(*fps) + " fps (" +
                            std::to_string(static_cast<int>(intervals) + extra) +
                            " frames); leave frames out (it follows from the times) or make them "
                            "agree");
      else
        frameCount = frames;
    } else if (frames) {
      frameCount = frames;
    }
  } else if (timed) {
    if (fps) frameCount = fromDuration(*timed, curve->timesNode, "the last of curve.times,");
  } else {
    doc.error(doc.root(), "missing key 'duration' (seconds) or 'frames' (a frame count)");
  }
  return frameCount;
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

  std::optional<ParsedCurve> curve;
  if (const std::optional<YAML::Node> curveNode = top.require("curve"))
    curve = parseCurve(doc, *curveNode, "curve", source.curve);

  // The length of the sequence: duration in seconds or a frame count, not both, or the times.
  const std::optional<int> frameCount = readFrameCount(doc, top, fps, curve);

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
    if (curve && curve->times && easing != path::Easing::None)
      doc.error(top.get("easing"),
                "easing is for untimed paths; with curve.times the speed follows the times "
                "(leave easing out, or add waypoints and times where it should slow down)");
  }
  if (top.has("description")) readString(doc, top.get("description"), "description");

  std::optional<path::CurveTravel> travel;
  if (curve) travel = travelOf(doc, *curve, "curve.times", timing);

  path::CameraSettings camera;
  if (top.has("camera")) parseCamera(doc, top.get("camera"), camera, source, timing);

  doc.throwIfErrors();
  if (!curve || !fps || !frameCount || !travel)  // every reader that gives nothing records why
    throw Error(doc.locate(doc.root()), "the path is incomplete");
  path::CameraPath result{curve->curve, *fps, *frameCount, timing, easing, camera, source, *travel};
  return result;
}

}  // namespace flypath::parse
