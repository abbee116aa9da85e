// The exported glTF against the rules of the glTF 2.0 schema and specification
// (gltf_schema_rules.h, which names the schema file of KhronosGroup/glTF each rule comes from):
// every kind of file the writer makes breaks none of them (constant and animated fov, the
// lens in the extras, KHR_animation_pointer, one frame, gaps between frames, a y-up world);
// and the checker is not vacuous: each rule, broken on purpose in a copy of a good file, is
// reported. Frames whose float times collide are refused by the writer.

#include <cstring>
#include <functional>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "export/format_writers.h"
#include "export/gltf_schema_rules.h"
#include "export/test_cameras.h"

namespace {

using namespace flypath;
using flypath::testing::gltfSchemaProblems;
using nlohmann::json;

exporting::CameraExport cameraSet(bool animated) {
  return flypath::testing::randomCameras(
      {.fixed = {flypath::testing::cameraLookingAlong(0, {1, 2, 3}, {1, 0, 0}, {0, 0, 1}, 50)},
       .endFrame = 30,
       .seed = 5,
       .extent = 20.0,
       .animated = animated});
}

std::string gltfOf(const exporting::CameraExport& cameras) {
  return exporting::writeGltf(cameras).at(0).text;
}

std::string joined(const std::vector<std::string>& problems) {
  std::string text;
  for (const std::string& p : problems) text += p + "\n";
  return text;
}

TEST(GltfSchema, EveryKindOfExportKeepsEveryRule) {
  exporting::CameraExport constant = cameraSet(false);
  exporting::CameraExport animated = cameraSet(true);  // fov pointer channel, lens extras
  exporting::CameraExport one = constant;
  one.frames.resize(1);
  exporting::CameraExport gaps = animated;  // frames 0, 5, 10, ...
  std::erase_if(gaps.frames, [](const path::CameraFrame& f) { return f.frame % 5 != 0; });
  exporting::CameraExport yUp = constant;
  yUp.worldUp = glm::dvec3(0, 1, 0);
  exporting::CameraExport odd = animated;  // 29.97 fps
  odd.fps = 30000.0 / 1001.0;
  const std::vector<std::pair<std::string, exporting::CameraExport>> cases = {
      {"constant", constant}, {"animated", animated}, {"one frame", one},
      {"gaps", gaps},         {"y up", yUp},          {"29.97 fps", odd}};
  for (const auto& [name, cameras] : cases) {
    const std::string text = gltfOf(cameras);
    EXPECT_EQ(joined(gltfSchemaProblems(text)), "") << name;
    // What the cases are about is there.
    const json gltf = json::parse(text);
    EXPECT_EQ(gltf.contains("extensionsUsed"),
              name == "animated" || name == "gaps" || name == "29.97 fps")
        << name;
    EXPECT_EQ(gltf.at("accessors").at(0).at("count"), cameras.frames.size()) << name;
  }
}

// Base64 (RFC 4648) for the buffer mutations below.
std::string base64(const std::vector<std::uint8_t>& bytes) {
  static const char* const digits =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < bytes.size(); i += 3) {
    std::uint32_t v = std::uint32_t(bytes[i]) << 16;
    if (i + 1 < bytes.size()) v |= std::uint32_t(bytes[i + 1]) << 8;
    if (i + 2 < bytes.size()) v |= bytes[i + 2];
    out += digits[(v >> 18) & 63];
    out += digits[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? digits[(v >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? digits[v & 63] : '=';
  }
  return out;
}

// The float at `index` of accessor `accessor` (tightly packed, as the writer packs them).
void setFloat(json& gltf, size_t accessor, size_t index, float value) {
  const std::string uri = gltf["buffers"][0]["uri"];
  const size_t comma = uri.find(',');
  std::vector<std::uint8_t> bytes = flypath::testing::base64Decode(uri.substr(comma + 1));
  const size_t view = gltf["accessors"][accessor]["bufferView"];
  const size_t at = gltf["bufferViews"][view].value("byteOffset", size_t(0)) + 4 * index;
  std::memcpy(bytes.data() + at, &value, 4);
  gltf["buffers"][0]["uri"] = uri.substr(0, comma + 1) + base64(bytes);
}

TEST(GltfSchema, EachBrokenRuleIsReported) {
  const json good = json::parse(gltfOf(cameraSet(true)));
  ASSERT_EQ(joined(flypath::testing::GltfSchemaRules(good).problems()), "");
  // Accessors: 0 times, 1 translations, 2 rotations, 3 fovs; animation 1 is the fov pointer.
  struct Case {
    std::string name;
    std::function<void(json&)> breakIt;
    std::string expected;  // a problem the checker must report
  };
  const std::vector<Case> cases = {
      {"no version", [](json& g) { g["asset"].erase("version"); },
       "/asset/version: a required string (asset.schema.json: required version)"},
      {"bad version", [](json& g) { g["asset"]["version"] = "2"; },
       "/asset/version: matches ^[0-9]+\\.[0-9]+$ (asset.schema.json)"},
      {"no asset", [](json& g) { g.erase("asset"); },
       "/asset: required (glTF.schema.json: required asset)"},
      {"empty nodes", [](json& g) { g["scenes"][0]["nodes"] = json::array(); },
       "/scenes/0/nodes: an array of at least one index (scene.schema.json)"},
      {"scene out of range", [](json& g) { g["scene"] = 3; },
       "/scene: the index names an existing scenes item (glTF 2.0 § Indices and Names)"},
      {"component type", [](json& g) { g["accessors"][1]["componentType"] = 5124; },
       "/accessors/1/componentType: required, one of 5120 5121 5122 5123 5125 5126 "
       "(accessor.schema.json)"},
      {"type", [](json& g) { g["accessors"][1]["type"] = "VEC5"; },
       "/accessors/1/type: required, one of SCALAR VEC2 VEC3 VEC4 MAT2 MAT3 MAT4 "
       "(accessor.schema.json)"},
      {"count", [](json& g) { g["accessors"][1]["count"] = 0; },
       "/accessors/1/count: a required integer >= 1 (accessor.schema.json)"},
      {"too many", [](json& g) { g["accessors"][1]["count"] = 1000; },
       "/accessors/1: its elements fit in its bufferView (glTF 2.0 § Accessors)"},
      {"input without min", [](json& g) { g["accessors"][0].erase("min"); },
       "/animations/0/samplers/0/input: its accessor has min and max (glTF 2.0 § Accessors "
       "Bounds)"},
      {"wrong max", [](json& g) { g["accessors"][0]["max"][0] = 99.0; },
       "/accessors/0/max: the data's own bound, per component (glTF 2.0 § Accessors Bounds)"},
      {"min of two",
       [](json& g) {
         g["accessors"][0]["min"] = {0.0, 1.0};
       },
       "/accessors/0/min: an array of one number per component (accessor.schema.json: min, max)"},
      {"misaligned view",
       [](json& g) {
         g["bufferViews"][1]["byteOffset"] = g["bufferViews"][1]["byteOffset"].get<int>() + 2;
       },
       "/accessors/1: byteOffset and bufferView.byteOffset + byteOffset are multiples of the "
       "component size (glTF 2.0 § Data Alignment)"},
      {"view past the buffer",
       [](json& g) { g["bufferViews"][2]["byteLength"] = g["buffers"][0]["byteLength"]; },
       "/bufferViews/2: byteOffset + byteLength <= the buffer's byteLength (glTF 2.0 § Buffers "
       "and Buffer Views)"},
      {"shared view", [](json& g) { g["accessors"][3]["bufferView"] = 0; },
       "/bufferViews/0: byteStride is defined when two or more accessors use the view "
       "(bufferView.schema.json)"},
      {"buffer length",
       [](json& g) {
         g["buffers"][0]["byteLength"] = g["buffers"][0]["byteLength"].get<int>() + 4;
       },
       "/buffers/0/uri: the data holds byteLength bytes (glTF 2.0 § Buffers)"},
      {"media type",
       [](json& g) {
         std::string uri = g["buffers"][0]["uri"];
         g["buffers"][0]["uri"] = "data:text/plain;base64," + uri.substr(uri.find(',') + 1);
       },
       "/buffers/0/uri: a data URI's media type is application/octet-stream or "
       "application/gltf-buffer, base64 (glTF 2.0 § Buffers)"},
      {"interpolation",
       [](json& g) { g["animations"][0]["samplers"][0]["interpolation"] = "SMOOTH"; },
       "/animations/0/samplers/0/interpolation: LINEAR, STEP or CUBICSPLINE "
       "(animation.sampler.schema.json)"},
      {"times decrease", [](json& g) { setFloat(g, 0, 5, 0.1f); },
       "/animations/0/samplers/0/input: times strictly increasing, time[n + 1] > time[n], at "
       "key 5 (animation.sampler.schema.json)"},
      {"negative time",
       [](json& g) {
         setFloat(g, 0, 0, -1.0f);
         g["accessors"][0]["min"][0] = -1.0;
       },
       "/animations/0/samplers/0/input: time[0] >= 0 (animation.sampler.schema.json)"},
      {"output count",
       [](json& g) { g["accessors"][1]["count"] = g["accessors"][1]["count"].get<int>() - 1; },
       "/animations/0/samplers/0/output: as many elements as the input's "
       "(animation.sampler.schema.json)"},
      {"rotation not unit", [](json& g) { setFloat(g, 2, 4 * 7 + 3, 2.0f); },
       "/animations/0/channels/1: rotation keys are unit quaternions, key 7 (node.schema.json: "
       "rotation)"},
      {"translation as VEC4", [](json& g) { g["animations"][0]["samplers"][0]["output"] = 2; },
       "/animations/0/channels/0: translation keys are a FLOAT VEC3 accessor "
       "(animation.sampler.schema.json)"},
      {"same target twice",
       [](json& g) { g["animations"][0]["channels"][1]["target"]["path"] = "translation"; },
       "/animations/0/channels/1/target: another channel of the animation has this target "
       "(animation.schema.json)"},
      {"unknown path",
       [](json& g) { g["animations"][0]["channels"][0]["target"]["path"] = "position"; },
       "/animations/0/channels/0/target/path: translation, rotation, scale or weights "
       "(animation.channel.target.schema.json)"},
      {"channel sampler", [](json& g) { g["animations"][0]["channels"][0]["sampler"] = 5; },
       "/animations/0/channels/0/sampler: an index into the animation's samplers "
       "(animation.channel.schema.json)"},
      {"no channels", [](json& g) { g["animations"][0]["channels"] = json::array(); },
       "/animations/0/channels: a required array of at least one item (animation.schema.json)"},
      {"pointer with node",
       [](json& g) { g["animations"][1]["channels"][0]["target"]["node"] = 0; },
       "/animations/1/channels/0/target/node: absent when path is pointer "
       "(KHR_animation_pointer)"},
      {"pointer to nothing",
       [](json& g) {
         g["animations"][1]["channels"][0]["target"]["extensions"]["KHR_animation_pointer"]
          ["pointer"] = "/cameras/0/perspective/zfar";
       },
       "/animations/1/channels/0/target: the pointer names a property of the file (RFC 6901)"},
      {"extension not listed", [](json& g) { g.erase("extensionsUsed"); },
       "/animations/1/channels/0/target: KHR_animation_pointer is in extensionsUsed (glTF 2.0 § "
       "Extensions)"},
      {"fov key 0", [](json& g) { setFloat(g, 3, 2, 0.0f); },
       "/animations/1/channels/0: yfov keys > 0 (camera.perspective.schema.json)"},
      {"yfov 0", [](json& g) { g["cameras"][0]["perspective"]["yfov"] = 0.0; },
       "/cameras/0/perspective/yfov: a number > 0 (camera.perspective.schema.json)"},
      {"no znear", [](json& g) { g["cameras"][0]["perspective"].erase("znear"); },
       "/cameras/0/perspective/znear: required (camera.perspective.schema.json)"},
      {"aspect", [](json& g) { g["cameras"][0]["perspective"]["aspectRatio"] = -1.5; },
       "/cameras/0/perspective/aspectRatio: a number > 0 (camera.perspective.schema.json)"},
      {"zfar", [](json& g) { g["cameras"][0]["perspective"]["zfar"] = 0.001; },
       "/cameras/0/perspective/zfar: greater than znear (camera.perspective.schema.json)"},
      {"camera type", [](json& g) { g["cameras"][0]["type"] = "fisheye"; },
       "/cameras/0/type: required, perspective or orthographic (camera.schema.json)"},
      {"node camera", [](json& g) { g["nodes"][0]["camera"] = 1; },
       "/nodes/0/camera: the index names an existing cameras item (glTF 2.0 § Indices and "
       "Names)"},
      {"rotation of 3",
       [](json& g) {
         g["nodes"][0]["rotation"] = {0.0, 0.0, 1.0};
       },
       "/nodes/0/rotation: an array of 4 numbers (node.schema.json)"},
      {"rotation not unit in node",
       [](json& g) {
         g["nodes"][0]["rotation"] = {0.0, 0.0, 0.6, 0.6};
       },
       "/nodes/0/rotation: a unit quaternion (node.schema.json)"},
      {"matrix and TRS",
       [](json& g) { g["nodes"][0]["matrix"] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}; },
       "/nodes/0: matrix is never given with translation, rotation or scale (node.schema.json: "
       "not)"},
      {"name", [](json& g) { g["nodes"][0]["name"] = 7; },
       "/nodes/0/name: is a string (glTFChildOfRootProperty.schema.json)"},
  };
  for (const Case& c : cases) {
    json broken = good;
    c.breakIt(broken);
    const std::vector<std::string> problems = flypath::testing::GltfSchemaRules(broken).problems();
    EXPECT_NE(std::find(problems.begin(), problems.end(), c.expected), problems.end())
        << c.name << ": expected\n  " << c.expected << "\ngot\n"
        << joined(problems);
  }
}

// Past 2^23 frames two frames can round to one float time: the writer refuses, with the frames.
TEST(GltfSchema, FramesWhoseFloatTimesCollideAreRefused) {
  exporting::CameraExport cameras = cameraSet(false);
  cameras.frames.resize(2);
  cameras.fps = 1.0;
  cameras.frames[0].frame = 16777216;  // 2^24: the float after it is 2^24 + 2
  cameras.frames[1].frame = 16777217;
  try {
    exporting::writeGltf(cameras);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(),
                 "--frames: error: glTF keeps animation times as 32-bit floats, and frames "
                 "16777216 and 16777217 at 1 fps round to the same time (16777216 s), where "
                 "glTF's times must increase; export a range of frames that ends earlier "
                 "(--frames)");
  }
}

}  // namespace
