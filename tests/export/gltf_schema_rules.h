#pragma once

// The rules of the glTF 2.0 schema, and of the specification's text, for every kind of object
// flypath's glTF export writes, as code: Debian packages no glTF validator and the schema's
// files are not copied into this repository. Each rule names where it comes from: a schema
// file of KhronosGroup/glTF, specification/2.0/schema/ (for example "accessor.schema.json:
// required componentType, count, type"), the KHR_animation_pointer extension's schema
// (extensions/2.0/Khronos/KHR_animation_pointer/schema/), or a section of the glTF 2.0
// specification (registry.khronos.org/glTF/specs/2.0/glTF-2.0.html, "§ Accessors Bounds").
//
// gltfSchemaProblems(text) lists every rule the file breaks, as "where: rule (source)"; an
// empty list is a valid file as far as these rules go. Checked: the root (asset and version,
// arrays with at least one item, extensionsUsed, scene -> scenes), scenes, nodes (ids, TRS
// shapes, unit rotation, no matrix on an animated node), cameras (type, perspective, yfov,
// znear, aspectRatio, zfar), buffers (byteLength, the data URI's media type and length),
// bufferViews (ids, lengths, ranges, stride), accessors (componentType, type, count, offsets,
// alignment, range, min/max shapes and values, finite floats), and animations (samplers'
// input/output, interpolation, times >= 0 and strictly increasing, output counts and types,
// channel targets and paths, unit rotation keys, KHR_animation_pointer pointers). Objects
// flypath does not write (meshes, materials, textures, images, samplers, skins) are not
// checked beyond the root's "at least one item".

#include <cmath>
#include <cstdint>
#include <cstring>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/base64.h"

namespace flypath::testing {

class GltfSchemaRules {
 public:
  explicit GltfSchemaRules(const nlohmann::json& gltf) : g_(gltf) {}

  std::vector<std::string> problems() {
    if (!g_.is_object()) {
      fail("/", "the root is an object (glTF.schema.json: type object)");
      return problems_;
    }
    checkRoot();
    checkBuffers();
    checkBufferViews();
    checkAccessors();
    checkCameras();
    checkNodes();
    checkScenes();
    checkAnimations();
    return problems_;
  }

 private:
  using json = nlohmann::json;

  void fail(const std::string& where, const std::string& rule) {
    problems_.push_back(where + ": " + rule);
  }

  // The items of a top-level array, or none.
  const json& array(const char* key) const {
    static const json empty = json::array();
    return g_.contains(key) && g_[key].is_array() ? g_[key] : empty;
  }

  // glTFid.schema.json: an integer >= 0; and it must name an existing object.
  bool isId(const json& object, const char* key, const char* arrayKey, const std::string& where) {
    if (!object.contains(key)) return false;
    const json& v = object[key];
    if (!v.is_number_integer() || v.get<long long>() < 0) {
      fail(where + "/" + key, "an index is an integer >= 0 (glTFid.schema.json)");
      return false;
    }
    if (v.get<size_t>() >= array(arrayKey).size()) {
      fail(where + "/" + key, std::string("the index names an existing ") + arrayKey +
                                  " item (glTF 2.0 § Indices and Names)");
      return false;
    }
    return true;
  }

  // glTFProperty.schema.json: extensions is an object of objects (extension.schema.json);
  // glTFChildOfRootProperty.schema.json: name is a string.
  void checkProperty(const json& object, const std::string& where, bool childOfRoot) {
    if (!object.is_object()) {
      fail(where, "is an object (its schema: type object)");
      return;
    }
    if (object.contains("extensions")) {
      const json& e = object["extensions"];
      if (!e.is_object())
        fail(where + "/extensions", "is an object (extension.schema.json)");
      else
        for (const auto& [name, value] : e.items())
          if (!value.is_object())
            fail(where + "/extensions/" + name, "is an object (extension.schema.json)");
    }
    if (childOfRoot && object.contains("name") && !object["name"].is_string())
      fail(where + "/name", "is a string (glTFChildOfRootProperty.schema.json)");
  }

  void checkRoot() {
    checkProperty(g_, "", false);
    // glTF.schema.json: required asset; asset.schema.json: required version, pattern
    // ^[0-9]+\.[0-9]+$; generator a string.
    if (!g_.contains("asset")) {
      fail("/asset", "required (glTF.schema.json: required asset)");
    } else {
      const json& asset = g_["asset"];
      checkProperty(asset, "/asset", false);
      if (!asset.contains("version") || !asset["version"].is_string())
        fail("/asset/version", "a required string (asset.schema.json: required version)");
      else if (!std::regex_match(asset["version"].get<std::string>(),
                                 std::regex("^[0-9]+\\.[0-9]+$")))
        fail("/asset/version", "matches ^[0-9]+\\.[0-9]+$ (asset.schema.json)");
      else if (asset["version"] != "2.0")
        fail("/asset/version", "is 2.0 for a glTF 2.0 file (glTF 2.0 § Asset)");
      if (asset.contains("generator") && !asset["generator"].is_string())
        fail("/asset/generator", "is a string (asset.schema.json)");
    }
    // glTF.schema.json: each top-level array has at least one item.
    for (const char* key :
         {"accessors", "animations", "buffers", "bufferViews", "cameras", "images", "materials",
          "meshes", "nodes", "samplers", "scenes", "skins", "textures"})
      if (g_.contains(key) && (!g_[key].is_array() || g_[key].empty()))
        fail(std::string("/") + key,
             "an array of at least one item (glTF.schema.json: minItems 1)");
    // glTF.schema.json: extensionsUsed / extensionsRequired, unique strings, minItems 1.
    for (const char* key : {"extensionsUsed", "extensionsRequired"}) {
      if (!g_.contains(key)) continue;
      const json& names = g_[key];
      std::set<std::string> seen;
      if (!names.is_array() || names.empty())
        fail(std::string("/") + key, "an array of at least one item (glTF.schema.json)");
      else
        for (const json& n : names)
          if (!n.is_string() || !seen.insert(n.get<std::string>()).second)
            fail(std::string("/") + key, "unique strings (glTF.schema.json: uniqueItems)");
    }
    for (const json& n : g_.value("extensionsRequired", json::array()))
      if (!used(n.get<std::string>()))
        fail("/extensionsRequired",
             "every required extension is also in extensionsUsed (glTF 2.0 § Extensions)");
    // glTF.schema.json: dependencies scene -> scenes.
    if (g_.contains("scene")) {
      if (!g_.contains("scenes")) fail("/scene", "needs scenes (glTF.schema.json: dependencies)");
      isId(g_, "scene", "scenes", "");
    }
  }

  bool used(const std::string& extension) const {
    for (const json& n : g_.value("extensionsUsed", json::array()))
      if (n == extension) return true;
    return false;
  }

  void checkBuffers() {
    buffers_.clear();
    const json& buffers = array("buffers");
    for (size_t i = 0; i < buffers.size(); ++i) {
      const std::string where = "/buffers/" + std::to_string(i);
      const json& b = buffers[i];
      checkProperty(b, where, true);
      std::vector<std::uint8_t> bytes;
      // buffer.schema.json: required byteLength, an integer >= 1.
      const bool lengthOk = b.contains("byteLength") && b["byteLength"].is_number_integer() &&
                            b["byteLength"].get<long long>() >= 1;
      if (!lengthOk) fail(where + "/byteLength", "a required integer >= 1 (buffer.schema.json)");
      if (b.contains("uri")) {
        if (!b["uri"].is_string()) {
          fail(where + "/uri", "is a string (buffer.schema.json)");
        } else {
          // glTF 2.0 § Buffers: a data URI is base64 with the media type
          // application/octet-stream or application/gltf-buffer; its bytes are at least
          // byteLength (flypath writes exactly byteLength).
          const std::string uri = b["uri"];
          const std::string octet = "data:application/octet-stream;base64,";
          const std::string gltfBuffer = "data:application/gltf-buffer;base64,";
          if (uri.rfind("data:", 0) == 0) {
            const size_t comma = uri.find(',');
            const std::string head = uri.substr(0, comma + 1);
            if (head != octet && head != gltfBuffer)
              fail(where + "/uri",
                   "a data URI's media type is application/octet-stream or "
                   "application/gltf-buffer, base64 (glTF 2.0 § Buffers)");
            try {
              bytes = base64Decode(uri.substr(comma + 1));
            } catch (const std::exception& e) {
              fail(where + "/uri", std::string("valid base64 (RFC 4648): ") + e.what());
            }
            if (lengthOk && bytes.size() != b["byteLength"].get<size_t>())
              fail(where + "/uri", "the data holds byteLength bytes (glTF 2.0 § Buffers)");
          }
        }
      }
      buffers_.push_back(std::move(bytes));
    }
  }

  void checkBufferViews() {
    const json& views = array("bufferViews");
    for (size_t i = 0; i < views.size(); ++i) {
      const std::string where = "/bufferViews/" + std::to_string(i);
      const json& v = views[i];
      checkProperty(v, where, true);
      // bufferView.schema.json: required buffer, byteLength (integer >= 1); byteOffset an
      // integer >= 0; byteStride 4 ... 252, a multiple of 4; target 34962 or 34963.
      if (!v.contains("buffer")) fail(where + "/buffer", "required (bufferView.schema.json)");
      const bool bufferOk = isId(v, "buffer", "buffers", where);
      if (!v.contains("byteLength") || !v["byteLength"].is_number_integer() ||
          v["byteLength"].get<long long>() < 1) {
        fail(where + "/byteLength", "a required integer >= 1 (bufferView.schema.json)");
        continue;
      }
      if (v.contains("byteOffset") &&
          (!v["byteOffset"].is_number_integer() || v["byteOffset"].get<long long>() < 0)) {
        fail(where + "/byteOffset", "an integer >= 0 (bufferView.schema.json)");
        continue;
      }
      if (v.contains("byteStride")) {
        const json& s = v["byteStride"];
        if (!s.is_number_integer() || s.get<long long>() < 4 || s.get<long long>() > 252 ||
            s.get<long long>() % 4 != 0)
          fail(where + "/byteStride",
               "an integer 4 ... 252, a multiple of 4 (bufferView.schema.json)");
      }
      if (v.contains("target") && v["target"] != 34962 && v["target"] != 34963)
        fail(where + "/target", "ARRAY_BUFFER or ELEMENT_ARRAY_BUFFER (bufferView.schema.json)");
      // glTF 2.0 § Buffers and Buffer Views: the view lies inside its buffer.
      if (bufferOk) {
        const json& buffer = array("buffers")[v["buffer"].get<size_t>()];
        if (buffer.contains("byteLength") &&
            v.value("byteOffset", size_t(0)) + v["byteLength"].get<size_t>() >
                buffer["byteLength"].get<size_t>())
          fail(where,
               "byteOffset + byteLength <= the buffer's byteLength (glTF 2.0 § Buffers "
               "and Buffer Views)");
      }
    }
  }

  static size_t componentSize(int componentType) {
    switch (componentType) {
      case 5120:
      case 5121:
        return 1;
      case 5122:
      case 5123:
        return 2;
      default:
        return 4;  // 5125, 5126
    }
  }
  static size_t componentCount(const std::string& type) {
    if (type == "SCALAR") return 1;
    if (type == "VEC2") return 2;
    if (type == "VEC3") return 3;
    if (type == "VEC4" || type == "MAT2") return 4;
    if (type == "MAT3") return 9;
    return 16;  // MAT4
  }

  void checkAccessors() {
    const json& accessors = array("accessors");
    values_.assign(accessors.size(), {});
    valid_.assign(accessors.size(), false);
    std::vector<int> viewUsers(array("bufferViews").size(), 0);
    for (size_t i = 0; i < accessors.size(); ++i) {
      const std::string where = "/accessors/" + std::to_string(i);
      const json& a = accessors[i];
      checkProperty(a, where, true);
      if (!a.is_object()) continue;
      // accessor.schema.json: required componentType, count, type; componentType one of
      // 5120 5121 5122 5123 5125 5126; type one of SCALAR VEC2 VEC3 VEC4 MAT2 MAT3 MAT4;
      // count an integer >= 1; byteOffset an integer >= 0, and only with a bufferView.
      bool ok = true;
      static const std::set<int> componentTypes = {5120, 5121, 5122, 5123, 5125, 5126};
      if (!a.contains("componentType") || !a["componentType"].is_number_integer() ||
          !componentTypes.count(a["componentType"].get<int>())) {
        fail(where + "/componentType",
             "required, one of 5120 5121 5122 5123 5125 5126 "
             "(accessor.schema.json)");
        ok = false;
      }
      static const std::set<std::string> types = {"SCALAR", "VEC2", "VEC3", "VEC4",
                                                  "MAT2",   "MAT3", "MAT4"};
      if (!a.contains("type") || !a["type"].is_string() ||
          !types.count(a["type"].get<std::string>())) {
        fail(where + "/type",
             "required, one of SCALAR VEC2 VEC3 VEC4 MAT2 MAT3 MAT4 "
             "(accessor.schema.json)");
        ok = false;
      }
      if (!a.contains("count") || !a["count"].is_number_integer() ||
          a["count"].get<long long>() < 1) {
        fail(where + "/count", "a required integer >= 1 (accessor.schema.json)");
        ok = false;
      }
      if (a.contains("byteOffset") &&
          (!a["byteOffset"].is_number_integer() || a["byteOffset"].get<long long>() < 0)) {
        fail(where + "/byteOffset", "an integer >= 0 (accessor.schema.json)");
        ok = false;
      }
      if (a.contains("byteOffset") && !a.contains("bufferView"))
        fail(where + "/byteOffset", "only with a bufferView (accessor.schema.json: dependencies)");
      if (a.contains("normalized") && !a["normalized"].is_boolean())
        fail(where + "/normalized", "is a boolean (accessor.schema.json)");
      if (!ok) continue;
      const size_t components = componentCount(a["type"]);
      const int componentType = a["componentType"];
      // accessor.schema.json: min and max arrays of numbers, as long as the type's
      // component count (1, 2, 3, 4, 9 or 16), the two of the same length.
      for (const char* key : {"min", "max"})
        if (a.contains(key) && (!a[key].is_array() || a[key].size() != components))
          fail(where + "/" + key,
               "an array of one number per component (accessor.schema.json: min, max)");
      if (!isId(a, "bufferView", "bufferViews", where)) continue;
      const size_t viewIndex = a["bufferView"];
      ++viewUsers[viewIndex];
      const json& view = array("bufferViews")[viewIndex];
      const size_t size = componentSize(componentType);
      const size_t offset = a.value("byteOffset", size_t(0));
      const size_t viewOffset = view.value("byteOffset", size_t(0));
      // glTF 2.0 § Data Alignment: the accessor's offset, and its offset within the buffer
      // (plus the view's), are multiples of the component size.
      if (offset % size != 0 || (offset + viewOffset) % size != 0)
        fail(where,
             "byteOffset and bufferView.byteOffset + byteOffset are multiples of the "
             "component size (glTF 2.0 § Data Alignment)");
      // glTF 2.0 § Accessors: the accessor's elements lie inside its bufferView.
      const size_t stride = view.value("byteStride", components * size);
      const size_t count = a["count"];
      const size_t end = offset + stride * (count - 1) + components * size;
      if (end > view.value("byteLength", size_t(0))) {
        fail(where, "its elements fit in its bufferView (glTF 2.0 § Accessors)");
        continue;
      }
      // The values, for the rules on them (flypath writes FLOAT only).
      if (componentType != 5126) continue;
      if (!view.contains("buffer") || view["buffer"].get<size_t>() >= buffers_.size()) continue;
      const std::vector<std::uint8_t>& bytes = buffers_[view["buffer"].get<size_t>()];
      if (viewOffset + end > bytes.size()) continue;
      std::vector<float>& values = values_[i];
      for (size_t e = 0; e < count; ++e)
        for (size_t c = 0; c < components; ++c) {
          float f;
          std::memcpy(&f, bytes.data() + viewOffset + offset + stride * e + 4 * c, 4);
          values.push_back(f);
        }
      valid_[i] = true;
      // glTF 2.0 § Accessors: FLOAT components are not NaN or infinite.
      for (float f : values)
        if (!std::isfinite(f)) {
          fail(where, "its floats are finite (glTF 2.0 § Accessors)");
          break;
        }
      // glTF 2.0 § Accessors Bounds: min and max, where given, are the data's bounds (as
      // single-precision floats).
      for (const char* key : {"min", "max"}) {
        if (!a.contains(key) || !a[key].is_array() || a[key].size() != components) continue;
        for (size_t c = 0; c < components; ++c) {
          float bound = values[c];
          for (size_t e = 0; e < count; ++e)
            bound = std::string(key) == "min" ? std::min(bound, values[e * components + c])
                                              : std::max(bound, values[e * components + c]);
          if (!a[key][c].is_number() || float(a[key][c].get<double>()) != bound)
            fail(where + "/" + key,
                 "the data's own bound, per component (glTF 2.0 § Accessors "
                 "Bounds)");
        }
      }
    }
    // bufferView.schema.json (byteStride): two or more accessors on one view need a stride.
    for (size_t v = 0; v < viewUsers.size(); ++v)
      if (viewUsers[v] > 1 && !array("bufferViews")[v].contains("byteStride"))
        fail("/bufferViews/" + std::to_string(v),
             "byteStride is defined when two or more accessors use the view "
             "(bufferView.schema.json)");
  }

  void checkCameras() {
    const json& cameras = array("cameras");
    for (size_t i = 0; i < cameras.size(); ++i) {
      const std::string where = "/cameras/" + std::to_string(i);
      const json& c = cameras[i];
      checkProperty(c, where, true);
      if (!c.is_object()) continue;
      // camera.schema.json: required type, perspective or orthographic, not both; the
      // object of its type is defined.
      if (!c.contains("type") || (c["type"] != "perspective" && c["type"] != "orthographic")) {
        fail(where + "/type", "required, perspective or orthographic (camera.schema.json)");
        continue;
      }
      if (c.contains("perspective") && c.contains("orthographic"))
        fail(where, "not both perspective and orthographic (camera.schema.json: not)");
      if (!c.contains(c["type"].get<std::string>())) {
        fail(where, "the object of its type is defined (camera.schema.json: type)");
        continue;
      }
      if (c["type"] != "perspective") continue;
      const json& p = c["perspective"];
      checkProperty(p, where + "/perspective", false);
      // camera.perspective.schema.json: required yfov, znear; yfov, znear, aspectRatio and
      // zfar numbers > 0 (exclusiveMinimum 0); zfar > znear.
      auto positive = [&](const char* key, bool required) {
        if (!p.contains(key)) {
          if (required)
            fail(where + "/perspective/" + key, "required (camera.perspective.schema.json)");
          return;
        }
        if (!p[key].is_number() || !(p[key].get<double>() > 0.0))
          fail(where + "/perspective/" + key, "a number > 0 (camera.perspective.schema.json)");
      };
      positive("yfov", true);
      positive("znear", true);
      positive("aspectRatio", false);
      positive("zfar", false);
      if (p.contains("zfar") && p.contains("znear") && p["zfar"].is_number() &&
          p["znear"].is_number() && !(p["zfar"].get<double>() > p["znear"].get<double>()))
        fail(where + "/perspective/zfar", "greater than znear (camera.perspective.schema.json)");
    }
  }

  void checkNodes() {
    const json& nodes = array("nodes");
    for (size_t i = 0; i < nodes.size(); ++i) {
      const std::string where = "/nodes/" + std::to_string(i);
      const json& n = nodes[i];
      checkProperty(n, where, true);
      if (!n.is_object()) continue;
      // node.schema.json: camera, mesh, skin, children indices; translation and scale 3
      // numbers, rotation 4 numbers in [-1, 1], a unit quaternion; matrix 16 numbers and
      // never with translation, rotation or scale.
      isId(n, "camera", "cameras", where);
      isId(n, "mesh", "meshes", where);
      if (n.contains("children")) {
        std::set<size_t> seen;
        for (const json& child : n["children"])
          if (!child.is_number_integer() || child.get<long long>() < 0 ||
              child.get<size_t>() >= nodes.size() || !seen.insert(child.get<size_t>()).second)
            fail(where + "/children", "unique indices of nodes (node.schema.json)");
      }
      auto numbers = [&](const char* key, size_t count) {
        if (!n.contains(key)) return false;
        const json& v = n[key];
        bool ok = v.is_array() && v.size() == count;
        for (size_t k = 0; ok && k < count; ++k) ok = v[k].is_number();
        if (!ok)
          fail(where + "/" + key,
               "an array of " + std::to_string(count) + " numbers (node.schema.json)");
        return ok;
      };
      numbers("translation", 3);
      numbers("scale", 3);
      numbers("matrix", 16);
      if (numbers("rotation", 4)) {
        double norm = 0.0;
        for (const json& q : n["rotation"]) {
          const double v = q;
          if (v < -1.0 || v > 1.0)
            fail(where + "/rotation", "components in [-1, 1] (node.schema.json)");
          norm += v * v;
        }
        if (std::abs(std::sqrt(norm) - 1.0) > 1e-9)
          fail(where + "/rotation", "a unit quaternion (node.schema.json)");
      }
      if (n.contains("matrix") &&
          (n.contains("translation") || n.contains("rotation") || n.contains("scale")))
        fail(where,
             "matrix is never given with translation, rotation or scale (node.schema.json: not)");
    }
  }

  void checkScenes() {
    const json& scenes = array("scenes");
    for (size_t i = 0; i < scenes.size(); ++i) {
      const std::string where = "/scenes/" + std::to_string(i);
      const json& s = scenes[i];
      checkProperty(s, where, true);
      if (!s.is_object() || !s.contains("nodes")) continue;
      // scene.schema.json: nodes, unique indices, at least one.
      std::set<size_t> seen;
      if (!s["nodes"].is_array() || s["nodes"].empty())
        fail(where + "/nodes", "an array of at least one index (scene.schema.json)");
      else
        for (const json& node : s["nodes"])
          if (!node.is_number_integer() || node.get<long long>() < 0 ||
              node.get<size_t>() >= array("nodes").size() ||
              !seen.insert(node.get<size_t>()).second)
            fail(where + "/nodes", "unique indices of nodes (scene.schema.json)");
    }
  }

  // An accessor's type and componentType, for the per-path rules below.
  bool accessorIs(size_t index, const char* type) const {
    const json& a = array("accessors")[index];
    return a.value("type", "") == type && a.value("componentType", 0) == 5126;
  }

  void checkAnimations() {
    const json& animations = array("animations");
    for (size_t i = 0; i < animations.size(); ++i) {
      const std::string where = "/animations/" + std::to_string(i);
      const json& anim = animations[i];
      checkProperty(anim, where, true);
      if (!anim.is_object()) continue;
      // animation.schema.json: required channels and samplers, each at least one.
      for (const char* key : {"channels", "samplers"})
        if (!anim.contains(key) || !anim[key].is_array() || anim[key].empty())
          fail(where + "/" + key, "a required array of at least one item (animation.schema.json)");
      const json samplers = anim.value("samplers", json::array());
      std::vector<size_t> samplerCounts(samplers.size(), 0);
      for (size_t s = 0; s < samplers.size(); ++s) {
        const std::string at = where + "/samplers/" + std::to_string(s);
        const json& sampler = samplers[s];
        checkProperty(sampler, at, false);
        // animation.sampler.schema.json: required input, output; interpolation LINEAR, STEP
        // or CUBICSPLINE (default LINEAR).
        for (const char* key : {"input", "output"})
          if (!sampler.contains(key))
            fail(at + "/" + key, "required (animation.sampler.schema.json)");
        const std::string interpolation = sampler.value("interpolation", "LINEAR");
        if (interpolation != "LINEAR" && interpolation != "STEP" && interpolation != "CUBICSPLINE")
          fail(at + "/interpolation",
               "LINEAR, STEP or CUBICSPLINE (animation.sampler.schema.json)");
        if (!isId(sampler, "input", "accessors", at) || !isId(sampler, "output", "accessors", at))
          continue;
        const size_t input = sampler["input"], output = sampler["output"];
        const json& in = array("accessors")[input];
        // animation.sampler.schema.json (input): componentType FLOAT, times >= 0 and strictly
        // increasing; glTF 2.0 § Accessors Bounds: an animation input has min and max;
        // § Animations: input accessors are SCALAR.
        if (!accessorIs(input, "SCALAR"))
          fail(at + "/input", "a FLOAT SCALAR accessor (animation.sampler.schema.json)");
        if (!in.contains("min") || !in.contains("max"))
          fail(at + "/input", "its accessor has min and max (glTF 2.0 § Accessors Bounds)");
        if (valid_[input]) {
          const std::vector<float>& times = values_[input];
          if (!times.empty() && !(times[0] >= 0.0f))
            fail(at + "/input", "time[0] >= 0 (animation.sampler.schema.json)");
          for (size_t k = 1; k < times.size(); ++k)
            if (!(times[k] > times[k - 1])) {
              fail(at + "/input", "times strictly increasing, time[n + 1] > time[n], at key " +
                                      std::to_string(k) + " (animation.sampler.schema.json)");
              break;
            }
          samplerCounts[s] = times.size();
        }
        // animation.sampler.schema.json (interpolation): as many output elements as input
        // elements (three times as many for CUBICSPLINE, with at least two keys).
        const size_t keys = in.value("count", size_t(0));
        const size_t outputs = array("accessors")[output].value("count", size_t(0));
        if (outputs != (interpolation == "CUBICSPLINE" ? 3 * keys : keys))
          fail(at + "/output", "as many elements as the input's (animation.sampler.schema.json)");
      }
      std::set<std::string> targets;
      const json channels = anim.value("channels", json::array());
      for (size_t c = 0; c < channels.size(); ++c) {
        const std::string at = where + "/channels/" + std::to_string(c);
        const json& channel = channels[c];
        checkProperty(channel, at, false);
        // animation.channel.schema.json: required sampler, target; the sampler an index into
        // this animation's samplers.
        if (!channel.contains("sampler") || !channel.contains("target")) {
          fail(at, "required sampler and target (animation.channel.schema.json)");
          continue;
        }
        if (!channel["sampler"].is_number_integer() || channel["sampler"].get<long long>() < 0 ||
            channel["sampler"].get<size_t>() >= samplers.size()) {
          fail(at + "/sampler",
               "an index into the animation's samplers (animation.channel.schema.json)");
          continue;
        }
        const json& sampler = samplers[channel["sampler"].get<size_t>()];
        const json& target = channel["target"];
        checkProperty(target, at + "/target", false);
        // animation.channel.target.schema.json: required path; translation, rotation, scale,
        // weights; node an index. KHR_animation_pointer: path "pointer", with the extension's
        // object holding a JSON pointer, and then no node (its README); the extension is in
        // extensionsUsed (glTF 2.0 § Extensions).
        if (!target.is_object() || !target.contains("path") || !target["path"].is_string()) {
          fail(at + "/target/path", "required (animation.channel.target.schema.json)");
          continue;
        }
        const std::string path = target["path"];
        std::string key;
        if (path == "pointer") {
          const json ext = target.value("extensions", json::object());
          if (!ext.contains("KHR_animation_pointer") ||
              !ext["KHR_animation_pointer"].contains("pointer") ||
              !ext["KHR_animation_pointer"]["pointer"].is_string()) {
            fail(at + "/target",
                 "path pointer has KHR_animation_pointer.pointer, a string "
                 "(animation.channel.target.KHR_animation_pointer.schema.json)");
            continue;
          }
          if (!used("KHR_animation_pointer"))
            fail(at + "/target",
                 "KHR_animation_pointer is in extensionsUsed (glTF 2.0 § Extensions)");
          if (target.contains("node"))
            fail(at + "/target/node", "absent when path is pointer (KHR_animation_pointer)");
          const std::string pointer = ext["KHR_animation_pointer"]["pointer"];
          key = "pointer " + pointer;
          // The pointer names a number of this file (RFC 6901), here a camera's yfov: its keys
          // are FLOAT SCALAR and > 0 (camera.perspective.schema.json).
          try {
            const json& pointed = g_.at(json::json_pointer(pointer));
            if (!pointed.is_number())
              fail(at + "/target", "the pointer names a number of the file (RFC 6901)");
          } catch (const std::exception&) {
            fail(at + "/target", "the pointer names a property of the file (RFC 6901)");
          }
          if (pointer.size() > 5 && pointer.substr(pointer.size() - 5) == "/yfov" &&
              sampler.contains("output") && sampler["output"].is_number_integer()) {
            const size_t output = sampler["output"];
            if (output < valid_.size()) {
              if (!accessorIs(output, "SCALAR"))
                fail(at, "yfov keys are a FLOAT SCALAR accessor (KHR_animation_pointer)");
              for (float v : values_[output])
                if (!(v > 0.0f)) {
                  fail(at, "yfov keys > 0 (camera.perspective.schema.json)");
                  break;
                }
            }
          }
        } else {
          if (path != "translation" && path != "rotation" && path != "scale" && path != "weights")
            fail(at + "/target/path",
                 "translation, rotation, scale or weights "
                 "(animation.channel.target.schema.json)");
          if (!isId(target, "node", "nodes", at + "/target")) continue;
          const json& node = array("nodes")[target["node"].get<size_t>()];
          // node.schema.json: an animated node has no matrix.
          if (node.contains("matrix"))
            fail(at + "/target/node", "an animated node has no matrix (node.schema.json)");
          key = "node " + std::to_string(target["node"].get<size_t>()) + " " + path;
          // animation.sampler.schema.json (output): translation and scale keys FLOAT (VEC3),
          // rotation keys FLOAT or normalized integers (VEC4), unit quaternions
          // (animation.channel.target.schema.json, node.schema.json: rotation).
          if (!sampler.contains("output") || !sampler["output"].is_number_integer()) continue;
          const size_t output = sampler["output"];
          if (output >= valid_.size()) continue;
          if ((path == "translation" || path == "scale") && !accessorIs(output, "VEC3"))
            fail(at, path + " keys are a FLOAT VEC3 accessor (animation.sampler.schema.json)");
          if (path == "rotation") {
            if (!accessorIs(output, "VEC4"))
              fail(at, "rotation keys are a FLOAT VEC4 accessor (animation.sampler.schema.json)");
            const std::vector<float>& q = values_[output];
            for (size_t k = 0; k + 3 < q.size(); k += 4) {
              const double norm =
                  std::sqrt(double(q[k]) * q[k] + double(q[k + 1]) * q[k + 1] +
                            double(q[k + 2]) * q[k + 2] + double(q[k + 3]) * q[k + 3]);
              // Unit to single precision (a float's rounding is 6e-8 per component).
              if (std::abs(norm - 1.0) > 1e-6) {
                fail(at, "rotation keys are unit quaternions, key " + std::to_string(k / 4) +
                             " (node.schema.json: rotation)");
                break;
              }
            }
          }
        }
        // animation.schema.json: different channels of one animation have different targets.
        if (!targets.insert(key).second)
          fail(at + "/target",
               "another channel of the animation has this target "
               "(animation.schema.json)");
      }
    }
  }

  const nlohmann::json& g_;
  std::vector<std::string> problems_;
  std::vector<std::vector<std::uint8_t>> buffers_;
  std::vector<std::vector<float>> values_;  // FLOAT accessors' data, in order
  std::vector<bool> valid_;                 // values_ read
};

// Every rule `text` (a .gltf) breaks; empty for a valid file.
inline std::vector<std::string> gltfSchemaProblems(const std::string& text) {
  const nlohmann::json gltf = nlohmann::json::parse(text);
  return GltfSchemaRules(gltf).problems();
}

}  // namespace flypath::testing
