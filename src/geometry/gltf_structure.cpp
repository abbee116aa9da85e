#include "geometry/gltf_structure.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <memory>
#include <optional>
#include <system_error>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "geometry/gltf_json_path.h"

namespace flypath::geometry {

namespace {

using nlohmann::json;

constexpr std::size_t kMaxProblems = 20;
// Assimp 5.2 reads offsets, lengths and strides as int: larger values would read as 0.
constexpr std::uint64_t kMaxSize = 2147483647;
constexpr std::uint64_t kMaxCount = 4294967295;

// ---------------------------------------------------------------------------------------
// The properties of each kind of object, as the glTF 2.0 schema gives them (those flypath or
// Assimp reads; others are left alone).

enum class Kind {
  Index,       // an integer naming an entry of the top-level array `target`
  IndexArray,  // an array of such integers
  Count,       // an integer from `minimum` to 2^32 - 1
  Size,        // a byte offset, length or stride: an integer from `minimum` to 2^31 - 1
  Number,
  Numbers,  // an array of `length` numbers (any length when 0)
  String,
  Bool,
  Object,
  Array,
  Codes,  // one of the integers `codes`
  Names,  // one of the strings `names`
};

struct Code {
  std::int64_t value;
  const char* name;
};

struct Property {
  const char* key;
  Kind kind;
  bool required = false;
  const char* target = nullptr;  // Index, IndexArray
  std::uint64_t minimum = 0;     // Count, Size
  std::size_t length = 0;        // Numbers
  std::vector<Code> codes = {};  // Codes
  std::vector<const char*> names = {};
};

struct Schema {
  const char* noun;     // "a sparse accessor's values", for "which ... must have"
  const char* section;  // of the glTF 2.0 specification
  std::vector<Property> properties;
};

const std::vector<Code> kComponentTypes = {{5120, "BYTE"},         {5121, "UNSIGNED_BYTE"},
                                           {5122, "SHORT"},        {5123, "UNSIGNED_SHORT"},
                                           {5125, "UNSIGNED_INT"}, {5126, "FLOAT"}};
const std::vector<Code> kIndexComponentTypes = {
    {5121, "UNSIGNED_BYTE"}, {5123, "UNSIGNED_SHORT"}, {5125, "UNSIGNED_INT"}};
const std::vector<const char*> kAccessorTypes = {"SCALAR", "VEC2", "VEC3", "VEC4",
                                                 "MAT2",   "MAT3", "MAT4"};

const Schema kBuffer = {
    "a buffer",
    "3.6.1.1",
    {{"uri", Kind::String}, {"byteLength", Kind::Size, true, nullptr, 1}, {"name", Kind::String}}};
const Schema kBufferView = {"a bufferView",
                            "3.6.1.1",
                            {{"buffer", Kind::Index, true, "buffers"},
                             {"byteOffset", Kind::Size},
                             {"byteLength", Kind::Size, true, nullptr, 1},
                             {"byteStride", Kind::Size, false, nullptr, 4},
                             {"target",
                              Kind::Codes,
                              false,
                              nullptr,
                              0,
                              0,
                              {{34962, "ARRAY_BUFFER"}, {34963, "ELEMENT_ARRAY_BUFFER"}}},
                             {"name", Kind::String}}};
const Schema kAccessor = {"an accessor",
                          "3.6.2",
                          {{"bufferView", Kind::Index, false, "bufferViews"},
                           {"byteOffset", Kind::Size},
                           {"componentType", Kind::Codes, true, nullptr, 0, 0, kComponentTypes},
                           {"normalized", Kind::Bool},
                           {"count", Kind::Count, true, nullptr, 1},
                           {"type", Kind::Names, true, nullptr, 0, 0, {}, kAccessorTypes},
                           {"max", Kind::Numbers},
                           {"min", Kind::Numbers},
                           {"sparse", Kind::Object},
                           {"name", Kind::String}}};
const Schema kSparse = {"a sparse accessor",
                        "3.6.2.3",
                        {{"count", Kind::Count, true, nullptr, 1},
                         {"indices", Kind::Object, true},
                         {"values", Kind::Object, true}}};
const Schema kSparseIndices = {
    "a sparse accessor's indices",
    "3.6.2.3",
    {{"bufferView", Kind::Index, true, "bufferViews"},
     {"byteOffset", Kind::Size},
     {"componentType", Kind::Codes, true, nullptr, 0, 0, kIndexComponentTypes}}};
const Schema kSparseValues = {
    "a sparse accessor's values",
    "3.6.2.3",
    {{"bufferView", Kind::Index, true, "bufferViews"}, {"byteOffset", Kind::Size}}};
const Schema kScene = {
    "a scene", "3.5.1", {{"nodes", Kind::IndexArray, false, "nodes"}, {"name", Kind::String}}};
const Schema kNode = {"a node",
                      "3.5.2",
                      {{"children", Kind::IndexArray, false, "nodes"},
                       {"mesh", Kind::Index, false, "meshes"},
                       {"camera", Kind::Index, false, "cameras"},
                       {"skin", Kind::Index, false, "skins"},
                       {"matrix", Kind::Numbers, false, nullptr, 0, 16},
                       {"translation", Kind::Numbers, false, nullptr, 0, 3},
                       {"rotation", Kind::Numbers, false, nullptr, 0, 4},
                       {"scale", Kind::Numbers, false, nullptr, 0, 3},
                       {"weights", Kind::Numbers},
                       {"name", Kind::String}}};
const Schema kMesh = {
    "a mesh",
    "3.7.2.1",
    {{"primitives", Kind::Array, true}, {"weights", Kind::Numbers}, {"name", Kind::String}}};
const Schema kPrimitive = {"a mesh primitive",
                           "3.7.2.1",
                           {{"attributes", Kind::Object, true},
                            {"indices", Kind::Index, false, "accessors"},
                            {"material", Kind::Index, false, "materials"},
                            {"mode",
                             Kind::Codes,
                             false,
                             nullptr,
                             0,
                             0,
                             {{0, "POINTS"},
                              {1, "LINES"},
                              {2, "LINE_LOOP"},
                              {3, "LINE_STRIP"},
                              {4, "TRIANGLES"},
                              {5, "TRIANGLE_STRIP"},
                              {6, "TRIANGLE_FAN"}}},
                            {"targets", Kind::Array}}};
const Schema kTexture = {"a texture",
                         "3.8.2",
                         {{"source", Kind::Index, false, "images"},
                          {"sampler", Kind::Index, false, "samplers"},
                          {"name", Kind::String}}};
const Schema kImage = {"an image",
                       "3.8.3",
                       {{"uri", Kind::String},
                        {"mimeType", Kind::String},
                        {"bufferView", Kind::Index, false, "bufferViews"},
                        {"name", Kind::String}}};
const Schema kSampler = {
    "a sampler",
    "3.8.4",
    {{"magFilter", Kind::Codes, false, nullptr, 0, 0, {{9728, "NEAREST"}, {9729, "LINEAR"}}},
     {"minFilter",
      Kind::Codes,
      false,
      nullptr,
      0,
      0,
      {{9728, "NEAREST"},
       {9729, "LINEAR"},
       {9984, "NEAREST_MIPMAP_NEAREST"},
       {9985, "LINEAR_MIPMAP_NEAREST"},
       {9986, "NEAREST_MIPMAP_LINEAR"},
       {9987, "LINEAR_MIPMAP_LINEAR"}}},
     {"wrapS",
      Kind::Codes,
      false,
      nullptr,
      0,
      0,
      {{33071, "CLAMP_TO_EDGE"}, {33648, "MIRRORED_REPEAT"}, {10497, "REPEAT"}}},
     {"wrapT",
      Kind::Codes,
      false,
      nullptr,
      0,
      0,
      {{33071, "CLAMP_TO_EDGE"}, {33648, "MIRRORED_REPEAT"}, {10497, "REPEAT"}}},
     {"name", Kind::String}}};
const Schema kMaterial = {
    "a material",
    "3.9",
    {{"name", Kind::String},
     {"pbrMetallicRoughness", Kind::Object},
     {"normalTexture", Kind::Object},
     {"occlusionTexture", Kind::Object},
     {"emissiveTexture", Kind::Object},
     {"emissiveFactor", Kind::Numbers, false, nullptr, 0, 3},
     {"alphaMode", Kind::Names, false, nullptr, 0, 0, {}, {"OPAQUE", "MASK", "BLEND"}},
     {"alphaCutoff", Kind::Number},
     {"doubleSided", Kind::Bool},
     {"extensions", Kind::Object}}};
const Schema kPbr = {"pbrMetallicRoughness",
                     "3.9.2",
                     {{"baseColorFactor", Kind::Numbers, false, nullptr, 0, 4},
                      {"baseColorTexture", Kind::Object},
                      {"metallicFactor", Kind::Number},
                      {"roughnessFactor", Kind::Number},
                      {"metallicRoughnessTexture", Kind::Object}}};
const Schema kTextureInfo = {"a material's texture reference",
                             "3.9.2",
                             {{"index", Kind::Index, true, "textures"},
                              {"texCoord", Kind::Count},
                              {"scale", Kind::Number},
                              {"strength", Kind::Number},
                              {"extensions", Kind::Object}}};
const Schema kTextureTransform = {"KHR_texture_transform",
                                  "KHR_texture_transform",
                                  {{"offset", Kind::Numbers, false, nullptr, 0, 2},
                                   {"rotation", Kind::Number},
                                   {"scale", Kind::Numbers, false, nullptr, 0, 2},
                                   {"texCoord", Kind::Count}}};

// The texture references of a material Assimp 5.2 reads: {object path, member}.
struct TextureSlot {
  std::vector<const char*> path;
  const char* key;
};
const std::vector<TextureSlot> kTextureSlots = {
    {{"pbrMetallicRoughness"}, "baseColorTexture"},
    {{"pbrMetallicRoughness"}, "metallicRoughnessTexture"},
    {{}, "normalTexture"},
    {{}, "occlusionTexture"},
    {{}, "emissiveTexture"},
    {{"extensions", "KHR_materials_pbrSpecularGlossiness"}, "diffuseTexture"},
    {{"extensions", "KHR_materials_pbrSpecularGlossiness"}, "specularGlossinessTexture"},
    {{"extensions", "KHR_materials_sheen"}, "sheenColorTexture"},
    {{"extensions", "KHR_materials_sheen"}, "sheenRoughnessTexture"},
    {{"extensions", "KHR_materials_clearcoat"}, "clearcoatTexture"},
    {{"extensions", "KHR_materials_clearcoat"}, "clearcoatRoughnessTexture"},
    {{"extensions", "KHR_materials_clearcoat"}, "clearcoatNormalTexture"},
    {{"extensions", "KHR_materials_transmission"}, "transmissionTexture"}};

// The top-level arrays (every entry an object).
const std::vector<const char*> kTopLevelArrays = {
    "scenes",   "nodes",  "meshes",   "accessors", "bufferViews", "buffers",   "materials",
    "textures", "images", "samplers", "skins",     "cameras",     "animations"};

// The vertex attributes of glTF 2.0 (§3.7.2.1): name (with "_n" for a numbered set), the
// accessor types and component types allowed. KHR_mesh_quantization, which allows more, is
// refused where a file requires it (gltf_facts.h).
struct Semantic {
  const char* name;
  bool numbered;
  std::vector<const char*> types;
  std::vector<std::int64_t> componentTypes;
  bool normalizedIntegers;  // integer component types must be "normalized": true
};
const std::vector<Semantic> kSemantics = {
    {"POSITION", false, {"VEC3"}, {5126}, false},
    {"NORMAL", false, {"VEC3"}, {5126}, false},
    {"TANGENT", false, {"VEC4"}, {5126}, false},
    {"TEXCOORD", true, {"VEC2"}, {5126, 5121, 5123}, true},
    {"COLOR", true, {"VEC3", "VEC4"}, {5126, 5121, 5123}, true},
    {"JOINTS", true, {"VEC4"}, {5121, 5123}, false},
    {"WEIGHTS", true, {"VEC4"}, {5126, 5121, 5123}, true}};

// The fewest vertices a primitive of each mode draws with (§3.7.2.1).
const std::int64_t kMinimumVertices[] = {1, 2, 2, 2, 3, 3, 3};

std::uint64_t componentSize(std::int64_t componentType) {
  switch (componentType) {
    case 5120:
    case 5121:
      return 1;
    case 5122:
    case 5123:
      return 2;
    default:
      return 4;
  }
}

std::uint64_t componentCount(const std::string& type) {
  if (type == "SCALAR") return 1;
  if (type == "VEC2") return 2;
  if (type == "VEC3") return 3;
  if (type == "VEC4" || type == "MAT2") return 4;
  if (type == "MAT3") return 9;
  return 16;
}

std::string codeName(const std::vector<Code>& codes, std::int64_t value) {
  for (const Code& code : codes)
    if (code.value == value) return std::to_string(value) + " (" + code.name + ")";
  return std::to_string(value);
}

// What a JSON value is, for "is ...".
std::string describe(const json& value) {
  switch (value.type()) {
    case json::value_t::null:
      return "null";
    case json::value_t::boolean:
      return value.get<bool>() ? "true" : "false";
    case json::value_t::string: {
      std::string text = value.get<std::string>();
      if (text.size() > 40) text = text.substr(0, 37) + "...";
      return "the string \"" + text + "\"";
    }
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
    case json::value_t::number_float:
      return value.dump();
    case json::value_t::object:
      return "an object";
    case json::value_t::array:
      return "an array";
    default:
      return "a binary value";
  }
}

std::optional<std::uint64_t> unsignedOf(const json& value) {
  if (value.is_number_unsigned()) return value.get<std::uint64_t>();
  if (value.is_number_integer() && value.get<std::int64_t>() >= 0)
    return std::uint64_t(value.get<std::int64_t>());
  return std::nullopt;
}

std::string plural(std::size_t n, const char* what) {
  return std::to_string(n) + " " + what;
}

// The bytes of a data: URI ("data:[<media type>][;base64],<data>"), or a reason it has none.
struct DataUri {
  std::string bytes;
  std::string problem;
};
DataUri decodeDataUri(const std::string& uri) {
  DataUri out;
  const std::size_t comma = uri.find(',');
  if (comma == std::string::npos) {
    out.problem = "has no ',' before its data";
    return out;
  }
  const std::string head = uri.substr(5, comma - 5);
  const std::string data = uri.substr(comma + 1);
  if (head.size() < 7 || head.compare(head.size() - 7, 7, ";base64") != 0) {
    out.bytes = data;  // Assimp 5.2 takes the characters as they are
    return out;
  }
  std::uint32_t bits = 0;
  int held = 0;
  std::size_t padding = 0;
  for (std::size_t i = 0; i < data.size(); ++i) {
    const char c = data[i];
    int v = -1;
    if (c >= 'A' && c <= 'Z') v = c - 'A';
    if (c >= 'a' && c <= 'z') v = c - 'a' + 26;
    if (c >= '0' && c <= '9') v = c - '0' + 52;
    if (c == '+') v = 62;
    if (c == '/') v = 63;
    if (c == '=') {
      ++padding;
      continue;
    }
    if (v < 0 || padding > 0) {
      out.problem = "is not valid base64 (at character " + std::to_string(comma + 1 + i) + ")";
      out.bytes.clear();
      return out;
    }
    bits = (bits << 6) | std::uint32_t(v);
    held += 6;
    if (held >= 8) {
      held -= 8;
      out.bytes += char((bits >> held) & 0xffu);
    }
  }
  if ((data.size() % 4) != 0 || padding > 2) {
    out.problem = "is not valid base64 (its length is not a multiple of 4)";
    out.bytes.clear();
  }
  return out;
}

// ---------------------------------------------------------------------------------------

class Checker {
 public:
  Checker(const json& document, const GltfSource& source) : doc_(document), source_(source) {}

  void run() {
    checkTopLevel();
    throwIfAny();
    checkProperties();
    throwIfAny();
    checkBuffers();
    checkBufferViews();
    throwIfAny();
    checkAccessors();
    checkMeshes();
    checkNodes();
    checkImages();
    throwIfAny();
  }

 private:
  // ---- reporting

  void fail(const JsonPath& at, const std::string& message) {
    ++problemCount_;
    if (problems_.size() >= kMaxProblems) return;
    SourceLoc loc{source_.file.string(), 0, 0};
    if (!source_.binary && source_.json) {
      const std::size_t offset = at.offsetIn(*source_.json);
      loc = offset == std::string::npos ? SourceLoc{source_.file.string(), 1, 1}
                                        : textLocation(source_.file, *source_.json, offset);
    }
    problems_.push_back(Diagnostic{loc, message});
  }

  void throwIfAny() {
    if (problems_.empty()) return;
    if (problemCount_ > problems_.size())
      problems_.back().message += " (and " + std::to_string(problemCount_ - problems_.size()) +
                                  " more problems in this file)";
    throw Error(std::move(problems_));
  }

  static std::string cite(const char* section) {
    const std::string s = section;
    if (!s.empty() && (s[0] < '0' || s[0] > '9')) return " (glTF 2.0 extension " + s + ")";
    return " (glTF 2.0 §" + s + ")";
  }

  // ---- access

  const json* top(const char* name) const {
    const auto it = doc_.find(name);
    return it != doc_.end() && it->is_array() ? &*it : nullptr;
  }
  std::size_t sizeOf(const char* name) const {
    const json* list = top(name);
    return list ? list->size() : 0;
  }
  static const json* member(const json& object, const char* key) {
    if (!object.is_object()) return nullptr;
    const auto it = object.find(key);
    return it == object.end() ? nullptr : &*it;
  }
  static std::uint64_t unsignedMember(const json& object, const char* key,
                                      std::uint64_t fallback = 0) {
    const json* value = member(object, key);
    if (!value) return fallback;
    return unsignedOf(*value).value_or(fallback);
  }
  static std::string stringMember(const json& object, const char* key) {
    const json* value = member(object, key);
    return value && value->is_string() ? value->get<std::string>() : std::string();
  }

  // ---- the top level and the property tables

  void checkTopLevel() {
    for (const char* name : kTopLevelArrays) {
      const auto it = doc_.find(name);
      if (it == doc_.end()) continue;
      const JsonPath path = JsonPath() / name;
      if (!it->is_array()) {
        fail(path,
             std::string(name) + " is " + describe(*it) + "; it must be an array" + cite("5.17"));
        continue;
      }
      for (std::size_t i = 0; i < it->size(); ++i)
        if (!(*it)[i].is_object())
          fail(path / i, (path / i).text() + " is " + describe((*it)[i]) + "; each entry of " +
                             name + " must be an object" + cite("5.17"));
    }
  }

  // Checks the properties of `object` (at `path`) against `schema`.
  void checkObject(const json& object, const JsonPath& path, const Schema& schema) {
    for (const Property& property : schema.properties) {
      const auto it = object.find(property.key);
      const JsonPath at = path / property.key;
      if (it == object.end()) {
        if (property.required)
          fail(path, path.text() + " has no '" + property.key + "', which " + schema.noun +
                         " must have" + cite(schema.section));
        continue;
      }
      checkValue(*it, at, property, schema);
    }
  }

  void checkValue(const json& value, const JsonPath& at, const Property& property,
                  const Schema& schema) {
    const std::string where = at.text() + " is " + describe(value) + "; it must be ";
    const std::string section = cite(schema.section);
    switch (property.kind) {
      case Kind::Index:
        checkIndex(value, at, property.target, section);
        return;
      case Kind::IndexArray:
        if (!value.is_array()) {
          fail(at, where + "an array of indices into " + property.target + section);
          return;
        }
        for (std::size_t i = 0; i < value.size(); ++i)
          checkIndex(value[i], at / i, property.target, section);
        return;
      case Kind::Count:
      case Kind::Size: {
        const std::uint64_t maximum = property.kind == Kind::Count ? kMaxCount : kMaxSize;
        const std::optional<std::uint64_t> n = unsignedOf(value);
        if (!n || *n < property.minimum || *n > maximum)
          fail(at, where + "an integer from " + std::to_string(property.minimum) + " to " +
                       std::to_string(maximum) + section);
        return;
      }
      case Kind::Number:
        if (!value.is_number()) fail(at, where + "a number" + section);
        return;
      case Kind::Numbers: {
        bool ok = value.is_array() && (property.length == 0 || value.size() == property.length);
        if (ok)
          for (const json& item : value) ok = ok && item.is_number();
        if (!ok)
          fail(at, at.text() + " is " +
                       (value.is_array() ? "an array of " + plural(value.size(), "values")
                                         : describe(value)) +
                       "; it must be an array of " +
                       (property.length ? std::to_string(property.length) + " " : "") + "numbers" +
                       section);
        return;
      }
      case Kind::String:
        if (!value.is_string()) fail(at, where + "a string" + section);
        return;
      case Kind::Bool:
        if (!value.is_boolean()) fail(at, where + "true or false" + section);
        return;
      case Kind::Object:
        if (!value.is_object()) fail(at, where + "an object" + section);
        return;
      case Kind::Array:
        if (!value.is_array()) fail(at, where + "an array" + section);
        return;
      case Kind::Codes: {
        const bool ok =
            value.is_number_integer() &&
            std::any_of(property.codes.begin(), property.codes.end(),
                        [&](const Code& c) { return c.value == value.get<std::int64_t>(); });
        if (!ok) {
          std::string list;
          for (const Code& c : property.codes)
            list += (list.empty() ? "" : ", ") + std::to_string(c.value) + " (" + c.name + ")";
          fail(at, where + "one of " + list + section);
        }
        return;
      }
      case Kind::Names: {
        const bool ok = value.is_string() &&
                        std::any_of(property.names.begin(), property.names.end(),
                                    [&](const char* n) { return value.get<std::string>() == n; });
        if (!ok) {
          std::string list;
          for (const char* n : property.names) list += (list.empty() ? "" : ", ") + std::string(n);
          fail(at, where + "one of " + list + section);
        }
        return;
      }
    }
  }

  void checkIndex(const json& value, const JsonPath& at, const char* target,
                  const std::string& section) {
    const std::size_t size = sizeOf(target);
    const std::optional<std::uint64_t> n = unsignedOf(value);
    if (n && *n < size) return;
    const std::string range =
        size == 0 ? std::string("the file has no ") + target
                  : "the file's " + std::string(target) + " are 0 to " + std::to_string(size - 1);
    if (!n)
      fail(at, at.text() + " is " + describe(value) + "; it must be an index into " + target +
                   " (" + range + ")" + section);
    else
      fail(at,
           at.text() + " is " + std::to_string(*n) + ", which names no entry: " + range + section);
  }

  // Every entry of the top-level array `name` against `schema`.
  void checkEach(const char* name, const Schema& schema) {
    const json* list = top(name);
    if (!list) return;
    for (std::size_t i = 0; i < list->size(); ++i)
      checkObject((*list)[i], JsonPath() / name / i, schema);
  }

  void checkProperties() {
    if (const auto it = doc_.find("scene"); it != doc_.end())
      checkIndex(*it, JsonPath() / "scene", "scenes", cite("3.5.1"));
    checkEach("buffers", kBuffer);
    checkEach("bufferViews", kBufferView);
    checkEach("accessors", kAccessor);
    checkEach("scenes", kScene);
    checkEach("nodes", kNode);
    checkEach("meshes", kMesh);
    checkEach("textures", kTexture);
    checkEach("images", kImage);
    checkEach("samplers", kSampler);
    checkEach("materials", kMaterial);

    // Nested objects.
    if (const json* accessors = top("accessors"))
      for (std::size_t i = 0; i < accessors->size(); ++i) {
        const json* sparse = member((*accessors)[i], "sparse");
        if (!sparse || !sparse->is_object()) continue;
        const JsonPath path = JsonPath() / "accessors" / i / "sparse";
        checkObject(*sparse, path, kSparse);
        if (const json* indices = member(*sparse, "indices"); indices && indices->is_object())
          checkObject(*indices, path / "indices", kSparseIndices);
        if (const json* values = member(*sparse, "values"); values && values->is_object())
          checkObject(*values, path / "values", kSparseValues);
      }
    if (const json* meshes = top("meshes"))
      for (std::size_t m = 0; m < meshes->size(); ++m) {
        const json* primitives = member((*meshes)[m], "primitives");
        if (!primitives || !primitives->is_array()) continue;
        const JsonPath path = JsonPath() / "meshes" / m / "primitives";
        if (primitives->empty())
          fail(path,
               path.text() + " is empty; a mesh has at least one primitive" + cite("3.7.2.1"));
        for (std::size_t p = 0; p < primitives->size(); ++p) {
          const json& primitive = (*primitives)[p];
          if (!primitive.is_object()) {
            fail(path / p, (path / p).text() + " is " + describe(primitive) +
                               "; a primitive is an object" + cite("3.7.2.1"));
            continue;
          }
          checkObject(primitive, path / p, kPrimitive);
          checkAttributeIndices(member(primitive, "attributes"), path / p / "attributes");
          if (const json* targets = member(primitive, "targets"); targets && targets->is_array())
            for (std::size_t t = 0; t < targets->size(); ++t)
              checkAttributeIndices(&(*targets)[t], path / p / "targets" / t);
        }
      }
    if (const json* materials = top("materials"))
      for (std::size_t m = 0; m < materials->size(); ++m) {
        const json& material = (*materials)[m];
        const JsonPath path = JsonPath() / "materials" / m;
        if (const json* pbr = member(material, "pbrMetallicRoughness"); pbr && pbr->is_object())
          checkObject(*pbr, path / "pbrMetallicRoughness", kPbr);
        for (const TextureSlot& slot : kTextureSlots) {
          const json* object = &material;
          JsonPath at = path;
          for (const char* step : slot.path) {
            object = object ? member(*object, step) : nullptr;
            at = at / step;
          }
          const json* info = object ? member(*object, slot.key) : nullptr;
          if (!info) continue;
          at = at / slot.key;
          if (!info->is_object()) {
            fail(at,
                 at.text() + " is " + describe(*info) + "; it must be an object" + cite("3.9.2"));
            continue;
          }
          checkObject(*info, at, kTextureInfo);
          const json* extensions = member(*info, "extensions");
          const json* transform =
              extensions ? member(*extensions, "KHR_texture_transform") : nullptr;
          if (!transform) continue;
          if (!transform->is_object())
            fail(at / "extensions" / "KHR_texture_transform",
                 (at / "extensions" / "KHR_texture_transform").text() + " is " +
                     describe(*transform) + "; it must be an object" +
                     cite("KHR_texture_transform"));
          else
            checkObject(*transform, at / "extensions" / "KHR_texture_transform", kTextureTransform);
        }
      }
  }

  // An attributes (or morph target) object: each value an index into accessors.
  void checkAttributeIndices(const json* attributes, const JsonPath& path) {
    if (!attributes) return;
    if (!attributes->is_object()) {
      fail(path, path.text() + " is " + describe(*attributes) + "; it must be an object" +
                     cite("3.7.2.1"));
      return;
    }
    for (auto it = attributes->begin(); it != attributes->end(); ++it)
      checkIndex(it.value(), path / it.key(), "accessors", cite("3.7.2.1"));
  }

  // ---- buffers and views

  // The bytes of buffer `b` as far as they are known: its data (a .glb's BIN chunk, a data:
  // URI) or, for a file beside the glTF, its size (bytes empty, read only when needed).
  struct BufferData {
    std::uint64_t size = 0;
    const std::string* bytes = nullptr;  // null: an external file, read on demand
    std::filesystem::path file;
  };

  void checkBuffers() {
    const json* buffers = top("buffers");
    if (!buffers) return;
    data_.resize(buffers->size());
    for (std::size_t b = 0; b < buffers->size(); ++b) {
      const json& buffer = (*buffers)[b];
      const JsonPath path = JsonPath() / "buffers" / b;
      const std::uint64_t length = unsignedMember(buffer, "byteLength");
      const json* uri = member(buffer, "uri");
      BufferData& data = data_[b];
      if (source_.binary && b == 0) {
        // Assimp 5.2 reads the first buffer of a .glb from the BIN chunk, uri or not.
        if (uri) {
          fail(path / "uri", (path / "uri").text() +
                                 " is given, but the first buffer of a .glb is its BIN chunk "
                                 "(Assimp 5.2 reads it from there); leave out its uri" +
                                 cite("4.4.3.3"));
          continue;
        }
        const std::uint64_t have = source_.bin ? source_.bin->size() : 0;
        if (!source_.bin)
          fail(path,
               path.text() + " is the .glb's BIN chunk, but the file has none" + cite("4.4.3.3"));
        else if (have < length)
          fail(path / "byteLength", (path / "byteLength").text() + " is " + std::to_string(length) +
                                        ", but the BIN chunk holds " + plural(have, "bytes") +
                                        "; the chunk must be at least as long" + cite("4.4.3.3"));
        data.size = have;
        data.bytes = source_.bin;
        continue;
      }
      if (!uri) {
        fail(path,
             path.text() + " has no 'uri'" +
                 (source_.binary ? std::string("; only the first buffer of a .glb (its BIN chunk) "
                                               "may leave it out")
                                 : std::string("; a buffer of a .gltf names its data with a uri")) +
                 cite("3.6.1.1"));
        continue;
      }
      const std::string reference = uri->get<std::string>();
      if (reference.rfind("data:", 0) == 0) {
        DataUri decoded = decodeDataUri(reference);
        if (!decoded.problem.empty()) {
          fail(path / "uri", (path / "uri").text() + " is a data: URI that " + decoded.problem +
                                 "; data URIs are 'data:<media type>;base64,<base64 data>'" +
                                 cite("3.6.1.1"));
          continue;
        }
        if (decoded.bytes.size() < length) {
          fail(path / "byteLength",
               (path / "byteLength").text() + " is " + std::to_string(length) +
                   ", but its data: URI holds " + plural(decoded.bytes.size(), "bytes") +
                   "; the data must be at least byteLength long" + cite("3.6.1.1"));
          continue;
        }
        decoded_.push_back(std::make_unique<std::string>(std::move(decoded.bytes)));
        data.bytes = decoded_.back().get();
        data.size = data.bytes->size();
        continue;
      }
      // A file beside the glTF, as Assimp 5.2 opens it (the folder, '/', the uri as written).
      const std::filesystem::path folder = source_.file.parent_path();
      data.file = std::filesystem::path((folder.empty() ? std::string(".") : folder.string()) +
                                        "/" + reference);
      std::error_code ec;
      const bool regular = std::filesystem::is_regular_file(data.file, ec);
      const std::uint64_t size = regular ? std::filesystem::file_size(data.file, ec) : 0;
      if (!regular || ec) {
        fail(path / "uri", (path / "uri").text() + " names '" + reference +
                               "', which is not a file (looked for " + data.file.string() +
                               "); buffer files are relative to the glTF file" + cite("3.6.1.1"));
        continue;
      }
      if (size < length) {
        fail(path / "byteLength", (path / "byteLength").text() + " is " + std::to_string(length) +
                                      ", but '" + reference + "' holds " + plural(size, "bytes") +
                                      "; the file must be at least byteLength long" +
                                      cite("3.6.1.1"));
        continue;
      }
      data.size = size;
    }
  }

  // The bytes of buffer b (an external file read once).
  const std::string* bytesOf(std::size_t b) {
    if (b >= data_.size()) return nullptr;
    BufferData& data = data_[b];
    if (data.bytes || data.file.empty()) return data.bytes;
    std::ifstream in(data.file, std::ios::binary);
    decoded_.push_back(std::make_unique<std::string>((std::istreambuf_iterator<char>(in)),
                                                     std::istreambuf_iterator<char>()));
    data.bytes = decoded_.back().get();
    return data.bytes;
  }

  void checkBufferViews() {
    const json* views = top("bufferViews");
    if (!views) return;
    const json& buffers = *top("buffers");  // every view names one (checkProperties)
    for (std::size_t v = 0; v < views->size(); ++v) {
      const json& view = (*views)[v];
      const JsonPath path = JsonPath() / "bufferViews" / v;
      const std::uint64_t b = unsignedMember(view, "buffer");
      const std::uint64_t offset = unsignedMember(view, "byteOffset");
      const std::uint64_t length = unsignedMember(view, "byteLength");
      const std::uint64_t bufferLength = unsignedMember(buffers[b], "byteLength");
      if (offset + length > bufferLength)
        fail(path, path.text() + " spans bytes " + std::to_string(offset) + " to " +
                       std::to_string(offset + length) + " of buffers[" + std::to_string(b) +
                       "], which has " + plural(bufferLength, "bytes") +
                       "; a bufferView lies within its buffer" + cite("3.6.1.1"));
      if (const json* stride = member(view, "byteStride")) {
        const std::uint64_t s = unsignedOf(*stride).value_or(0);
        if (s > 252 || s % 4 != 0)
          fail(path / "byteStride", (path / "byteStride").text() + " is " + std::to_string(s) +
                                        "; a stride is a multiple of 4 from 4 to 252" +
                                        cite("3.6.1.1"));
      }
    }
  }

  // ---- accessors

  struct AccessorInfo {
    std::uint64_t count = 0;
    std::int64_t componentType = 0;
    std::string type;
    bool normalized = false;
  };
  AccessorInfo accessorInfo(std::size_t a) const {
    const json& accessor = (*top("accessors"))[a];
    AccessorInfo info;
    info.count = unsignedMember(accessor, "count");
    info.componentType = std::int64_t(unsignedMember(accessor, "componentType"));
    info.type = stringMember(accessor, "type");
    if (const json* n = member(accessor, "normalized"); n && n->is_boolean())
      info.normalized = n->get<bool>();
    return info;
  }

  void checkAccessors() {
    const json* accessors = top("accessors");
    if (!accessors) return;
    for (std::size_t a = 0; a < accessors->size(); ++a) {
      const json& accessor = (*accessors)[a];
      const JsonPath path = JsonPath() / "accessors" / a;
      const AccessorInfo info = accessorInfo(a);
      const std::uint64_t element = componentCount(info.type) * componentSize(info.componentType);
      const std::uint64_t offset = unsignedMember(accessor, "byteOffset");
      if (const json* view = member(accessor, "bufferView")) {
        const std::uint64_t v = unsignedOf(*view).value_or(0);
        const json& bufferView = (*top("bufferViews"))[v];
        const std::uint64_t stride = unsignedMember(bufferView, "byteStride", element);
        const std::uint64_t length = unsignedMember(bufferView, "byteLength");
        if (stride < element) {
          fail(path, path.text() + " has elements of " + plural(element, "bytes") +
                         ", longer than the byteStride " + std::to_string(stride) +
                         " of bufferViews[" + std::to_string(v) +
                         "]; the stride must hold an element" + cite("3.6.2.4"));
          continue;
        }
        const std::uint64_t end = offset + (info.count - 1) * stride + element;
        if (end > length) {
          fail(path, path.text() + " reads " + plural(info.count, "elements") + " of " +
                         plural(element, "bytes") + " from byte " + std::to_string(offset) +
                         (stride != element ? " every " + plural(stride, "bytes") : "") +
                         ", to byte " + std::to_string(end) + " of bufferViews[" +
                         std::to_string(v) + "], which has " + plural(length, "bytes") +
                         "; an accessor's elements lie within its bufferView" + cite("3.6.2.4"));
          continue;
        }
      } else if (info.count > kGltfMaxElementsWithoutBufferView) {
        fail(path / "count",
             (path / "count").text() + " is " + std::to_string(info.count) +
                 " for an accessor without a bufferView (zeros made in memory); flypath reads "
                 "at most " +
                 std::to_string(kGltfMaxElementsWithoutBufferView) + " such elements" +
                 cite("3.6.2.3"));
        continue;
      }
      if (const json* sparse = member(accessor, "sparse")) checkSparse(*sparse, path, info);
    }
  }

  void checkSparse(const json& sparse, const JsonPath& accessorPath, const AccessorInfo& info) {
    const JsonPath path = accessorPath / "sparse";
    const std::uint64_t count = unsignedMember(sparse, "count");
    if (count > info.count) {
      fail(path / "count", (path / "count").text() + " is " + std::to_string(count) +
                               ", more than the accessor's " + plural(info.count, "elements") +
                               "; a sparse accessor replaces some of its elements" +
                               cite("3.6.2.3"));
      return;
    }
    const json& indices = *member(sparse, "indices");
    const json& values = *member(sparse, "values");
    const json& views = *top("bufferViews");
    const auto within = [&](const json& part, const JsonPath& at, std::uint64_t bytes) {
      const std::uint64_t v = unsignedMember(part, "bufferView");
      const std::uint64_t offset = unsignedMember(part, "byteOffset");
      const std::uint64_t length = unsignedMember(views[v], "byteLength");
      if (offset + bytes <= length) return true;
      fail(at, at.text() + " reads " + plural(bytes, "bytes") + " from byte " +
                   std::to_string(offset) + " of bufferViews[" + std::to_string(v) +
                   "], which has " + plural(length, "bytes") + "; sparse " +
                   (&part == &indices ? "indices" : "values") + " lie within their bufferView" +
                   cite("3.6.2.3"));
      return false;
    };
    const std::int64_t indexType = std::int64_t(unsignedMember(indices, "componentType"));
    const std::uint64_t indexSize = componentSize(indexType);
    const std::uint64_t element = componentCount(info.type) * componentSize(info.componentType);
    const bool indicesFit = within(indices, path / "indices", count * indexSize);
    const bool valuesFit = within(values, path / "values", count * element);
    if (!indicesFit || !valuesFit) return;

    // The indices themselves: below the accessor's count (Assimp 5.2 writes the values at
    // them unchecked) and strictly increasing.
    const std::uint64_t v = unsignedMember(indices, "bufferView");
    const std::uint64_t b = unsignedMember(views[v], "buffer");
    const std::string* bytes = bytesOf(b);
    const std::uint64_t start =
        unsignedMember(views[v], "byteOffset") + unsignedMember(indices, "byteOffset");
    if (!bytes || start + count * indexSize > bytes->size()) return;  // reported with the buffer
    std::uint64_t previous = 0;
    for (std::uint64_t k = 0; k < count; ++k) {
      const unsigned char* at =
          reinterpret_cast<const unsigned char*>(bytes->data()) + start + k * indexSize;
      std::uint64_t index = 0;
      for (std::uint64_t byte = 0; byte < indexSize; ++byte)
        index |= std::uint64_t(at[byte]) << (8 * byte);
      if (index >= info.count) {
        fail(path / "indices",
             (path / "indices").text() + " holds the index " + std::to_string(index) + " (entry " +
                 std::to_string(k) + "), but the accessor has " + plural(info.count, "elements") +
                 "; sparse indices are below the accessor's count" + cite("3.6.2.3"));
        return;
      }
      if (k > 0 && index <= previous) {
        fail(path / "indices", (path / "indices").text() + " holds " + std::to_string(index) +
                                   " after " + std::to_string(previous) + " (entry " +
                                   std::to_string(k) + "); sparse indices strictly increase" +
                                   cite("3.6.2.3"));
        return;
      }
      previous = index;
    }
  }

  // ---- meshes

  // The semantic `name` belongs to (TEXCOORD_3 to TEXCOORD), or null.
  static const Semantic* semanticOf(const std::string& name) {
    for (const Semantic& semantic : kSemantics) {
      const std::string base = semantic.name;
      if (!semantic.numbered) {
        if (name == base) return &semantic;
        continue;
      }
      if (name.size() < base.size() + 2 || name.compare(0, base.size() + 1, base + "_") != 0)
        continue;
      const std::string digits = name.substr(base.size() + 1);
      if (digits.size() > 4 || (digits.size() > 1 && digits[0] == '0') ||
          !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
        continue;
      return &semantic;
    }
    return nullptr;
  }

  void checkMeshes() {
    const json* meshes = top("meshes");
    if (!meshes) return;
    for (std::size_t m = 0; m < meshes->size(); ++m) {
      const json& primitives = *member((*meshes)[m], "primitives");
      for (std::size_t p = 0; p < primitives.size(); ++p)
        checkPrimitive(primitives[p], JsonPath() / "meshes" / m / "primitives" / p);
    }
  }

  void checkPrimitive(const json& primitive, const JsonPath& path) {
    const json& attributes = *member(primitive, "attributes");
    const JsonPath attributesPath = path / "attributes";
    if (attributes.empty()) {
      fail(attributesPath, attributesPath.text() +
                               " is empty; a primitive has at least one attribute" +
                               cite("3.7.2.1"));
      return;
    }
    std::optional<std::uint64_t> vertices;
    std::string first;
    bool ok = true;
    for (auto it = attributes.begin(); it != attributes.end(); ++it) {
      const std::string& name = it.key();
      const JsonPath at = attributesPath / name;
      const AccessorInfo info = accessorInfo(std::size_t(unsignedOf(it.value()).value_or(0)));
      const Semantic* semantic = semanticOf(name);
      if (!semantic) {
        if (!name.empty() && name[0] == '_') continue;  // the application's own
        fail(at, attributesPath.text() + " has the attribute '" + name +
                     "'; attributes are POSITION, NORMAL, TANGENT, TEXCOORD_n, COLOR_n, "
                     "JOINTS_n, WEIGHTS_n or names starting with '_'" +
                     cite("3.7.2.1"));
        ok = false;
        continue;
      }
      const bool typeOk = std::any_of(semantic->types.begin(), semantic->types.end(),
                                      [&](const char* t) { return info.type == t; });
      const bool componentOk =
          std::find(semantic->componentTypes.begin(), semantic->componentTypes.end(),
                    info.componentType) != semantic->componentTypes.end() &&
          (!semantic->normalizedIntegers || info.componentType == 5126 || info.normalized);
      if (!typeOk || !componentOk) {
        std::string types, components;
        for (const char* t : semantic->types)
          types += (types.empty() ? "" : " or ") + std::string(t);
        for (const std::int64_t c : semantic->componentTypes)
          components += (components.empty() ? "" : ", ") + codeName(kComponentTypes, c) +
                        (semantic->normalizedIntegers && c != 5126 ? " normalized" : "");
        fail(at, at.text() + " names accessors[" +
                     std::to_string(unsignedOf(it.value()).value_or(0)) + "], a " + info.type +
                     " of " + codeName(kComponentTypes, info.componentType) +
                     (info.normalized ? " normalized" : "") + "; " + name + " takes a " + types +
                     " of " + components + cite("3.7.2.1"));
        ok = false;
        continue;
      }
      if (!vertices) {
        vertices = info.count;
        first = name;
      } else if (*vertices != info.count) {
        fail(at, at.text() + " has " + plural(info.count, "elements") + ", but " + first + " has " +
                     std::to_string(*vertices) +
                     "; all attributes of a primitive have the same count" + cite("3.7.2.1"));
        ok = false;
      }
    }
    if (!ok) return;
    const std::int64_t mode = std::int64_t(unsignedMember(primitive, "mode", 4));
    std::uint64_t drawn = member(attributes, "POSITION") ? vertices.value_or(0) : 0;
    if (const json* indices = member(primitive, "indices")) {
      const std::size_t a = std::size_t(unsignedOf(*indices).value_or(0));
      const AccessorInfo info = accessorInfo(a);
      if (info.type != "SCALAR" || (info.componentType != 5121 && info.componentType != 5123 &&
                                    info.componentType != 5125)) {
        fail(path / "indices", (path / "indices").text() + " names accessors[" + std::to_string(a) +
                                   "], a " + info.type + " of " +
                                   codeName(kComponentTypes, info.componentType) +
                                   "; indices are a SCALAR of 5121 (UNSIGNED_BYTE), 5123 "
                                   "(UNSIGNED_SHORT) or 5125 (UNSIGNED_INT)" +
                                   cite("3.7.2.1"));
        return;
      }
      if (!member(attributes, "POSITION")) return;  // not drawn (readGltfFacts drops it)
      drawn = info.count;
    }
    if (!member(attributes, "POSITION")) return;
    if (mode >= 0 && mode <= 6 && std::int64_t(drawn) < kMinimumVertices[mode]) {
      static const char* const names[] = {"POINTS",      "LINES",     "LINE_LOOP",
                                          "LINE_STRIP",  "TRIANGLES", "TRIANGLE_STRIP",
                                          "TRIANGLE_FAN"};
      fail(path, path.text() + " draws " + plural(drawn, "vertices") + " as " + names[mode] +
                     "; that mode needs at least " + std::to_string(kMinimumVertices[mode]) +
                     cite("3.7.2.1"));
    }
  }

  // ---- nodes and scenes

  void checkNodes() {
    const json* nodes = top("nodes");
    const std::size_t count = nodes ? nodes->size() : 0;
    std::vector<std::optional<std::size_t>> parent(count);
    for (std::size_t n = 0; n < count; ++n) {
      const json* children = member((*nodes)[n], "children");
      if (!children) continue;
      for (std::size_t k = 0; k < children->size(); ++k) {
        const std::size_t child = std::size_t(unsignedOf((*children)[k]).value_or(0));
        const JsonPath at = JsonPath() / "nodes" / n / "children" / k;
        if (child == n) {
          fail(at, at.text() + " is the node itself; nodes form trees" + cite("3.5.2"));
        } else if (parent[child]) {
          fail(at, at.text() + " is node " + std::to_string(child) + ", already a child of nodes[" +
                       std::to_string(*parent[child]) +
                       "]; a node has one parent at most (nodes form trees)" + cite("3.5.2"));
        } else {
          parent[child] = n;
        }
      }
    }
    // Cycles: with one parent each, a cycle is a walk up that comes back.
    std::vector<int> state(count, 0);  // 0 unseen, 1 on the current walk, 2 reaches a root
    for (std::size_t n = 0; n < count; ++n) {
      std::vector<std::size_t> walk;
      std::size_t at = n;
      while (state[at] == 0) {
        state[at] = 1;
        walk.push_back(at);
        if (!parent[at]) break;
        at = *parent[at];
      }
      if (state[at] == 1 && parent[at]) {
        // `at` is on this walk and has a parent on it: a cycle through `at`.
        fail(JsonPath() / "nodes" / at / "children",
             (JsonPath() / "nodes" / at).text() +
                 " is its own ancestor (its children lead back to it); nodes form trees" +
                 cite("3.5.2"));
        for (std::size_t w : walk) state[w] = 2;
        // Report each cycle once: break the parent link.
        parent[at].reset();
        continue;
      }
      for (std::size_t w : walk) state[w] = 2;
    }
    // Scenes list root nodes, each once.
    const json* scenes = top("scenes");
    if (!scenes) return;
    for (std::size_t s = 0; s < scenes->size(); ++s) {
      const json* roots = member((*scenes)[s], "nodes");
      if (!roots) continue;
      std::vector<bool> seen(count, false);
      for (std::size_t k = 0; k < roots->size(); ++k) {
        const std::size_t node = std::size_t(unsignedOf((*roots)[k]).value_or(0));
        const JsonPath at = JsonPath() / "scenes" / s / "nodes" / k;
        if (seen[node])
          fail(at, at.text() + " lists node " + std::to_string(node) +
                       " again; a scene lists each root once" + cite("3.5.1"));
        else if (parent[node])
          fail(at, at.text() + " is node " + std::to_string(node) + ", a child of nodes[" +
                       std::to_string(*parent[node]) + "]; a scene lists root nodes" +
                       cite("3.5.1"));
        seen[node] = true;
      }
    }
  }

  // ---- images

  void checkImages() {
    const json* images = top("images");
    if (!images) return;
    for (std::size_t i = 0; i < images->size(); ++i) {
      const json& image = (*images)[i];
      const JsonPath path = JsonPath() / "images" / i;
      const bool uri = member(image, "uri") != nullptr;
      const bool view = member(image, "bufferView") != nullptr;
      if (uri == view) {
        fail(path, path.text() +
                       (uri ? " has both a 'uri' and a 'bufferView'"
                            : " has neither a 'uri' nor a 'bufferView'") +
                       "; an image has one of them" + cite("3.8.3"));
        continue;
      }
      if (uri) {
        const std::string reference = stringMember(image, "uri");
        if (reference.rfind("data:", 0) == 0) {
          const DataUri decoded = decodeDataUri(reference);
          if (!decoded.problem.empty())
            fail(path / "uri", (path / "uri").text() + " is a data: URI that " + decoded.problem +
                                   "; data URIs are 'data:<media type>;base64,<base64 data>'" +
                                   cite("3.8.3"));
        }
        continue;
      }
      const std::string mime = stringMember(image, "mimeType");
      const bool mimeOk = mime.rfind("image/", 0) == 0 && mime.size() > 6 &&
                          std::all_of(mime.begin() + 6, mime.end(), [](char c) {
                            return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' ||
                                   c == '+' || c == '.';
                          });
      if (!mimeOk)
        fail(member(image, "mimeType") ? path / "mimeType" : path,
             path.text() +
                 (member(image, "mimeType") ? " has the mimeType \"" + mime + "\""
                                            : std::string(" has a bufferView but no mimeType")) +
                 "; an image in a bufferView names its type, image/png or image/jpeg" +
                 cite("3.8.3"));
    }
  }

  const json& doc_;
  const GltfSource& source_;
  std::vector<Diagnostic> problems_;
  std::size_t problemCount_ = 0;
  std::vector<BufferData> data_;
  std::vector<std::unique_ptr<std::string>> decoded_;
};

}  // namespace

void checkGltfStructure(const json& document, const GltfSource& source) {
  if (source.json) {
    const std::size_t deep = jsonNestingBeyond(*source.json, kGltfJsonDepthLimit);
    if (deep != std::string::npos) {
      const SourceLoc loc = source.binary ? SourceLoc{source.file.string(), 0, 0}
                                          : textLocation(source.file, *source.json, deep);
      throw Error(loc, "the glTF file's JSON nests objects and arrays more than " +
                           std::to_string(kGltfJsonDepthLimit) +
                           " deep here; flypath reads glTF JSON up to that depth");
    }
  }
  Checker(document, source).run();
}

}  // namespace flypath::geometry
