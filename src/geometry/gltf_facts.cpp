#include "geometry/gltf_facts.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <optional>
#include <utility>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "geometry/gltf_json_path.h"
#include "geometry/gltf_structure.h"

namespace flypath::geometry {

namespace {

using nlohmann::json;

std::string quotedPath(const std::filesystem::path& file) {
  return "'" + file.string() + "'";
}

// nlohmann's message without its "[json.exception.parse_error.101] parse error at line 1,
// column 44: " prefix (flypath says where itself).
std::string parseReason(const json::parse_error& e) {
  std::string what = e.what();
  const std::size_t column = what.find("column ");
  if (column != std::string::npos) {
    const std::size_t colon = what.find(": ", column);
    if (colon != std::string::npos) return what.substr(colon + 2);
  }
  const std::size_t bracket = what.find("] ");
  return bracket == std::string::npos ? what : what.substr(bracket + 2);
}

std::uint32_t littleEndian32(const unsigned char* bytes) {
  return std::uint32_t(bytes[0]) | std::uint32_t(bytes[1]) << 8 | std::uint32_t(bytes[2]) << 16 |
         std::uint32_t(bytes[3]) << 24;
}

// The chunks of a .glb (binary glTF: a 12-byte header, the JSON chunk, then the BIN chunk if
// the file has one; glTF 2.0 §4): the JSON text, and the BIN chunk's bytes.
struct GlbChunks {
  std::string json;
  std::optional<std::string> bin;
};

GlbChunks glbChunks(const std::filesystem::path& file, const std::string& bytes,
                    const SourceLoc& where) {
  const auto fail = [&](const std::string& what) {
    throw Error(where, "the glTF file " + quotedPath(file) + " is not a valid .glb: " + what);
  };
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  if (bytes.size() < 20) fail("it is shorter than a .glb header (20 bytes)");
  if (std::memcmp(data, "glTF", 4) != 0) fail("it does not start with the magic 'glTF'");
  if (littleEndian32(data + 4) != 2)
    fail("its container version is " + std::to_string(littleEndian32(data + 4)) +
         "; flypath reads glTF 2.0");
  const std::uint32_t length = littleEndian32(data + 12);
  if (littleEndian32(data + 16) != 0x4E4F534Au) fail("its first chunk is not the JSON chunk");
  if (std::uint64_t(length) + 20 > bytes.size())
    fail("its JSON chunk claims " + std::to_string(length) + " bytes but the file has only " +
         std::to_string(bytes.size() - 20) + " after the header");
  GlbChunks chunks;
  chunks.json = bytes.substr(20, length);
  // The next chunk starts on a 4-byte boundary; BIN is the only other chunk flypath reads.
  const std::uint64_t next = (std::uint64_t(length) + 20 + 3) / 4 * 4;
  if (next + 8 <= bytes.size() && littleEndian32(data + next + 4) == 0x004E4942u) {
    const std::uint32_t binLength = littleEndian32(data + next);
    if (next + 8 + binLength > bytes.size())
      fail("its BIN chunk claims " + std::to_string(binLength) + " bytes but the file has only " +
           std::to_string(bytes.size() - next - 8) + " after the chunk's header");
    chunks.bin = bytes.substr(std::size_t(next + 8), binLength);
  }
  return chunks;
}

// Where the string `needle` ("\"name\"") first occurs in `text` after `from`; npos if not.
std::size_t findAfter(const std::string& text, const std::string& needle, std::size_t from) {
  return from == std::string::npos ? std::string::npos : text.find(needle, from);
}

double jsonNumberOr(const json& object, const char* key, double fallback) {
  const auto it = object.find(key);
  return it != object.end() && it->is_number() ? it->get<double>() : fallback;
}

TextureTransform textureTransform(const json& textureInfo) {
  TextureTransform transform;
  if (!textureInfo.is_object()) return transform;
  const auto extensions = textureInfo.find("extensions");
  if (extensions == textureInfo.end() || !extensions->is_object()) return transform;
  const auto khr = extensions->find("KHR_texture_transform");
  if (khr == extensions->end() || !khr->is_object()) return transform;
  const auto pair = [&](const char* key, glm::dvec2 fallback) {
    const auto it = khr->find(key);
    if (it == khr->end() || !it->is_array() || it->size() != 2 || !(*it)[0].is_number() ||
        !(*it)[1].is_number())
      return fallback;
    return glm::dvec2((*it)[0].get<double>(), (*it)[1].get<double>());
  };
  transform.offset = pair("offset", glm::dvec2(0.0));
  transform.scale = pair("scale", glm::dvec2(1.0));
  transform.rotation = jsonNumberOr(*khr, "rotation", 0.0);
  return transform;
}

GltfMaterialFacts materialFacts(const json& material) {
  GltfMaterialFacts facts;
  if (!material.is_object()) return facts;
  if (const auto name = material.find("name"); name != material.end() && name->is_string())
    facts.name = name->get<std::string>();
  const json empty = json::object();
  const auto member = [&](const json& object, const char* key) -> const json& {
    const auto it = object.find(key);
    return it != object.end() && it->is_object() ? *it : empty;
  };
  const json& pbr = member(material, "pbrMetallicRoughness");
  if (const auto factor = pbr.find("baseColorFactor");
      factor != pbr.end() && factor->is_array() && factor->size() == 4)
    for (int c = 0; c < 4; ++c)
      if ((*factor)[c].is_number()) facts.baseColorFactor[c] = (*factor)[c].get<double>();
  facts.baseColor = textureTransform(member(pbr, "baseColorTexture"));
  facts.metallicRoughness = textureTransform(member(pbr, "metallicRoughnessTexture"));
  facts.normal = textureTransform(member(material, "normalTexture"));
  facts.normalScale = jsonNumberOr(member(material, "normalTexture"), "scale", 1.0);
  facts.emissive = textureTransform(member(material, "emissiveTexture"));
  if (const auto mode = material.find("alphaMode"); mode != material.end() && mode->is_string()) {
    if (*mode == "MASK") facts.alphaMode = AlphaMode::Mask;
    if (*mode == "BLEND") facts.alphaMode = AlphaMode::Blend;
  }
  facts.alphaCutoff = jsonNumberOr(material, "alphaCutoff", 0.5);
  if (const auto sided = material.find("doubleSided");
      sided != material.end() && sided->is_boolean())
    facts.doubleSided = sided->get<bool>();
  facts.emissiveStrength =
      jsonNumberOr(member(member(material, "extensions"), "KHR_materials_emissive_strength"),
                   "emissiveStrength", 1.0);
  return facts;
}

// What a required extension that flypath cannot honour would change, for the message.
std::string extensionKind(const std::string& name) {
  if (name == "KHR_draco_mesh_compression" || name == "EXT_meshopt_compression")
    return "compressed geometry";
  if (name == "KHR_mesh_quantization") return "quantized geometry";
  if (name == "KHR_texture_basisu" || name == "EXT_texture_webp")
    return "textures in a format flypath does not read";
  return "not implemented by flypath";
}

// The document as Assimp 5.2 is to read it: only what flypath renders, so that nothing else
// of the file can trip Assimp. Animations, skins, cameras, morph targets and KHR_lights_punctual
// lights go (flypath renders the static scene; Assimp 5.2 dereferences a skin's
// inverseBindMatrices, which glTF makes optional, without looking), as do primitives without
// POSITION (nothing to draw), long mesh names, and Draco-compressed primitives keep only their
// uncompressed fallback.
void assimpDocument(json& document) {
  for (const char* unused : {"animations", "skins", "cameras"}) document.erase(unused);
  if (const auto used = document.find("extensionsUsed");
      used != document.end() && used->is_array()) {
    json kept = json::array();
    for (const json& name : *used)
      if (name != "KHR_lights_punctual" && name != "KHR_draco_mesh_compression")
        kept.push_back(name);
    *used = std::move(kept);
  }
  if (const auto nodes = document.find("nodes"); nodes != document.end() && nodes->is_array())
    for (json& node : *nodes)
      if (node.is_object())
        for (const char* unused : {"skin", "camera", "weights"}) node.erase(unused);
  if (const auto meshes = document.find("meshes"); meshes != document.end() && meshes->is_array())
    for (json& mesh : *meshes) {
      if (!mesh.is_object()) continue;
      mesh.erase("weights");
      // Assimp 5.2 keeps names in fixed 1024-byte strings and appends "-<primitive>" to a
      // mesh's; flypath does not use mesh names.
      if (const auto name = mesh.find("name"); name != mesh.end() && name->is_string() &&
                                               name->get_ref<const std::string&>().size() > 900)
        mesh.erase("name");
      const auto primitives = mesh.find("primitives");
      if (primitives == mesh.end() || !primitives->is_array()) continue;
      json kept = json::array();
      for (json& primitive : *primitives) {
        if (!primitive.is_object()) continue;
        primitive.erase("targets");
        const auto attributes = primitive.find("attributes");
        if (attributes == primitive.end() || !attributes->is_object() ||
            !attributes->contains("POSITION"))
          continue;
        kept.push_back(std::move(primitive));
      }
      *primitives = std::move(kept);
    }
}

}  // namespace

const std::vector<std::string>& supportedRequiredGltfExtensions() {
  static const std::vector<std::string> names = {"KHR_materials_emissive_strength",
                                                 "KHR_texture_transform"};
  return names;
}

bool isGltfFile(const std::filesystem::path& file) {
  std::string extension = file.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return extension == ".gltf" || extension == ".glb";
}

GltfFacts readGltfFacts(const std::filesystem::path& file, const SourceLoc& where) {
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    const int error = errno;
    throw IoError(where,
                  "cannot read the glTF file " + quotedPath(file) + ": " + std::strerror(error));
  }
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::string extension = file.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  const bool binary = extension == ".glb";
  GlbChunks chunks;
  if (binary) chunks = glbChunks(file, bytes, where);
  const std::string& text = binary ? chunks.json : bytes;

  json document;
  try {
    document = json::parse(text);
  } catch (const json::parse_error& e) {
    const std::size_t offset = e.byte > 0 ? e.byte - 1 : 0;
    if (binary)
      throw Error(where, "the glTF file " + quotedPath(file) +
                             ": its JSON chunk does not parse at byte " + std::to_string(offset) +
                             ": " + parseReason(e));
    throw Error(textLocation(file, text, offset),
                "the glTF file is not valid JSON: " + parseReason(e) +
                    "; a .gltf is one JSON object (glTF 2.0)");
  } catch (const json::exception& e) {
    // A number beyond double's range ("number overflow parsing '1e400'"): at that number.
    std::string what = e.what();
    const std::size_t bracket = what.find("] ");
    if (bracket != std::string::npos) what = what.substr(bracket + 2);
    std::size_t at = std::string::npos;
    const std::size_t open = what.find('\''), close = what.rfind('\'');
    if (open != std::string::npos && close > open)
      at = text.find(what.substr(open + 1, close - open - 1));
    throw Error(binary || at == std::string::npos ? where : textLocation(file, text, at),
                "the glTF file " + quotedPath(file) + " holds JSON flypath cannot read: " + what +
                    "; numbers must be within the range of a double");
  }
  const SourceLoc top = binary ? where : SourceLoc{file.string(), 1, 1};
  if (!document.is_object())
    throw Error(top, "the glTF file " + quotedPath(file) +
                         " holds JSON that is not an object; a glTF file is one JSON object "
                         "with 'asset', 'meshes', 'nodes', ...");

  // asset.version: "2.0" (or a later 2.x, which readers of 2.0 read).
  const auto asset = document.find("asset");
  std::string version;
  if (asset != document.end() && asset->is_object())
    if (const auto v = asset->find("version"); v != asset->end() && v->is_string())
      version = v->get<std::string>();
  if (version.rfind("2.", 0) != 0) {
    const std::size_t at = text.find("\"asset\"");
    throw Error(binary || at == std::string::npos ? top : textLocation(file, text, at),
                "the glTF file " + quotedPath(file) +
                    (version.empty() ? std::string(" has no asset.version")
                                     : " is glTF version '" + version + "'") +
                    "; flypath reads glTF 2.0");
  }

  // Required extensions: one flypath cannot honour would change what the file means.
  if (const auto required = document.find("extensionsRequired");
      required != document.end() && required->is_array()) {
    const std::vector<std::string>& supported = supportedRequiredGltfExtensions();
    std::vector<Diagnostic> problems;
    for (const json& entry : *required) {
      if (!entry.is_string()) continue;
      const std::string name = entry.get<std::string>();
      if (std::find(supported.begin(), supported.end(), name) != supported.end()) continue;
      const std::size_t at =
          findAfter(text, "\"" + name + "\"", text.find("\"extensionsRequired\""));
      std::string list;
      for (const std::string& s : supported) list += (list.empty() ? "" : ", ") + s;
      problems.push_back(Diagnostic{
          binary || at == std::string::npos ? where : textLocation(file, text, at),
          "the glTF file " + quotedPath(file) + " requires the extension '" + name + "' (" +
              extensionKind(name) + "), which flypath cannot read; it reads files that require " +
              list + " or nothing, so export the file without '" + name + "'"});
    }
    if (!problems.empty()) throw Error(std::move(problems));
  }

  // What Assimp trusts (geometry/gltf_structure.h).
  checkGltfStructure(document,
                     GltfSource{file, &text, binary, chunks.bin ? &*chunks.bin : nullptr});

  GltfFacts facts;
  if (const auto materials = document.find("materials");
      materials != document.end() && materials->is_array()) {
    for (json& material : *materials) {
      facts.materials.push_back(materialFacts(material));
      if (material.is_object()) material["name"] = gltfMaterialTag(facts.materials.size() - 1);
    }
  }
  assimpDocument(document);
  const std::string tagged = document.dump();
  if (!binary) {
    facts.taggedFile = tagged;
  } else {
    // The header, the tagged JSON chunk (padded with spaces to 4 bytes, as the specification
    // asks) and the BIN chunk as it is: nothing else of the file reaches Assimp.
    std::string chunk = tagged;
    while (chunk.size() % 4 != 0) chunk += ' ';
    std::string out = bytes.substr(0, 8) + std::string(12, '\0');
    const auto put32 = [&](std::size_t at, std::uint32_t v) {
      for (int k = 0; k < 4; ++k) out[at + std::size_t(k)] = char((v >> (8 * k)) & 0xffu);
    };
    put32(12, std::uint32_t(chunk.size()));
    put32(16, 0x4E4F534Au);
    out += chunk;
    if (chunks.bin) {
      const std::size_t header = out.size();
      out += std::string(8, '\0');
      put32(header, std::uint32_t(chunks.bin->size()));
      put32(header + 4, 0x004E4942u);
      out += *chunks.bin;
    }
    put32(8, std::uint32_t(out.size()));
    facts.taggedFile = std::move(out);
  }
  return facts;
}

std::vector<ReferencedFile> gltfReferencedFiles(const std::filesystem::path& file) {
  std::vector<ReferencedFile> files;
  std::ifstream in(file, std::ios::binary);
  if (!in) return files;
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  json document;
  try {
    std::string extension = file.extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    document = json::parse(extension == ".glb" ? glbChunks(file, bytes, SourceLoc{}).json : bytes);
  } catch (const std::exception&) {
    return files;  // readGltfFacts says what is wrong with it
  }
  if (!document.is_object()) return files;
  const auto add = [&](const char* kind, const std::filesystem::path& path) {
    addReferencedFile(files, kind, path);
  };
  const std::pair<const char*, const char*> lists[] = {{"buffers", "buffer"},
                                                       {"images", "texture"}};
  for (const auto& [member, kind] : lists) {
    const auto list = document.find(member);
    if (list == document.end() || !list->is_array()) continue;
    for (const json& entry : *list) {
      if (!entry.is_object()) continue;
      const auto uri = entry.find("uri");
      if (uri == entry.end() || !uri->is_string()) continue;
      const std::string reference = uri->get<std::string>();
      if (reference.rfind("data:", 0) == 0) continue;  // in the file itself
      const std::filesystem::path folder = file.parent_path();
      add(kind, folder / reference);
      // URIs may be percent-encoded ("my%20texture.png").
      std::string decoded;
      for (std::size_t i = 0; i < reference.size(); ++i) {
        if (reference[i] == '%' && i + 2 < reference.size() &&
            std::isxdigit(static_cast<unsigned char>(reference[i + 1])) &&
            std::isxdigit(static_cast<unsigned char>(reference[i + 2]))) {
          decoded += char(std::stoi(reference.substr(i + 1, 2), nullptr, 16));
          i += 2;
        } else {
          decoded += reference[i];
        }
      }
      if (decoded != reference) add(kind, folder / decoded);
    }
  }
  return files;
}

std::string gltfMaterialTag(std::size_t index) {
  return "flypath-gltf-material-" + std::to_string(index);
}

int gltfMaterialIndex(const std::string& name) {
  static const std::string prefix = "flypath-gltf-material-";
  if (name.rfind(prefix, 0) != 0 || name.size() == prefix.size()) return -1;
  int index = 0;
  for (std::size_t i = prefix.size(); i < name.size(); ++i) {
    if (!std::isdigit(static_cast<unsigned char>(name[i])) || index > 100000000) return -1;
    index = 10 * index + (name[i] - '0');
  }
  return index;
}

}  // namespace flypath::geometry
