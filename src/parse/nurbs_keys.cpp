#include "parse/nurbs_keys.h"

#include <algorithm>
#include <limits>

#include "parse/scene_loader.h"
#include "parse/scene_values.h"
#include "spline/number_text.h"

namespace flypath::parse {

using spline::numberText;

namespace {

constexpr std::string_view kTessellationKeys[] = {"tolerance", "resolution"};
constexpr std::string_view kProfileKeys[] = {"order", "knots", "points", "weights"};

}  // namespace

// The tessellation options of a patch object; `extent` sets the default tolerance.
std::optional<geometry::TessellationOptions> parseTessellation(YamlDocument& doc,
                                                               const YAML::Node& node,
                                                               const std::string& what,
                                                               double defaultTolerance) {
  geometry::TessellationOptions options;
  if (!node.IsDefined()) {
    options.tolerance = defaultTolerance;
    return options;
  }
  MapReader reader(doc, node, what, kTessellationKeys);
  if (!reader.valid()) return std::nullopt;
  if (reader.has("tolerance") == reader.has("resolution")) {
    doc.error(node, what +
                        " must give exactly one of 'tolerance' (the largest distance between "
                        "surface and triangles) or 'resolution' (a fixed grid)");
    return std::nullopt;
  }
  if (reader.has("tolerance")) {
    const std::optional<double> tolerance = readNumberIn(
        doc, reader.get("tolerance"), what + ".tolerance", 0, std::numeric_limits<double>::max(),
        true, "the tolerance is a distance in scene units, greater than 0");
    if (!tolerance) return std::nullopt;
    options.tolerance = *tolerance;
    return options;
  }
  const YAML::Node resolutionNode = reader.get("resolution");
  std::optional<int> resolution;
  if (resolutionNode.IsSequence()) {
    // [along u, along v]: the tessellator takes one count for both; use the larger.
    const std::optional<std::vector<double>> values =
        readNumberList(doc, resolutionNode, what + ".resolution");
    if (!values) return std::nullopt;
    if (values->size() != 2) {
      doc.error(resolutionNode, what + ".resolution must be one whole number or [nu, nv]");
      return std::nullopt;
    }
    for (size_t i = 0; i < 2; ++i) {
      if (auto v =
              readIntegerIn(doc, resolutionNode[i], what + ".resolution[" + std::to_string(i) + "]",
                            1, kMaxResolution))
        resolution = std::max(resolution.value_or(0), *v);
      else
        return std::nullopt;
    }
  } else {
    resolution = readIntegerIn(doc, resolutionNode, what + ".resolution", 1, kMaxResolution);
  }
  if (!resolution) return std::nullopt;
  options.resolution = *resolution;
  return options;
}

// A knot vector key: standard (default), uniform or an explicit list.
std::optional<spline::KnotVector> parseKnots(YamlDocument& doc, const YAML::Node& node,
                                             const std::string& what, int pointCount, int order) {
  if (!node.IsDefined()) return spline::standardKnots(pointCount, order);
  if (node.IsScalar()) {
    const std::optional<std::string> kind = readChoice(doc, node, what, {"standard", "uniform"});
    if (!kind) return std::nullopt;
    return *kind == "standard" ? spline::standardKnots(pointCount, order)
                               : spline::uniformKnots(pointCount, order);
  }
  std::optional<spline::KnotVector> knots = readNumberList(doc, node, what);
  if (!knots) return std::nullopt;
  if (auto problem = spline::knotVectorProblem(*knots, pointCount, order)) {
    doc.error(node, what + ": " + *problem);
    return std::nullopt;
  }
  return knots;
}

// One NURBS patch from a mapping with order, knots_u, knots_v, points, weights.
std::optional<spline::NurbsSurface> parsePatch(YamlDocument& doc, const MapReader& reader,
                                               const std::string& what) {
  spline::NurbsSurface surface;
  const std::optional<YAML::Node> pointsNode = reader.require("points");
  if (!pointsNode) return std::nullopt;
  if (!pointsNode->IsSequence() || pointsNode->size() == 0) {
    doc.error(*pointsNode, what +
                               ".points must be a grid of control points: a list of rows "
                               "(along u), each a list of [x, y, z] (along v)");
    return std::nullopt;
  }
  bool ok = true;
  size_t rowLength = 0;
  for (size_t i = 0; i < pointsNode->size(); ++i) {
    const std::string rowName = what + ".points[" + std::to_string(i) + "]";
    const std::optional<std::vector<glm::dvec3>> row = readVec3List(doc, (*pointsNode)[i], rowName);
    if (!row) {
      ok = false;
      continue;
    }
    if (i == 0) rowLength = row->size();
    if (row->size() != rowLength || row->empty()) {
      doc.error((*pointsNode)[i], rowName + " has " + std::to_string(row->size()) +
                                      " points but row 0 has " + std::to_string(rowLength) +
                                      "; the control grid must be rectangular");
      ok = false;
      continue;
    }
    surface.points.insert(surface.points.end(), row->begin(), row->end());
  }
  if (!ok) return std::nullopt;
  surface.countU = static_cast<int>(pointsNode->size());
  surface.countV = static_cast<int>(rowLength);

  // order: n for both directions or [m, n].
  const YAML::Node orderNode = reader.get("order");
  int orders[2] = {std::min(4, surface.countU), std::min(4, surface.countV)};
  if (orderNode.IsDefined()) {
    if (orderNode.IsSequence() && orderNode.size() == 2) {
      for (int i = 0; i < 2; ++i) {
        ok &= assignIfRead(
            orders[i], readInteger(doc, orderNode[i], what + ".order[" + std::to_string(i) + "]"));
      }
    } else if (orderNode.IsScalar()) {
      if (auto v = readInteger(doc, orderNode, what + ".order"))
        orders[0] = orders[1] = *v;
      else
        ok = false;
    } else {
      doc.error(orderNode, what + ".order must be a whole number or [m, n] (along u, along v)");
      ok = false;
    }
  }
  if (!ok) return std::nullopt;
  const int counts[2] = {surface.countU, surface.countV};
  const char* directions[2] = {"u", "v"};
  for (int i = 0; i < 2; ++i) {
    if (auto problem = spline::orderProblem(counts[i], orders[i])) {
      doc.error(orderNode.IsDefined() ? orderNode : reader.node(),
                what + ".order along " + directions[i] + ": " + *problem);
      ok = false;
    }
  }
  if (!ok) return std::nullopt;
  surface.orderU = orders[0];
  surface.orderV = orders[1];
  auto knotsU = parseKnots(doc, reader.get("knots_u"), what + ".knots_u", counts[0], orders[0]);
  auto knotsV = parseKnots(doc, reader.get("knots_v"), what + ".knots_v", counts[1], orders[1]);
  if (!knotsU || !knotsV) return std::nullopt;
  surface.knotsU = std::move(*knotsU);
  surface.knotsV = std::move(*knotsV);

  if (reader.has("weights")) {
    const YAML::Node weightsNode = reader.get("weights");
    if (!weightsNode.IsSequence() || weightsNode.size() != static_cast<size_t>(surface.countU)) {
      doc.error(weightsNode,
                what + ".weights must be a grid like points: " + std::to_string(surface.countU) +
                    " rows of " + std::to_string(surface.countV) + " numbers");
      return std::nullopt;
    }
    for (size_t i = 0; i < weightsNode.size(); ++i) {
      const std::string rowName = what + ".weights[" + std::to_string(i) + "]";
      const auto row = readNumberList(doc, weightsNode[i], rowName);
      if (!row) return std::nullopt;
      if (row->size() != static_cast<size_t>(surface.countV)) {
        doc.error(weightsNode[i], rowName + " has " + std::to_string(row->size()) +
                                      " weights; it needs " + std::to_string(surface.countV) +
                                      ", one per control point of the row");
        return std::nullopt;
      }
      for (size_t k = 0; k < row->size(); ++k)
        if (!((*row)[k] > 0.0)) {
          doc.error(weightsNode[i][k], rowName + "[" + std::to_string(k) + "] is " +
                                           numberText((*row)[k]) +
                                           "; weights must be greater than 0");
          return std::nullopt;
        }
      surface.weights.insert(surface.weights.end(), row->begin(), row->end());
    }
  }
  if (auto problem = spline::surfaceProblem(surface)) {  // a backstop; the checks above are finer
    doc.error(reader.node(), what + ": " + *problem);
    return std::nullopt;
  }
  return surface;
}

double gridExtent(const std::vector<spline::NurbsSurface>& patches) {
  glm::dvec3 lo(std::numeric_limits<double>::max());
  glm::dvec3 hi(-std::numeric_limits<double>::max());
  for (const spline::NurbsSurface& s : patches)
    for (const glm::dvec3& p : s.points) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
  return glm::length(hi - lo);
}

// The profile curve of a surface of revolution: points [r, z] in the xz-plane (r >= 0, the
// distance from the z axis).
std::optional<spline::NurbsCurve> parseProfile(YamlDocument& doc, const YAML::Node& node,
                                               const std::string& what) {
  MapReader reader(doc, node, what, kProfileKeys);
  if (!reader.valid()) return std::nullopt;
  const std::optional<YAML::Node> pointsNode = reader.require("points");
  if (!pointsNode) return std::nullopt;
  if (!pointsNode->IsSequence() || pointsNode->size() < 2) {
    doc.error(*pointsNode, what +
                               ".points must be a list of at least 2 points [r, z] (distance "
                               "from the z axis, height)");
    return std::nullopt;
  }
  spline::NurbsCurve curve;
  for (size_t i = 0; i < pointsNode->size(); ++i) {
    const std::string name = what + ".points[" + std::to_string(i) + "]";
    const auto rz = readNumberList(doc, (*pointsNode)[i], name);
    if (!rz) return std::nullopt;
    if (rz->size() != 2 || (*rz)[0] < 0) {
      doc.error((*pointsNode)[i], name +
                                      " must be [r, z] with r >= 0 (distance from the z "
                                      "axis, height)");
      return std::nullopt;
    }
    curve.points.push_back(glm::dvec3((*rz)[0], 0.0, (*rz)[1]));
  }
  const int count = static_cast<int>(curve.points.size());
  curve.order = std::min(4, count);
  if (reader.has("order")) {
    const auto order = readInteger(doc, reader.get("order"), what + ".order");
    if (!order) return std::nullopt;
    if (auto problem = spline::orderProblem(count, *order)) {
      doc.error(reader.get("order"), what + "." + *problem);
      return std::nullopt;
    }
    curve.order = *order;
  }
  auto knots = parseKnots(doc, reader.get("knots"), what + ".knots", count, curve.order);
  if (!knots) return std::nullopt;
  curve.knots = std::move(*knots);
  curve.weights.assign(curve.points.size(), 1.0);
  if (reader.has("weights")) {
    const YAML::Node weightsNode = reader.get("weights");
    const auto weights = readNumberList(doc, weightsNode, what + ".weights");
    if (!weights) return std::nullopt;
    if (weights->size() != curve.points.size()) {
      doc.error(weightsNode, what + ".weights has " + std::to_string(weights->size()) +
                                 " values for " + std::to_string(count) +
                                 " points; give one weight per point");
      return std::nullopt;
    }
    for (size_t k = 0; k < weights->size(); ++k)
      if (!((*weights)[k] > 0.0)) {
        doc.error(weightsNode[k], what + ".weights[" + std::to_string(k) + "] is " +
                                      numberText((*weights)[k]) +
                                      "; weights must be greater than 0");
        return std::nullopt;
      }
    curve.weights = *weights;
  }
  return curve;
}

}  // namespace flypath::parse
