#include "parse/scene_loader.h"

#include <cctype>
#include <filesystem>
#include <limits>

#include "geometry/mesh_import.h"
#include "parse/scene_objects.h"
#include "parse/scene_values.h"

namespace flypath::parse {

namespace {

constexpr std::string_view kSceneKeys[] = {"description", "render",      "materials",
                                           "lights",      "environment", "objects"};
constexpr std::string_view kEnvironmentKeys[] = {"color", "file", "intensity", "rotation"};
constexpr std::string_view kRenderKeys[] = {"width",       "height",     "spp",
                                            "max_bounces", "background", "seed",
                                            "seed_mode",   "exposure",   "shutter"};
constexpr std::string_view kMaterialKeys[] = {"color", "roughness", "metallic", "emission"};
constexpr std::string_view kSunKeys[] = {"type", "direction", "color", "intensity", "angle"};
constexpr std::string_view kPointKeys[] = {"type", "position", "color", "intensity"};

// render.exposure: `auto` (metered over the sequence) or a number of stops from -64 to 64.
void readExposure(YamlDocument& doc, const YAML::Node& node, scene::RenderSettings& render) {
  const char* const allowed =
      "it must be auto (metered over the sequence) or a number of stops from -64 to 64";
  if (node.IsScalar() && node.Tag() != "!" && node.Scalar() == "auto") {
    render.autoExposure = true;
    return;
  }
  if (node.IsScalar() && node.Tag() != "!" && !node.Scalar().empty() &&
      std::isalpha(static_cast<unsigned char>(node.Scalar()[0]))) {
    doc.error(node, "render.exposure '" + node.Scalar() + "' is not an exposure; " + allowed);
    return;
  }
  if (auto v = readNumberIn(doc, node, "render.exposure", -64, 64, false, allowed))
    render.exposure = *v;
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
  if (reader.has("shutter"))
    if (auto v = readNumberIn(doc, reader.get("shutter"), "render.shutter", 0, 1, false,
                              "the shutter is open a fraction of the frame interval, from 0 "
                              "(no motion blur) to 1"))
      render.shutter = *v;
  if (reader.has("exposure")) readExposure(doc, reader.get("exposure"), render);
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
  if (reader.has("color") && reader.get("color").IsMap()) {
    // {texture: wood.png}: a texture in place of a constant colour.
    const YAML::Node colorNode = reader.get("color");
    MapReader texture(doc, colorNode, what + ".color", {"texture"});
    if (const auto fileNode = texture.require("texture")) {
      if (const auto file = readString(doc, *fileNode, what + ".color.texture")) {
        material.colorTexture = geometry::resolveMeshPath(doc.fileName(), *file).string();
        material.color = glm::dvec3(1.0);
        std::error_code ec;
        if (!std::filesystem::is_regular_file(material.colorTexture, ec)) {
          doc.error(*fileNode, what + ".color.texture '" + *file + "' does not exist (looked for " +
                                   material.colorTexture +
                                   "; texture paths are relative to the scene file)");
          ok = false;
        }
      } else {
        ok = false;
      }
    } else {
      ok = false;
    }
  } else if (reader.has("color")) {
    take(readColor(doc, reader.get("color"), what + ".color"), material.color);
  }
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

// environment: {color: [r, g, b]} or {file: sky.exr, intensity: 1, rotation: 0}. The map's
// texels are read (and checked) by buildScene.
void parseEnvironment(YamlDocument& doc, const YAML::Node& node, scene::Environment& environment) {
  MapReader reader(doc, node, "environment", kEnvironmentKeys);
  if (!reader.valid()) return;
  environment.source = doc.locate(node);
  if (reader.has("color") == reader.has("file")) {
    doc.error(node,
              "environment must give exactly one of 'color' (a constant sky, linear RGB "
              "radiance) or 'file' (an equirectangular map: EXR, HDR, any format OpenImageIO "
              "reads)");
    return;
  }
  if (reader.has("color")) {
    if (reader.has("rotation"))
      doc.error(reader.get("rotation"),
                "environment.rotation turns a map; a constant colour has nothing to turn");
    if (auto color = readColor(doc, reader.get("color"), "environment.color")) {
      environment.kind = scene::Environment::Kind::Color;
      environment.color = *color;
    }
  } else {
    const YAML::Node fileNode = reader.get("file");
    if (auto file = readString(doc, fileNode, "environment.file")) {
      environment.source = doc.locate(fileNode);
      environment.file = geometry::resolveMeshPath(doc.fileName(), *file).string();
      std::error_code ec;
      if (!std::filesystem::is_regular_file(environment.file, ec))
        doc.error(fileNode, "environment.file '" + *file + "' does not exist (looked for " +
                                environment.file + "; paths are relative to the scene file)");
      else
        environment.kind = scene::Environment::Kind::Map;
    }
    if (reader.has("rotation"))
      if (auto v = readNumberIn(doc, reader.get("rotation"), "environment.rotation", -360, 360,
                                false, "the rotation about z is in degrees, from -360 to 360"))
        environment.rotationDegrees = *v;
  }
  if (reader.has("intensity"))
    if (auto v = readNumberIn(doc, reader.get("intensity"), "environment.intensity", 0,
                              std::numeric_limits<double>::max(), false,
                              "the intensity scales the radiance; it must be 0 or more"))
      environment.intensity = *v;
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
  if (top.has("environment")) parseEnvironment(doc, top.get("environment"), scene.environment);
  if (const auto objects = top.require("objects")) {
    if (!objects->IsSequence()) {
      doc.error(*objects, "objects must be a list of objects (" + objectTypeList() + ")");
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
