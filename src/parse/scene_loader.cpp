#include "parse/scene_loader.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include <glm/geometric.hpp>

#include "geometry/mesh_import.h"
#include "geometry/nurbs_shapes.h"
#include "spline/knots.h"
#include "spline/number_text.h"

namespace flypath::parse {

namespace {

using spline::numberText;

// Stores the value that was read, if any; false when the reader recorded a problem instead.
template <class T, class U>
bool assignIfRead(T& into, const std::optional<U>& value) {
  if (value) into = *value;
  return value.has_value();
}

constexpr std::string_view kSceneKeys[] = {"description", "render", "materials", "lights",
                                           "objects"};
constexpr std::string_view kRenderKeys[] = {"width",      "height", "spp",       "max_bounces",
                                            "background", "seed",   "seed_mode", "exposure"};
constexpr std::string_view kMaterialKeys[] = {"color", "roughness", "metallic", "emission"};
constexpr std::string_view kSunKeys[] = {"type", "direction", "color", "intensity", "angle"};
constexpr std::string_view kPointKeys[] = {"type", "position", "color", "intensity"};
constexpr std::string_view kObjectTypes[] = {"nurbs_patch", "nurbs_model", "nurbs_sphere",
                                             "nurbs_torus", "revolution",  "terrain",
                                             "mesh",        "sphere",      "plane"};
constexpr std::string_view kTransformKeys[] = {"translate", "rotate", "scale"};
constexpr std::string_view kTessellationKeys[] = {"tolerance", "resolution"};
constexpr std::string_view kPatchKeys[] = {"order", "knots_u", "knots_v", "points", "weights"};

// Keys every object takes, then those of each type.
constexpr std::string_view kNurbsPatchObjectKeys[] = {
    "type",  "name",    "material", "transform", "tessellation",
    "order", "knots_u", "knots_v",  "points",    "weights"};
constexpr std::string_view kNurbsModelObjectKeys[] = {"type",      "name",         "material",
                                                      "transform", "tessellation", "patches"};
constexpr std::string_view kMeshObjectKeys[] = {"type", "name", "material", "transform", "file"};
constexpr std::string_view kSphereObjectKeys[] = {"type",         "name",   "material", "transform",
                                                  "tessellation", "center", "radius"};
constexpr std::string_view kPlaneObjectKeys[] = {"type",  "name",   "material", "transform",
                                                 "point", "normal", "size"};
constexpr std::string_view kNurbsSphereObjectKeys[] = {
    "type", "name", "material", "transform", "tessellation", "center", "radius"};
constexpr std::string_view kNurbsTorusObjectKeys[] = {"type",         "name",         "material",
                                                      "transform",    "tessellation", "center",
                                                      "major_radius", "minor_radius"};
constexpr std::string_view kRevolutionObjectKeys[] = {"type",      "name",         "material",
                                                      "transform", "tessellation", "profile"};
constexpr std::string_view kProfileKeys[] = {"order", "knots", "points", "weights"};
constexpr std::string_view kTerrainObjectKeys[] = {
    "type", "name", "material", "transform", "tessellation", "heights", "origin", "size"};

// A number within [lo, hi] (or > lo when `openLow`), else an error naming the range.
std::optional<double> readNumberIn(YamlDocument& doc, const YAML::Node& node,
                                   const std::string& what, double lo, double hi, bool openLow,
                                   const std::string& allowed) {
  const std::optional<double> value = readNumber(doc, node, what);
  if (!value) return std::nullopt;
  if ((openLow ? !(*value > lo) : *value < lo) || *value > hi) {
    doc.error(node, what + " " + numberText(*value) + " is out of range; " + allowed);
    return std::nullopt;
  }
  return value;
}

std::optional<int> readIntegerIn(YamlDocument& doc, const YAML::Node& node, const std::string& what,
                                 int lo, int hi) {
  const std::optional<int> value = readInteger(doc, node, what);
  if (!value) return std::nullopt;
  if (*value < lo || *value > hi) {
    doc.error(node, what + " " + std::to_string(*value) + " is out of range; it must be from " +
                        std::to_string(lo) + " to " + std::to_string(hi));
    return std::nullopt;
  }
  return value;
}

// A linear RGB triple with no negative component.
std::optional<glm::dvec3> readColor(YamlDocument& doc, const YAML::Node& node,
                                    const std::string& what) {
  const std::optional<glm::dvec3> color = readVec3(doc, node, what);
  if (color && (color->x < 0 || color->y < 0 || color->z < 0)) {
    doc.error(node, what + " has a negative component; colours are linear RGB values >= 0");
    return std::nullopt;
  }
  return color;
}

std::optional<glm::dvec3> readDirection(YamlDocument& doc, const YAML::Node& node,
                                        const std::string& what) {
  const std::optional<glm::dvec3> v = readVec3(doc, node, what);
  if (!v) return std::nullopt;
  if (!(glm::length(*v) > 0.0)) {
    doc.error(node, what + " is the zero vector; it must give a direction");
    return std::nullopt;
  }
  return glm::normalize(*v);
}

void parseRender(YamlDocument& doc, const YAML::Node& node, scene::RenderSettings& render) {
  MapReader reader(doc, node, "render", kRenderKeys);
  if (!reader.valid()) return;
  if (reader.has("width"))
    if (auto v = readIntegerIn(doc, reader.get("width"), "render.width", 1, kMaxImageSide))
      render.width = *v;
  if (reader.has("height"))
    if (auto v = readIntegerIn(doc, reader.get("height"), "render.height", 1, kMaxImageSide))
      render.height = *v;
  if (reader.has("spp"))
    if (auto v = readIntegerIn(doc, reader.get("spp"), "render.spp", 1, kMaxSamplesPerPixel))
      render.samplesPerPixel = *v;
  if (reader.has("max_bounces"))
    if (auto v =
            readIntegerIn(doc, reader.get("max_bounces"), "render.max_bounces", 0, kMaxBounces))
      render.maxBounces = *v;
  if (reader.has("background"))
    if (auto v = readColor(doc, reader.get("background"), "render.background"))
      render.background = *v;
  if (reader.has("seed"))
    if (auto v = readIntegerIn(doc, reader.get("seed"), "render.seed", 0,
                               std::numeric_limits<int>::max()))
      render.seed = static_cast<unsigned long long>(*v);
  if (reader.has("seed_mode"))
    if (auto v =
            readChoice(doc, reader.get("seed_mode"), "render.seed_mode", {"animated", "fixed"}))
      render.seedMode = *v == "fixed" ? scene::RenderSettings::SeedMode::Fixed
                                      : scene::RenderSettings::SeedMode::Animated;
  if (reader.has("exposure"))
    if (auto v = readNumberIn(doc, reader.get("exposure"), "render.exposure", -64, 64, false,
                              "exposure is in stops, from -64 to 64"))
      render.exposure = *v;
}

std::optional<scene::Material> parseMaterial(YamlDocument& doc, const std::string& name,
                                             const YAML::Node& node) {
  const std::string what = "materials." + name;
  MapReader reader(doc, node, what, kMaterialKeys);
  if (!reader.valid()) return std::nullopt;
  scene::Material material;
  material.name = name;
  bool ok = true;
  auto take = [&](auto value, auto& into) {
    if (value)
      into = *value;
    else
      ok = false;
  };
  if (reader.has("color"))
    take(readColor(doc, reader.get("color"), what + ".color"), material.color);
  if (material.color.x > 1 || material.color.y > 1 || material.color.z > 1) {
    doc.error(reader.get("color"),
              what + ".color has a component above 1; an albedo is a fraction of light, 0 to 1");
    ok = false;
  }
  if (reader.has("roughness"))
    take(readNumberIn(doc, reader.get("roughness"), what + ".roughness", 0, 1, false,
                      "roughness is from 0 (mirror) to 1"),
         material.roughness);
  if (reader.has("metallic"))
    take(readNumberIn(doc, reader.get("metallic"), what + ".metallic", 0, 1, false,
                      "metallic is from 0 (dielectric) to 1 (metal)"),
         material.metallic);
  if (reader.has("emission"))
    take(readColor(doc, reader.get("emission"), what + ".emission"), material.emission);
  if (!ok) return std::nullopt;
  return material;
}

std::optional<scene::Light> parseLight(YamlDocument& doc, const YAML::Node& node,
                                       const std::string& what) {
  if (!node.IsMap()) {
    doc.error(node, what + " must be a mapping such as {type: sun, direction: [0, 0, -1]}");
    return std::nullopt;
  }
  const YAML::Node typeNode = node["type"];
  if (!typeNode.IsDefined()) {
    doc.error(node, "missing key '" + what + ".type' (sun or point)");
    return std::nullopt;
  }
  const std::optional<std::string> type =
      readChoice(doc, typeNode, what + ".type", {"sun", "point"});
  if (!type) return std::nullopt;
  scene::Light light;
  bool ok = true;
  if (*type == "sun") {
    MapReader reader(doc, node, what, kSunKeys);
    light.type = scene::LightType::Sun;
    if (auto direction = reader.require("direction")) {
      ok &= assignIfRead(light.direction, readDirection(doc, *direction, what + ".direction"));
    } else {
      ok = false;
    }
    if (reader.has("angle")) {
      ok &= assignIfRead(light.angleDegrees,
                         readNumberIn(doc, reader.get("angle"), what + ".angle", 0, 90, false,
                                      "the sun's angular diameter is from 0 to 90 degrees"));
    }
  } else {
    MapReader reader(doc, node, what, kPointKeys);
    light.type = scene::LightType::Point;
    if (auto position = reader.require("position")) {
      ok &= assignIfRead(light.position, readVec3(doc, *position, what + ".position"));
    } else {
      ok = false;
    }
  }
  if (node["color"].IsDefined()) {
    ok &= assignIfRead(light.color, readColor(doc, node["color"], what + ".color"));
  }
  if (node["intensity"].IsDefined()) {
    if (auto intensity =
            readNumberIn(doc, node["intensity"], what + ".intensity", 0,
                         std::numeric_limits<double>::max(), false, "intensity must be 0 or more"))
      light.intensity = *intensity;
    else
      ok = false;
  }
  if (!ok) return std::nullopt;
  return light;
}

std::optional<scene::Transform> parseTransform(YamlDocument& doc, const YAML::Node& node,
                                               const std::string& what) {
  MapReader reader(doc, node, what, kTransformKeys);
  if (!reader.valid()) return std::nullopt;
  scene::Transform transform;
  bool ok = true;
  if (reader.has("translate")) {
    ok &= assignIfRead(transform.translate,
                       readVec3(doc, reader.get("translate"), what + ".translate"));
  }
  if (reader.has("rotate")) {
    ok &= assignIfRead(transform.rotateDegrees,
                       readVec3(doc, reader.get("rotate"), what + ".rotate"));
  }
  if (reader.has("scale")) {
    const YAML::Node scaleNode = reader.get("scale");
    std::optional<glm::dvec3> scale;
    if (scaleNode.IsScalar()) {
      if (auto s = readNumber(doc, scaleNode, what + ".scale")) scale = glm::dvec3(*s);
    } else {
      scale = readVec3(doc, scaleNode, what + ".scale");
    }
    if (scale && (scale->x == 0 || scale->y == 0 || scale->z == 0)) {
      doc.error(scaleNode, what + ".scale has a zero factor; it would flatten the object");
      scale.reset();
    }
    if (scale)
      transform.scale = *scale;
    else
      ok = false;
  }
  if (!ok) return std::nullopt;
  return transform;
}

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

// A positive number under `key` of `reader`, required.
std::optional<double> requirePositive(YamlDocument& doc, const MapReader& reader,
                                      std::string_view key) {
  const std::optional<YAML::Node> node = reader.require(key);
  if (!node) return std::nullopt;
  return readNumberIn(doc, *node, reader.keyName(key), 0, std::numeric_limits<double>::max(), true,
                      "it must be greater than 0");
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

// nurbs_sphere, nurbs_torus, revolution and terrain: exact NURBS patches made from a few
// numbers (geometry/nurbs_shapes.h).
std::optional<spline::NurbsSurface> parseStandardShape(YamlDocument& doc, const MapReader& reader,
                                                       const std::string& type,
                                                       const std::string& what) {
  const SourceLoc where = doc.locate(reader.node());
  try {
    if (type == "nurbs_sphere") {
      const auto center = reader.require("center");
      const auto c = center ? readVec3(doc, *center, what + ".center") : std::nullopt;
      const auto radius = requirePositive(doc, reader, "radius");
      if (!c || !radius) return std::nullopt;
      return geometry::nurbsSphere(*c, *radius, where);
    }
    if (type == "nurbs_torus") {
      glm::dvec3 c(0.0);
      if (reader.has("center")) {
        const auto v = readVec3(doc, reader.get("center"), what + ".center");
        if (!v) return std::nullopt;
        c = *v;
      }
      const auto major = requirePositive(doc, reader, "major_radius");
      const auto minor = requirePositive(doc, reader, "minor_radius");
      if (!major || !minor) return std::nullopt;
      if (!(*minor < *major)) {
        doc.error(reader.get("minor_radius"), what + ".minor_radius " + numberText(*minor) +
                                                  " must be less than major_radius " +
                                                  numberText(*major) + " (a ring torus)");
        return std::nullopt;
      }
      return geometry::nurbsTorus(c, *major, *minor, where);
    }
    if (type == "revolution") {
      const auto profileNode = reader.require("profile");
      if (!profileNode) return std::nullopt;
      const auto profile = parseProfile(doc, *profileNode, what + ".profile");
      if (!profile) return std::nullopt;
      return geometry::revolve(*profile, glm::dvec3(0.0), glm::dvec3(0.0, 0.0, 1.0), where);
    }
    // terrain
    const auto heightsNode = reader.require("heights");
    const auto sizeNode = reader.require("size");
    if (!heightsNode || !sizeNode) return std::nullopt;
    const auto size = readNumberList(doc, *sizeNode, what + ".size");
    if (!size) return std::nullopt;
    if (size->size() != 2 || !((*size)[0] > 0) || !((*size)[1] > 0)) {
      doc.error(*sizeNode, what + ".size must be [sx, sy], both greater than 0");
      return std::nullopt;
    }
    glm::dvec3 origin(0.0);
    if (reader.has("origin")) {
      const auto v = readVec3(doc, reader.get("origin"), what + ".origin");
      if (!v) return std::nullopt;
      origin = *v;
    }
    if (!heightsNode->IsSequence() || heightsNode->size() < 2) {
      doc.error(*heightsNode, what +
                                  ".heights must be a grid of at least 2 x 2 heights: rows "
                                  "along x, each a list of heights along y");
      return std::nullopt;
    }
    std::vector<double> heights;
    size_t countY = 0;
    for (size_t i = 0; i < heightsNode->size(); ++i) {
      const std::string rowName = what + ".heights[" + std::to_string(i) + "]";
      const auto row = readNumberList(doc, (*heightsNode)[i], rowName);
      if (!row) return std::nullopt;
      if (i == 0) countY = row->size();
      if (row->size() != countY || countY < 2) {
        doc.error((*heightsNode)[i], rowName + " has " + std::to_string(row->size()) +
                                         " heights but row 0 has " + std::to_string(countY) +
                                         "; the grid must be rectangular, at least 2 x 2");
        return std::nullopt;
      }
      heights.insert(heights.end(), row->begin(), row->end());
    }
    return geometry::bicubicTerrain(heights, static_cast<int>(heightsNode->size()),
                                    static_cast<int>(countY), origin,
                                    glm::dvec2((*size)[0], (*size)[1]), where);
  } catch (const Error& e) {
    for (const Diagnostic& d : e.diagnostics()) doc.error(d.loc, d.message);
    return std::nullopt;
  }
}

std::span<const std::string_view> keysFor(const std::string& type) {
  if (type == "nurbs_patch") return kNurbsPatchObjectKeys;
  if (type == "nurbs_model") return kNurbsModelObjectKeys;
  if (type == "nurbs_sphere") return kNurbsSphereObjectKeys;
  if (type == "nurbs_torus") return kNurbsTorusObjectKeys;
  if (type == "revolution") return kRevolutionObjectKeys;
  if (type == "terrain") return kTerrainObjectKeys;
  if (type == "mesh") return kMeshObjectKeys;
  if (type == "sphere") return kSphereObjectKeys;
  return kPlaneObjectKeys;
}

std::optional<scene::ObjectDescription> parseObject(YamlDocument& doc, const YAML::Node& node,
                                                    const std::string& what,
                                                    const std::vector<scene::Material>& materials) {
  if (!node.IsMap()) {
    doc.error(node, what +
                        " must be a mapping such as {type: sphere, center: [0, 0, 1], "
                        "radius: 1}");
    return std::nullopt;
  }
  const YAML::Node typeNode = node["type"];
  if (!typeNode.IsDefined()) {
    doc.error(node, "missing key '" + what + ".type' (" + listChoices(kObjectTypes) + ")");
    return std::nullopt;
  }
  const std::optional<std::string> type = readChoice(doc, typeNode, what + ".type", kObjectTypes);
  if (!type) return std::nullopt;
  MapReader reader(doc, node, what, keysFor(*type));
  scene::ObjectDescription object;
  object.source = doc.locate(node);
  object.name = what;
  bool ok = true;
  if (reader.has("name")) {
    ok &= assignIfRead(object.name, readString(doc, reader.get("name"), what + ".name"));
  }
  if (reader.has("material")) {
    const YAML::Node materialNode = reader.get("material");
    if (auto name = readString(doc, materialNode, what + ".material")) {
      const auto found = std::find_if(materials.begin(), materials.end(),
                                      [&](const scene::Material& m) { return m.name == *name; });
      if (found == materials.end() || found == materials.begin()) {
        std::vector<std::string_view> names;
        for (size_t i = 1; i < materials.size(); ++i) names.push_back(materials[i].name);
        std::string message = what + ".material '" + *name + "' is not defined under 'materials'";
        if (auto suggestion = closestMatch(*name, names))
          message += "; did you mean '" + *suggestion + "'?";
        else if (!names.empty())
          message += "; defined materials are " + listChoices(names);
        doc.error(materialNode, message);
        ok = false;
      } else {
        object.material = static_cast<int>(found - materials.begin());
      }
    } else {
      ok = false;
    }
  }
  if (reader.has("transform")) {
    ok &= assignIfRead(object.transform,
                       parseTransform(doc, reader.get("transform"), what + ".transform"));
  }

  const bool isNurbs = *type == "nurbs_patch" || *type == "nurbs_model" ||
                       *type == "nurbs_sphere" || *type == "nurbs_torus" || *type == "revolution" ||
                       *type == "terrain";
  if (isNurbs) {
    object.kind = scene::ObjectKind::NurbsPatch;
    scene::NurbsShape shape;
    if (*type == "nurbs_sphere" || *type == "nurbs_torus" || *type == "revolution" ||
        *type == "terrain") {
      if (auto patch = parseStandardShape(doc, reader, *type, what))
        shape.patches.push_back(std::move(*patch));
      else
        ok = false;
    } else if (*type == "nurbs_patch") {
      if (auto patch = parsePatch(doc, reader, what))
        shape.patches.push_back(std::move(*patch));
      else
        ok = false;
    } else if (auto patchesNode = reader.require("patches")) {
      if (!patchesNode->IsSequence() || patchesNode->size() == 0) {
        doc.error(*patchesNode, what +
                                    ".patches must be a list of patches, each with order, "
                                    "knots_u, knots_v, points and weights");
        ok = false;
      } else {
        for (size_t i = 0; i < patchesNode->size(); ++i) {
          const std::string patchName = what + ".patches[" + std::to_string(i) + "]";
          MapReader patchReader(doc, (*patchesNode)[i], patchName, kPatchKeys);
          if (!patchReader.valid()) {
            ok = false;
            continue;
          }
          if (auto patch = parsePatch(doc, patchReader, patchName))
            shape.patches.push_back(std::move(*patch));
          else
            ok = false;
        }
      }
    } else {
      ok = false;
    }
    if (ok) {
      // By default a thousandth of the model's size: smooth at any ordinary viewing distance.
      auto options = parseTessellation(doc, reader.get("tessellation"), what + ".tessellation",
                                       1e-3 * std::max(gridExtent(shape.patches), 1e-9));
      if (options)
        shape.tessellation = *options;
      else
        ok = false;
    }
    object.shape = std::move(shape);
  } else if (*type == "mesh") {
    object.kind = scene::ObjectKind::Mesh;
    scene::MeshShape shape;
    if (auto fileNode = reader.require("file")) {
      if (auto file = readString(doc, *fileNode, what + ".file")) {
        shape.file = geometry::resolveMeshPath(doc.fileName(), *file).string();
        std::error_code ec;
        if (!std::filesystem::is_regular_file(shape.file, ec)) {
          doc.error(*fileNode, what + ".file '" + *file + "' does not exist (looked for " +
                                   shape.file + "; mesh paths are relative to the scene file)");
          ok = false;
        }
      } else {
        ok = false;
      }
    } else {
      ok = false;
    }
    object.shape = std::move(shape);
  } else if (*type == "sphere") {
    object.kind = scene::ObjectKind::Sphere;
    scene::SphereShape shape;
    if (auto center = reader.require("center")) {
      ok &= assignIfRead(shape.center, readVec3(doc, *center, what + ".center"));
    } else {
      ok = false;
    }
    if (auto radius = reader.require("radius")) {
      if (auto r =
              readNumberIn(doc, *radius, what + ".radius", 0, std::numeric_limits<double>::max(),
                           true, "the radius must be greater than 0"))
        shape.radius = *r;
      else
        ok = false;
    } else {
      ok = false;
    }
    if (ok) {
      auto options = parseTessellation(doc, reader.get("tessellation"), what + ".tessellation",
                                       1e-3 * shape.radius);
      if (options && options->resolution > 0) {
        doc.error(reader.get("tessellation"),
                  what + ".tessellation of a sphere takes a tolerance, not a resolution");
        ok = false;
      } else if (options) {
        shape.tolerance = options->tolerance;
      } else {
        ok = false;
      }
    }
    object.shape = shape;
  } else {
    object.kind = scene::ObjectKind::Plane;
    scene::PlaneShape shape;
    if (reader.has("point")) {
      ok &= assignIfRead(shape.point, readVec3(doc, reader.get("point"), what + ".point"));
    }
    if (reader.has("normal")) {
      ok &= assignIfRead(shape.normal, readDirection(doc, reader.get("normal"), what + ".normal"));
    }
    if (reader.has("size")) {
      ok &= assignIfRead(shape.size, readNumberIn(doc, reader.get("size"), what + ".size", 0,
                                                  std::numeric_limits<double>::max(), true,
                                                  "the size (edge length) must be greater than 0"));
    }
    object.shape = shape;
  }
  if (!ok) return std::nullopt;
  return object;
}

}  // namespace

scene::SceneDescription loadSceneDescription(const std::string& file) {
  YamlDocument doc = YamlDocument::load(file);
  return parseSceneDescription(doc);
}

scene::SceneDescription parseSceneDescription(YamlDocument& doc) {
  scene::SceneDescription scene;
  scene.file = doc.fileName();
  MapReader top(doc, doc.root(), "the scene", kSceneKeys);
  if (!top.valid()) doc.throwIfErrors();
  if (top.has("description")) readString(doc, top.get("description"), "description");
  if (top.has("render")) parseRender(doc, top.get("render"), scene.render);

  // Material 0 is the default, for objects that name none.
  scene::Material fallback;
  fallback.name = "(default)";
  scene.materials.push_back(fallback);
  if (top.has("materials")) {
    const YAML::Node materials = top.get("materials");
    if (!materials.IsMap()) {
      doc.error(materials,
                "materials must be a mapping of names to materials, e.g. "
                "{clay: {color: [0.8, 0.7, 0.6], roughness: 0.6}}");
    } else {
      for (const auto& entry : materials) {
        const std::string name = entry.first.Scalar();
        if (auto material = parseMaterial(doc, name, entry.second))
          scene.materials.push_back(*material);
      }
    }
  }
  if (top.has("lights")) {
    const YAML::Node lights = top.get("lights");
    if (!lights.IsSequence()) {
      doc.error(lights, "lights must be a list, e.g. [{type: sun, direction: [-1, -1, -2]}]");
    } else {
      for (size_t i = 0; i < lights.size(); ++i)
        if (auto light = parseLight(doc, lights[i], "lights[" + std::to_string(i) + "]"))
          scene.lights.push_back(*light);
    }
  }
  if (const auto objects = top.require("objects")) {
    if (!objects->IsSequence()) {
      doc.error(*objects,
                "objects must be a list of objects (nurbs_patch, nurbs_model, mesh, "
                "sphere, plane)");
    } else {
      for (size_t i = 0; i < objects->size(); ++i)
        if (auto object = parseObject(doc, (*objects)[i], "objects[" + std::to_string(i) + "]",
                                      scene.materials))
          scene.objects.push_back(std::move(*object));
    }
  }
  doc.throwIfErrors();
  return scene;
}

scene::Scene loadScene(const std::string& file, const scene::BuildProgress& progress) {
  return scene::buildScene(loadSceneDescription(file), progress);
}

}  // namespace flypath::parse
