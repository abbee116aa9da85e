// parse::parseSceneDescription and parse::loadScene: scene files from strings, every bad input
// with its whole located message, and the bundled scenes/*.yaml.

#include "parse/scene_loader.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/error.h"
#include "image/radiance_image.h"
#include "parse/scene_objects.h"
#include "parse/yaml_document.h"

namespace flypath::parse {
namespace {

scene::SceneDescription parse(const std::string& text, const std::string& name = "s.yaml") {
  YamlDocument doc = YamlDocument::fromString(text, name);
  return parseSceneDescription(doc);
}

// The whole error text of parsing `text` as s.yaml, or "no error".
std::string errorOf(const std::string& text) {
  try {
    parse(text);
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

// The whole error text of parsing and building, or "no error".
std::string buildErrorOf(const std::string& text, const std::string& name = "s.yaml") {
  try {
    scene::buildScene(parse(text, name));
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

const std::string kPatch = R"(objects:
  - type: nurbs_patch
    order: [2, 2]
    points: [[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 0]]]
)";

TEST(SceneLoader, ReadsEveryTopLevelKey) {
  const scene::SceneDescription s = parse(R"(description: all of it
render: {width: 320, height: 200, spp: 4, max_bounces: 2, background: [0.1, 0.2, 0.3],
         seed: 7, seed_mode: fixed, exposure: -1.5}
materials:
  clay: {color: [0.8, 0.7, 0.6], roughness: 0.6}
  metal: {color: [0.9, 0.9, 0.9], metallic: 1, roughness: 0.2}
  lamp: {color: [0, 0, 0], emission: [4, 4, 4]}
lights:
  - {type: sun, direction: [0, 0, -2], color: [1, 0.5, 0.25], intensity: 3, angle: 0.5}
  - {type: point, position: [0, 0, 10], intensity: 200}
objects:
  - {type: sphere, center: [0, 0, 1], radius: 1, material: lamp}
  - {type: plane, point: [0, 0, 0], normal: [0, 0, 3], size: 100, material: clay,
     transform: {translate: [1, 2, 3], rotate: [0, 0, 90], scale: 2}}
)");
  EXPECT_EQ(s.render.width, 320);
  EXPECT_EQ(s.render.height, 200);
  EXPECT_EQ(s.render.samplesPerPixel, 4);
  EXPECT_EQ(s.render.maxBounces, 2);
  EXPECT_EQ(s.render.background, glm::dvec3(0.1, 0.2, 0.3));
  EXPECT_EQ(s.render.seed, 7u);
  EXPECT_EQ(s.render.seedMode, scene::RenderSettings::SeedMode::Fixed);
  EXPECT_EQ(s.render.exposure, -1.5);
  ASSERT_EQ(s.materials.size(), 4u);  // the default material first
  EXPECT_EQ(s.materials[2].name, "metal");
  EXPECT_EQ(s.materials[2].metallic, 1.0);
  EXPECT_EQ(s.materials[3].emission, glm::dvec3(4.0));
  ASSERT_EQ(s.lights.size(), 2u);
  EXPECT_EQ(s.lights[0].type, scene::LightType::Sun);
  EXPECT_EQ(s.lights[0].direction, glm::dvec3(0, 0, -1));  // normalized
  EXPECT_EQ(s.lights[0].angleDegrees, 0.5);
  EXPECT_EQ(s.lights[1].type, scene::LightType::Point);
  EXPECT_EQ(s.lights[1].intensity, 200.0);
  ASSERT_EQ(s.objects.size(), 2u);
  EXPECT_EQ(s.objects[0].material, 3);
  EXPECT_EQ(s.objects[0].source.line, 12);
  const auto& plane = std::get<scene::PlaneShape>(s.objects[1].shape);
  EXPECT_EQ(plane.normal, glm::dvec3(0, 0, 1));
  // Scale 2, rotate 90 degrees about z, translate: (1, 0, 0) -> (1, 4, 3).
  const glm::dvec4 p = s.objects[1].transform.worldFromObject() * glm::dvec4(1, 0, 0, 1);
  EXPECT_NEAR(p.x, 1.0, 1e-15);
  EXPECT_NEAR(p.y, 4.0, 1e-15);
  EXPECT_NEAR(p.z, 3.0, 1e-15);
}

TEST(SceneLoader, DefaultsWhereKeysAreLeftOut) {
  const scene::SceneDescription s = parse(kPatch);
  EXPECT_EQ(s.render.width, 1280);
  EXPECT_EQ(s.render.height, 720);
  ASSERT_EQ(s.objects.size(), 1u);
  EXPECT_EQ(s.objects[0].material, 0);
  EXPECT_EQ(s.objects[0].name, "objects[0]");
  const auto& nurbs = std::get<scene::NurbsShape>(s.objects[0].shape);
  ASSERT_EQ(nurbs.patches.size(), 1u);
  EXPECT_EQ(nurbs.patches[0].countU, 2);
  EXPECT_EQ(nurbs.patches[0].countV, 2);
  EXPECT_EQ(nurbs.patches[0].knotsU, (spline::KnotVector{0, 0, 1, 1}));
  // A thousandth of the control grid's diagonal.
  EXPECT_NEAR(nurbs.tessellation.tolerance, 1e-3 * std::sqrt(2.0), 1e-15);
}

TEST(SceneLoader, ExplicitKnotsAndWeights) {
  const scene::SceneDescription s = parse(R"(objects:
  - type: nurbs_patch
    order: [2, 3]
    knots_u: uniform
    knots_v: [0, 0, 0, 2, 2, 2]
    points: [[[0, 0, 0], [0, 1, 0], [0, 2, 0]], [[1, 0, 0], [1, 1, 1], [1, 2, 0]]]
    weights: [[1, 2, 1], [1, 0.5, 1]]
    tessellation: {resolution: [8, 16]}
)");
  const auto& nurbs = std::get<scene::NurbsShape>(s.objects[0].shape);
  EXPECT_EQ(nurbs.patches[0].knotsU, (spline::KnotVector{0, 1, 2, 3}));
  EXPECT_EQ(nurbs.patches[0].knotsV, (spline::KnotVector{0, 0, 0, 2, 2, 2}));
  EXPECT_EQ(nurbs.patches[0].weights, (std::vector<double>{1, 2, 1, 1, 0.5, 1}));
  EXPECT_EQ(nurbs.tessellation.resolution, 16);
  EXPECT_EQ(nurbs.tessellation.tolerance, 0.0);
}

// --- Bad input: every message whole -------------------------------------------------------

TEST(SceneLoaderErrors, UnknownKeysWithSuggestions) {
  EXPECT_EQ(errorOf("rendr: {}\n" + kPatch),
            "s.yaml:1:1: error: unknown key 'rendr' in the scene; did you mean 'render'?");
  EXPECT_EQ(errorOf("render: {widht: 5}\n" + kPatch),
            "s.yaml:1:10: error: unknown key 'widht' in render; did you mean 'width'?");
  EXPECT_EQ(errorOf("objects:\n  - {type: sphere, center: [0,0,0], radius: 1, radus: 2}\n"),
            "s.yaml:2:48: error: unknown key 'radus' in objects[0]; did you mean 'radius'?");
  EXPECT_EQ(errorOf("objects:\n  - {type: sphere, center: [0,0,0], radius: 1, knots_u: 2}\n"),
            "s.yaml:2:48: error: unknown key 'knots_u' in objects[0]; allowed keys are 'type', "
            "'name', 'material', 'transform', 'tessellation', 'center' or 'radius'");
}

TEST(SceneLoaderErrors, UnknownObjectTypeAndMaterial) {
  EXPECT_EQ(errorOf("objects:\n  - {type: spere, center: [0,0,0], radius: 1}\n"),
            "s.yaml:2:12: error: objects[0].type 'spere' is not known; it must be 'nurbs_patch', "
            "'nurbs_model', 'nurbs_sphere', 'nurbs_torus', 'revolution', 'terrain', 'mesh', "
            "'gltf', 'sphere' or 'plane' (did you mean 'sphere'?)");
  EXPECT_EQ(errorOf("materials: {clay: {}}\nobjects:\n  - {type: sphere, center: [0,0,0], "
                    "radius: 1, material: cly}\n"),
            "s.yaml:3:58: error: objects[0].material 'cly' is not defined under 'materials'; "
            "did you mean 'clay'?");
}

TEST(SceneLoaderErrors, RaggedGridWrongKnotsAndWeights) {
  EXPECT_EQ(errorOf("objects:\n  - type: nurbs_patch\n    points: [[[0,0,0], [0,1,0]], "
                    "[[1,0,0]]]\n"),
            "s.yaml:3:34: error: objects[0].points[1] has 1 points but row 0 has 2; the "
            "control grid must be rectangular");
  EXPECT_EQ(errorOf("objects:\n  - type: nurbs_patch\n    order: 2\n    knots_u: [0, 0, 1]\n"
                    "    points: [[[0,0,0], [0,1,0]], [[1,0,0], [1,1,0]]]\n"),
            "s.yaml:4:14: error: objects[0].knots_u: order 2 with 2 control points needs "
            "L+m+1 = 4 knots, got 3");
  EXPECT_EQ(errorOf("objects:\n  - type: nurbs_patch\n    order: 2\n    knots_v: [0, 0, 1, 0.5]\n"
                    "    points: [[[0,0,0], [0,1,0]], [[1,0,0], [1,1,0]]]\n"),
            "s.yaml:4:14: error: objects[0].knots_v: knots must be non-decreasing, but knot 3 "
            "(0.5) is less than knot 2 (1)");
  EXPECT_EQ(errorOf(kPatch + "    weights: [[1, 1], [1, 0]]\n"),
            "s.yaml:5:27: error: objects[0].weights[1][1] is 0; weights must be greater than 0");
  EXPECT_EQ(errorOf(kPatch + "    weights: [[1, 1], [1]]\n"),
            "s.yaml:5:23: error: objects[0].weights[1] has 1 weights; it needs 2, one per "
            "control point of the row");
  EXPECT_EQ(errorOf(kPatch + "    order: [3, 2]\n"),
            "s.yaml:5:5: error: duplicate key 'order' in objects[0]");
}

TEST(SceneLoaderErrors, TessellationLimits) {
  EXPECT_EQ(errorOf(kPatch + "    tessellation: {tolerance: 0}\n"),
            "s.yaml:5:31: error: objects[0].tessellation.tolerance 0 is out of range; the "
            "tolerance is a distance in scene units, greater than 0");
  EXPECT_EQ(errorOf(kPatch + "    tessellation: {tolerance: -1}\n"),
            "s.yaml:5:31: error: objects[0].tessellation.tolerance -1 is out of range; the "
            "tolerance is a distance in scene units, greater than 0");
  EXPECT_EQ(errorOf(kPatch + "    tessellation: {resolution: 1000000}\n"),
            "s.yaml:5:32: error: objects[0].tessellation.resolution 1000000 is out of range; "
            "it must be from 1 to 4096");
  EXPECT_EQ(errorOf(kPatch + "    tessellation: {resolution: 8, tolerance: 0.1}\n"),
            "s.yaml:5:19: error: objects[0].tessellation must give exactly one of 'tolerance' "
            "(the largest distance between surface and triangles) or 'resolution' (a fixed "
            "grid)");
}

TEST(SceneLoader, ExposureIsAutoOrStops) {
  const scene::SceneDescription metered = parse("render: {exposure: auto}\n" + kPatch);
  EXPECT_TRUE(metered.render.autoExposure);
  const scene::SceneDescription fixed = parse("render: {exposure: 2.5}\n" + kPatch);
  EXPECT_FALSE(fixed.render.autoExposure);
  EXPECT_EQ(fixed.render.exposure, 2.5);
  EXPECT_FALSE(parse(kPatch).render.autoExposure);  // default: 0 stops, fixed
  EXPECT_EQ(parse(kPatch).render.exposure, 0.0);
}

TEST(SceneLoaderErrors, ExposureThatIsNeitherAutoNorStops) {
  const std::string allowed =
      "it must be auto (metered over the sequence) or a number of stops from -64 to 64";
  EXPECT_EQ(errorOf("render: {exposure: automatic}\n" + kPatch),
            "s.yaml:1:20: error: render.exposure 'automatic' is not an exposure; " + allowed);
  EXPECT_EQ(errorOf("render: {exposure: 65}\n" + kPatch),
            "s.yaml:1:20: error: render.exposure 65 is out of range; " + allowed);
  EXPECT_EQ(errorOf("render: {exposure: [1]}\n" + kPatch),
            "s.yaml:1:20: error: render.exposure must be a number, got a list");
}

TEST(SceneLoaderErrors, ValuesOutOfRange) {
  EXPECT_EQ(errorOf("render: {spp: 0}\n" + kPatch),
            "s.yaml:1:15: error: render.spp 0 is out of range; it must be from 1 to 65536");
  EXPECT_EQ(errorOf("render: {width: 100000}\n" + kPatch),
            "s.yaml:1:17: error: render.width 100000 is out of range; it must be from 1 to "
            "16384");
  EXPECT_EQ(errorOf("render: {background: [0, .nan, 0]}\n" + kPatch),
            "s.yaml:1:26: error: render.background[1] is .nan; it must be a finite number");
  EXPECT_EQ(errorOf("materials: {m: {color: [1.5, 0, 0]}}\n" + kPatch),
            "s.yaml:1:24: error: materials.m.color has a component above 1; an albedo is a "
            "fraction of light, 0 to 1");
  EXPECT_EQ(errorOf("materials: {m: {roughness: 2}}\n" + kPatch),
            "s.yaml:1:28: error: materials.m.roughness 2 is out of range; roughness is from 0 "
            "(mirror) to 1");
  EXPECT_EQ(errorOf("lights: [{type: sun}]\n" + kPatch),
            "s.yaml:1:10: error: missing key 'lights[0].direction'");
  EXPECT_EQ(errorOf("lights: [{type: spot, position: [0, 0, 0]}]\n" + kPatch),
            "s.yaml:1:17: error: lights[0].type 'spot' is not known; it must be 'sun' or "
            "'point'");
  EXPECT_EQ(errorOf("objects:\n  - {type: sphere, center: [0,0,0], radius: -1}\n"),
            "s.yaml:2:45: error: objects[0].radius -1 is out of range; the radius must be "
            "greater than 0");
  EXPECT_EQ(errorOf("objects:\n  - {type: plane, normal: [0, 0, 0]}\n"),
            "s.yaml:2:27: error: objects[0].normal is the zero vector; it must give a "
            "direction");
  EXPECT_EQ(errorOf("objects:\n  - {type: plane, transform: {scale: 0}}\n"),
            "s.yaml:2:38: error: objects[0].transform.scale has a zero factor; it would "
            "flatten the object");
  EXPECT_EQ(errorOf("objects:\n  - {type: nurbs_torus, major_radius: 1, minor_radius: 2}\n"),
            "s.yaml:2:56: error: objects[0].minor_radius 2 must be less than major_radius 1 (a "
            "ring torus)");
  EXPECT_EQ(errorOf("render: {}\n"), "s.yaml:1:1: error: missing key 'objects'");
}

TEST(SceneLoaderErrors, ReportsEveryProblemOfTheFile) {
  EXPECT_EQ(errorOf("render: {spp: -1, height: 0}\nobjects: 3\n"),
            "s.yaml:1:15: error: render.spp -1 is out of range; it must be from 1 to 65536\n"
            "s.yaml:1:27: error: render.height 0 is out of range; it must be from 1 to 16384\n"
            "s.yaml:2:10: error: objects must be a list of objects (nurbs_patch, nurbs_model, "
            "nurbs_sphere, nurbs_torus, revolution, terrain, mesh, gltf, sphere, plane)");
}

TEST(SceneLoaderErrors, MissingMeshFile) {
  EXPECT_EQ(errorOf("objects:\n  - {type: mesh, file: no/such.obj}\n"),
            "s.yaml:2:24: error: objects[0].file 'no/such.obj' does not exist (looked for "
            "no/such.obj; mesh paths are relative to the scene file)");
}

// A malformed mesh is found when the scene is built, and reported at its object's entry.
TEST(SceneLoaderErrors, UnreadableMeshAtItsEntry) {
  const std::filesystem::path folder =
      std::filesystem::temp_directory_path() / "flypath_scene_loader_test";
  std::filesystem::create_directories(folder);
  std::ofstream(folder / "broken.obj") << "v 0 0 0\nv 1 0\nf 1 2 3\n";
  const std::string error =
      buildErrorOf("objects:\n  - {type: mesh, file: broken.obj}\n", (folder / "s.yaml").string());
  EXPECT_EQ(error.rfind((folder / "s.yaml").string() + ":2:5: error: ", 0), 0u) << error;
  std::filesystem::remove_all(folder);
}

// --- The environment ------------------------------------------------------------------------

TEST(SceneLoader, ReadsTheEnvironment) {
  const scene::SceneDescription c =
      parse("environment: {color: [0.2, 0.3, 0.5], intensity: 2}\n" + kPatch);
  EXPECT_EQ(c.environment.kind, scene::Environment::Kind::Color);
  EXPECT_EQ(c.environment.color, glm::dvec3(0.2, 0.3, 0.5));
  EXPECT_EQ(c.environment.intensity, 2.0);
  EXPECT_EQ(parse(kPatch).environment.kind, scene::Environment::Kind::None);

  const std::filesystem::path folder =
      std::filesystem::temp_directory_path() / "flypath_scene_loader_environment";
  std::filesystem::create_directories(folder);
  image::RadianceImage map;
  map.width = 4;
  map.height = 2;
  map.rgb.assign(24, 0.5f);
  map.rgb[3 * 5 + 1] = 7.0f;
  image::writeRadianceImage((folder / "sky.exr").string(), map);
  const std::string text = "environment: {file: sky.exr, intensity: 0.5, rotation: -90}\n" + kPatch;
  std::ofstream((folder / "s.yaml").string()) << text;
  const scene::Scene built = loadScene((folder / "s.yaml").string());
  EXPECT_EQ(built.environment.kind, scene::Environment::Kind::Map);
  EXPECT_EQ(built.environment.file, (folder / "sky.exr").string());
  EXPECT_EQ(built.environment.intensity, 0.5);
  EXPECT_EQ(built.environment.rotationDegrees, -90.0);
  EXPECT_EQ(built.environment.source.line, 1);
  EXPECT_EQ(built.environment.source.column, 21);
  ASSERT_EQ(built.environment.width, 4);
  ASSERT_EQ(built.environment.height, 2);
  EXPECT_EQ(built.environment.rgb, map.rgb);
  std::filesystem::remove_all(folder);
}

TEST(SceneLoaderErrors, BadEnvironments) {
  EXPECT_EQ(errorOf("environment: {color: [1, 1, 1], file: sky.exr}\n" + kPatch),
            "s.yaml:1:14: error: environment must give exactly one of 'color' (a constant sky, "
            "linear RGB radiance) or 'file' (an equirectangular map: EXR, HDR, any format "
            "OpenImageIO reads)");
  EXPECT_EQ(errorOf("environment: {}\n" + kPatch),
            "s.yaml:1:14: error: environment must give exactly one of 'color' (a constant sky, "
            "linear RGB radiance) or 'file' (an equirectangular map: EXR, HDR, any format "
            "OpenImageIO reads)");
  EXPECT_EQ(errorOf("environment: {color: [1, -1, 1]}\n" + kPatch),
            "s.yaml:1:22: error: environment.color has a negative component; colours are "
            "linear RGB values >= 0");
  EXPECT_EQ(errorOf("environment: {color: [1, 1, 1], rotation: 5}\n" + kPatch),
            "s.yaml:1:43: error: environment.rotation turns a map; a constant colour has "
            "nothing to turn");
  EXPECT_EQ(errorOf("environment: {color: [1, 1, 1], intensity: -2}\n" + kPatch),
            "s.yaml:1:44: error: environment.intensity -2 is out of range; the intensity "
            "scales the radiance; it must be 0 or more");
  EXPECT_EQ(errorOf("environment: {file: no/sky.exr}\n" + kPatch),
            "s.yaml:1:21: error: environment.file 'no/sky.exr' does not exist (looked for "
            "no/sky.exr; paths are relative to the scene file)");
  EXPECT_EQ(errorOf("environment: {colour: [1, 1, 1]}\n" + kPatch),
            "s.yaml:1:14: error: environment must give exactly one of 'color' (a constant sky, "
            "linear RGB radiance) or 'file' (an equirectangular map: EXR, HDR, any format "
            "OpenImageIO reads)\n"
            "s.yaml:1:15: error: unknown key 'colour' in environment; did you mean 'color'?");
  EXPECT_EQ(errorOf("environment: [1, 1, 1]\n" + kPatch),
            "s.yaml:1:14: error: environment must be a mapping of keys to values, got a list");
}

// An EXR with NaN or negative texels is bad input: a located error when the scene is built,
// before anything renders.
TEST(SceneLoaderErrors, EnvironmentMapWithNanOrNegativeTexels) {
  const std::filesystem::path folder =
      std::filesystem::temp_directory_path() / "flypath_scene_loader_bad_environment";
  std::filesystem::create_directories(folder);
  const std::string scenePath = (folder / "s.yaml").string();
  std::ofstream(scenePath) << "environment: {file: sky.exr}\n" + kPatch;
  for (float bad : {std::nanf(""), -0.25f, std::numeric_limits<float>::infinity()}) {
    image::RadianceImage map;
    map.width = 4;
    map.height = 2;
    map.rgb.assign(24, 1.0f);
    map.rgb[3 * 6 + 2] = bad;  // x 2, y 1
    map.rgb[3 * 7 + 0] = bad;
    image::writeRadianceImage((folder / "sky.exr").string(), map);
    EXPECT_EQ(buildErrorOf("environment: {file: sky.exr}\n" + kPatch, scenePath),
              scenePath + ":1:21: error: environment.file '" + (folder / "sky.exr").string() +
                  "' has 2 values that are negative, infinite or NaN (the first in the texel at "
                  "x 2, y 1); an environment map holds radiance, finite and >= 0")
        << bad;
  }
  // Not an image at all.
  std::ofstream((folder / "sky.exr").string()) << "not an EXR";
  const std::string error = buildErrorOf("environment: {file: sky.exr}\n" + kPatch, scenePath);
  EXPECT_EQ(error.rfind(scenePath + ":1:21: error: environment.file '" +
                            (folder / "sky.exr").string() + "' cannot be read as an image",
                        0),
            0u)
      << error;
  std::filesystem::remove_all(folder);
}

// --- The object type table -----------------------------------------------------------------

// Every type of the table, with each of its keys, is in README.md's scene section: the
// types are written once in code, and the documentation cannot silently fall behind.
TEST(ObjectTypes, ReadmeListsEveryTypeAndKey) {
  std::ifstream in(std::filesystem::path(FLYPATH_SOURCE_DIR) / "README.md");
  ASSERT_TRUE(in) << "README.md not found";
  const std::string readme((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t begin = readme.find("## Scene files");
  ASSERT_NE(begin, std::string::npos);
  const std::string section = readme.substr(begin, readme.find("\n## ", begin + 1) - begin);
  ASSERT_GE(objectTypes().size(), 9u);
  for (const ObjectType& type : objectTypes()) {
    const size_t at = section.find("type: " + std::string(type.name));
    EXPECT_NE(at, std::string::npos) << type.name << " is not in README's scene section";
    for (std::string_view key : type.keys)
      EXPECT_NE(section.find(std::string(key) + ":"), std::string::npos)
          << type.name << "." << key << " is not in README's scene section";
  }
}

// A type's keys are what the loader accepts: each is allowed, a stranger is not, and the
// message lists exactly the common keys and the type's own.
TEST(ObjectTypes, KeysComeFromTheTable) {
  for (const ObjectType& type : objectTypes()) {
    const std::string text = "objects:\n  - {type: " + std::string(type.name) + ", zzz: 1}\n";
    std::string expected = "allowed keys are ";
    std::vector<std::string_view> keys(std::begin(kCommonObjectKeys), std::end(kCommonObjectKeys));
    keys.insert(keys.end(), type.keys.begin(), type.keys.end());
    expected += listChoices(keys);
    EXPECT_NE(errorOf(text).find("unknown key 'zzz' in objects[0]; " + expected), std::string::npos)
        << type.name << ": " << errorOf(text);
  }
  EXPECT_EQ(findObjectType("sphere")->name, "sphere");
  EXPECT_EQ(findObjectType("spere"), nullptr);
}

// --- The bundled scenes ---------------------------------------------------------------------

TEST(BundledScenes, AllLoad) {
  const std::filesystem::path folder = std::filesystem::path(FLYPATH_SOURCE_DIR) / "scenes";
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    if (entry.path().extension() != ".yaml") continue;
    ++count;
    try {
      const scene::SceneDescription s = loadSceneDescription(entry.path().string());
      EXPECT_FALSE(s.objects.empty()) << entry.path();
    } catch (const Error& e) {
      ADD_FAILURE() << e.what();
    }
  }
  EXPECT_GE(count, 5);
}

}  // namespace
}  // namespace flypath::parse
