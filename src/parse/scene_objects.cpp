#include "parse/scene_objects.h"

#include <algorithm>
#include <filesystem>
#include <limits>

#include "geometry/mesh_import.h"
#include "geometry/nurbs_shapes.h"
#include "parse/nurbs_keys.h"
#include "parse/scene_values.h"
#include "spline/number_text.h"

namespace flypath::parse {

namespace {

using spline::numberText;

constexpr std::string_view kTransformKeys[] = {"translate", "rotate", "scale"};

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

// Geometry constructors (geometry/nurbs_shapes.h) throw located errors; they become
// diagnostics of the document like every other problem.
template <class Make>
std::optional<spline::NurbsSurface> recordingErrors(YamlDocument& doc, Make make) {
  try {
    return make();
  } catch (const Error& e) {
    for (const Diagnostic& d : e.diagnostics()) doc.error(d.loc, d.message);
    return std::nullopt;
  }
}

// The NURBS object types: their patches, then the tessellation options (by default a
// thousandth of the model's size: smooth at any ordinary viewing distance).
bool finishNurbs(YamlDocument& doc, const MapReader& reader, const std::string& what,
                 std::vector<spline::NurbsSurface> patches, scene::ObjectDescription& object) {
  object.kind = scene::ObjectKind::NurbsPatch;
  scene::NurbsShape shape;
  shape.patches = std::move(patches);
  auto options = parseTessellation(doc, reader.get("tessellation"), what + ".tessellation",
                                   1e-3 * std::max(gridExtent(shape.patches), 1e-9));
  if (!options) return false;
  shape.tessellation = *options;
  object.shape = std::move(shape);
  return true;
}

bool finishNurbs(YamlDocument& doc, const MapReader& reader, const std::string& what,
                 std::optional<spline::NurbsSurface> patch, scene::ObjectDescription& object) {
  if (!patch) return false;
  std::vector<spline::NurbsSurface> patches;
  patches.push_back(std::move(*patch));
  return finishNurbs(doc, reader, what, std::move(patches), object);
}

bool parseNurbsPatch(YamlDocument& doc, const MapReader& reader, const std::string& what,
                     scene::ObjectDescription& object) {
  return finishNurbs(doc, reader, what, parsePatch(doc, reader, what), object);
}

bool parseNurbsModel(YamlDocument& doc, const MapReader& reader, const std::string& what,
                     scene::ObjectDescription& object) {
  const auto patchesNode = reader.require("patches");
  if (!patchesNode) return false;
  if (!patchesNode->IsSequence() || patchesNode->size() == 0) {
    doc.error(*patchesNode, what +
                                ".patches must be a list of patches, each with order, "
                                "knots_u, knots_v, points and weights");
    return false;
  }
  bool ok = true;
  std::vector<spline::NurbsSurface> patches;
  for (size_t i = 0; i < patchesNode->size(); ++i) {
    const std::string patchName = what + ".patches[" + std::to_string(i) + "]";
    MapReader patchReader(doc, (*patchesNode)[i], patchName, kPatchKeys);
    if (!patchReader.valid()) {
      ok = false;
      continue;
    }
    if (auto patch = parsePatch(doc, patchReader, patchName))
      patches.push_back(std::move(*patch));
    else
      ok = false;
  }
  return ok && finishNurbs(doc, reader, what, std::move(patches), object);
}

// nurbs_sphere, nurbs_torus, revolution and terrain: exact NURBS patches made from a few
// numbers (geometry/nurbs_shapes.h).
bool parseNurbsSphere(YamlDocument& doc, const MapReader& reader, const std::string& what,
                      scene::ObjectDescription& object) {
  const auto center = reader.require("center");
  const auto c = center ? readVec3(doc, *center, what + ".center") : std::nullopt;
  const auto radius = requirePositive(doc, reader, "radius");
  if (!c || !radius) return false;
  const SourceLoc where = doc.locate(reader.node());
  return finishNurbs(
      doc, reader, what,
      recordingErrors(doc, [&] { return geometry::nurbsSphere(*c, *radius, where); }), object);
}

bool parseNurbsTorus(YamlDocument& doc, const MapReader& reader, const std::string& what,
                     scene::ObjectDescription& object) {
  glm::dvec3 c(0.0);
  if (reader.has("center")) {
    const auto v = readVec3(doc, reader.get("center"), what + ".center");
    if (!v) return false;
    c = *v;
  }
  const auto major = requirePositive(doc, reader, "major_radius");
  const auto minor = requirePositive(doc, reader, "minor_radius");
  if (!major || !minor) return false;
  if (!(*minor < *major)) {
    doc.error(reader.get("minor_radius"), what + ".minor_radius " + numberText(*minor) +
                                              " must be less than major_radius " +
                                              numberText(*major) + " (a ring torus)");
    return false;
  }
  const SourceLoc where = doc.locate(reader.node());
  return finishNurbs(
      doc, reader, what,
      recordingErrors(doc, [&] { return geometry::nurbsTorus(c, *major, *minor, where); }), object);
}

bool parseRevolution(YamlDocument& doc, const MapReader& reader, const std::string& what,
                     scene::ObjectDescription& object) {
  const auto profileNode = reader.require("profile");
  if (!profileNode) return false;
  const auto profile = parseProfile(doc, *profileNode, what + ".profile");
  if (!profile) return false;
  const SourceLoc where = doc.locate(reader.node());
  return finishNurbs(doc, reader, what,
                     recordingErrors(doc,
                                     [&] {
                                       return geometry::revolve(*profile, glm::dvec3(0.0),
                                                                glm::dvec3(0.0, 0.0, 1.0), where);
                                     }),
                     object);
}

bool parseTerrain(YamlDocument& doc, const MapReader& reader, const std::string& what,
                  scene::ObjectDescription& object) {
  const auto heightsNode = reader.require("heights");
  const auto sizeNode = reader.require("size");
  if (!heightsNode || !sizeNode) return false;
  const auto size = readNumberList(doc, *sizeNode, what + ".size");
  if (!size) return false;
  if (size->size() != 2 || !((*size)[0] > 0) || !((*size)[1] > 0)) {
    doc.error(*sizeNode, what + ".size must be [sx, sy], both greater than 0");
    return false;
  }
  glm::dvec3 origin(0.0);
  if (reader.has("origin")) {
    const auto v = readVec3(doc, reader.get("origin"), what + ".origin");
    if (!v) return false;
    origin = *v;
  }
  if (!heightsNode->IsSequence() || heightsNode->size() < 2) {
    doc.error(*heightsNode, what +
                                ".heights must be a grid of at least 2 x 2 heights: rows "
                                "along x, each a list of heights along y");
    return false;
  }
  std::vector<double> heights;
  size_t countY = 0;
  for (size_t i = 0; i < heightsNode->size(); ++i) {
    const std::string rowName = what + ".heights[" + std::to_string(i) + "]";
    const auto row = readNumberList(doc, (*heightsNode)[i], rowName);
    if (!row) return false;
    if (i == 0) countY = row->size();
    if (row->size() != countY || countY < 2) {
      doc.error((*heightsNode)[i], rowName + " has " + std::to_string(row->size()) +
                                       " heights but row 0 has " + std::to_string(countY) +
                                       "; the grid must be rectangular, at least 2 x 2");
      return false;
    }
    heights.insert(heights.end(), row->begin(), row->end());
  }
  const SourceLoc where = doc.locate(reader.node());
  const int countX = static_cast<int>(heightsNode->size());
  return finishNurbs(doc, reader, what,
                     recordingErrors(doc,
                                     [&] {
                                       return geometry::bicubicTerrain(
                                           heights, countX, static_cast<int>(countY), origin,
                                           glm::dvec2((*size)[0], (*size)[1]), where);
                                     }),
                     object);
}

bool parseMesh(YamlDocument& doc, const MapReader& reader, const std::string& what,
               scene::ObjectDescription& object) {
  object.kind = scene::ObjectKind::Mesh;
  scene::MeshShape shape;
  const auto fileNode = reader.require("file");
  if (!fileNode) return false;
  const auto file = readString(doc, *fileNode, what + ".file");
  if (!file) return false;
  shape.file = geometry::resolveMeshPath(doc.fileName(), *file).string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(shape.file, ec)) {
    doc.error(*fileNode, what + ".file '" + *file + "' does not exist (looked for " + shape.file +
                             "; mesh paths are relative to the scene file)");
    return false;
  }
  if (reader.has("y_up_to_z_up"))
    if (!assignIfRead(shape.yUpToZUp,
                      readBool(doc, reader.get("y_up_to_z_up"), what + ".y_up_to_z_up")))
      return false;
  object.shape = std::move(shape);
  return true;
}

// A glTF file as a scene: its node tree, transforms and materials (geometry::importGltfScene).
bool parseGltf(YamlDocument& doc, const MapReader& reader, const std::string& what,
               scene::ObjectDescription& object) {
  if (!parseMesh(doc, reader, what, object)) return false;
  auto& shape = std::get<scene::MeshShape>(object.shape);
  if (!geometry::isGltfFile(shape.file)) {
    doc.error(reader.get("file"), what + ".file '" + reader.get("file").as<std::string>() +
                                      "' is not a glTF file; a gltf object takes a .gltf or "
                                      ".glb file (OBJ and PLY files are type: mesh)");
    return false;
  }
  shape.nodes = true;
  return true;
}

bool parseSphere(YamlDocument& doc, const MapReader& reader, const std::string& what,
                 scene::ObjectDescription& object) {
  object.kind = scene::ObjectKind::Sphere;
  scene::SphereShape shape;
  bool ok = true;
  if (auto center = reader.require("center")) {
    ok &= assignIfRead(shape.center, readVec3(doc, *center, what + ".center"));
  } else {
    ok = false;
  }
  if (auto radius = reader.require("radius")) {
    ok &= assignIfRead(shape.radius, readNumberIn(doc, *radius, what + ".radius", 0,
                                                  std::numeric_limits<double>::max(), true,
                                                  "the radius must be greater than 0"));
  } else {
    ok = false;
  }
  if (!ok) return false;
  auto options = parseTessellation(doc, reader.get("tessellation"), what + ".tessellation",
                                   1e-3 * shape.radius);
  if (!options) return false;
  if (options->resolution > 0) {
    doc.error(reader.get("tessellation"),
              what + ".tessellation of a sphere takes a tolerance, not a resolution");
    return false;
  }
  shape.tolerance = options->tolerance;
  object.shape = shape;
  return true;
}

bool parsePlane(YamlDocument& doc, const MapReader& reader, const std::string& what,
                scene::ObjectDescription& object) {
  object.kind = scene::ObjectKind::Plane;
  scene::PlaneShape shape;
  bool ok = true;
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
  return ok;
}

// Each type's own keys, after kCommonObjectKeys.
constexpr std::string_view kNurbsPatchKeys[] = {"tessellation", "order",  "knots_u",
                                                "knots_v",      "points", "weights"};
constexpr std::string_view kNurbsModelKeys[] = {"tessellation", "patches"};
constexpr std::string_view kNurbsSphereKeys[] = {"tessellation", "center", "radius"};
constexpr std::string_view kNurbsTorusKeys[] = {"tessellation", "center", "major_radius",
                                                "minor_radius"};
constexpr std::string_view kRevolutionKeys[] = {"tessellation", "profile"};
constexpr std::string_view kTerrainKeys[] = {"tessellation", "heights", "origin", "size"};
constexpr std::string_view kMeshKeys[] = {"file", "y_up_to_z_up"};
constexpr std::string_view kGltfKeys[] = {"file", "y_up_to_z_up"};
constexpr std::string_view kSphereKeys[] = {"tessellation", "center", "radius"};
constexpr std::string_view kPlaneKeys[] = {"point", "normal", "size"};

const ObjectType kObjectTypes[] = {
    {"nurbs_patch", kNurbsPatchKeys, parseNurbsPatch},
    {"nurbs_model", kNurbsModelKeys, parseNurbsModel},
    {"nurbs_sphere", kNurbsSphereKeys, parseNurbsSphere},
    {"nurbs_torus", kNurbsTorusKeys, parseNurbsTorus},
    {"revolution", kRevolutionKeys, parseRevolution},
    {"terrain", kTerrainKeys, parseTerrain},
    {"mesh", kMeshKeys, parseMesh},
    {"gltf", kGltfKeys, parseGltf},
    {"sphere", kSphereKeys, parseSphere},
    {"plane", kPlaneKeys, parsePlane},
};

const std::vector<std::string_view>& objectTypeNames() {
  static const std::vector<std::string_view> names = [] {
    std::vector<std::string_view> out;
    for (const ObjectType& type : kObjectTypes) out.push_back(type.name);
    return out;
  }();
  return names;
}

// The common keys, then the type's.
std::vector<std::string_view> allowedKeys(const ObjectType& type) {
  std::vector<std::string_view> keys(std::begin(kCommonObjectKeys), std::end(kCommonObjectKeys));
  keys.insert(keys.end(), type.keys.begin(), type.keys.end());
  return keys;
}

// `material` names one of `materials` ([0], the default, has no name a file can give).
bool parseMaterialName(YamlDocument& doc, const YAML::Node& node, const std::string& what,
                       const std::vector<scene::Material>& materials, int& material) {
  const auto name = readString(doc, node, what);
  if (!name) return false;
  const auto found = std::find_if(materials.begin(), materials.end(),
                                  [&](const scene::Material& m) { return m.name == *name; });
  if (found != materials.end() && found != materials.begin()) {
    material = static_cast<int>(found - materials.begin());
    return true;
  }
  std::vector<std::string_view> names;
  for (size_t i = 1; i < materials.size(); ++i) names.push_back(materials[i].name);
  std::string message = what + " '" + *name + "' is not defined under 'materials'";
  if (auto suggestion = closestMatch(*name, names))
    message += "; did you mean '" + *suggestion + "'?";
  else if (!names.empty())
    message += "; defined materials are " + listChoices(names);
  doc.error(node, message);
  return false;
}

}  // namespace

std::span<const ObjectType> objectTypes() {
  return kObjectTypes;
}

const ObjectType* findObjectType(std::string_view name) {
  for (const ObjectType& type : kObjectTypes)
    if (type.name == name) return &type;
  return nullptr;
}

std::string objectTypeList() {
  std::string out;
  for (const ObjectType& type : kObjectTypes) {
    if (!out.empty()) out += ", ";
    out += type.name;
  }
  return out;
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
    doc.error(node, "missing key '" + what + ".type' (" + listChoices(objectTypeNames()) + ")");
    return std::nullopt;
  }
  const std::optional<std::string> typeName =
      readChoice(doc, typeNode, what + ".type", objectTypeNames());
  if (!typeName) return std::nullopt;
  const ObjectType& type = *findObjectType(*typeName);
  const std::vector<std::string_view> keys = allowedKeys(type);
  MapReader reader(doc, node, what, keys);

  scene::ObjectDescription object;
  object.source = doc.locate(node);
  object.name = what;
  bool ok = true;
  if (reader.has("name"))
    ok &= assignIfRead(object.name, readString(doc, reader.get("name"), what + ".name"));
  if (reader.has("material"))
    ok &= parseMaterialName(doc, reader.get("material"), what + ".material", materials,
                            object.material);
  if (reader.has("transform"))
    ok &= assignIfRead(object.transform,
                       parseTransform(doc, reader.get("transform"), what + ".transform"));
  ok &= type.parse(doc, reader, what, object);
  if (!ok) return std::nullopt;
  return object;
}

}  // namespace flypath::parse
