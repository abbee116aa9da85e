#pragma once

// A textured glTF 2.0 quad written by tests: name.gltf (JSON) beside name.bin (the buffer).
// In glTF's own coordinates the quad spans (-1, -1, 0) ... (1, 1, 0), faces +z, and its
// texture coordinates put the image's top-left corner (glTF's uv (0, 0)) at (-1, 1, 0) and
// its bottom-right at (1, -1, 0): looking down -z with y up, the picture appears upright.

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace flypath::testing {

// `texture`: the image's uri relative to the .gltf ("" for none); `factor`: baseColorFactor.
inline void writeGltfQuad(const std::filesystem::path& gltf, const std::string& texture,
                          const float factor[4], double metallic = 0.0, double roughness = 1.0) {
  const float positions[] = {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0};
  const float normals[] = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
  const float uvs[] = {0, 1, 1, 1, 1, 0, 0, 0};
  const std::uint16_t indices[] = {0, 1, 2, 0, 2, 3};
  std::vector<char> bin;
  const auto append = [&](const void* data, std::size_t size) {
    const char* bytes = static_cast<const char*>(data);
    bin.insert(bin.end(), bytes, bytes + size);
  };
  append(positions, sizeof positions);  // 0, 48
  append(normals, sizeof normals);      // 48, 48
  append(uvs, sizeof uvs);              // 96, 32
  append(indices, sizeof indices);      // 128, 12
  std::filesystem::path binPath = gltf;
  binPath.replace_extension(".bin");
  std::ofstream(binPath, std::ios::binary).write(bin.data(), std::streamsize(bin.size()));
  std::string material = R"({"name": "quad", "pbrMetallicRoughness": {"baseColorFactor": [)" +
                         std::to_string(factor[0]) + ", " + std::to_string(factor[1]) + ", " +
                         std::to_string(factor[2]) + ", " + std::to_string(factor[3]) +
                         "], \"metallicFactor\": " + std::to_string(metallic) +
                         ", \"roughnessFactor\": " + std::to_string(roughness);
  if (!texture.empty()) material += R"(, "baseColorTexture": {"index": 0})";
  material += "}}";
  std::string json = R"({
  "asset": {"version": "2.0"},
  "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2},
                              "indices": 3, "material": 0}]}],
  "materials": [)" + material +
                     "],\n";
  if (!texture.empty())
    json += R"(  "textures": [{"source": 0}], "images": [{"uri": ")" + texture + "\"}],\n";
  json += R"(  "buffers": [{"byteLength": 140, "uri": ")" + binPath.filename().string() + R"("}],
  "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 48},
                  {"buffer": 0, "byteOffset": 48, "byteLength": 48},
                  {"buffer": 0, "byteOffset": 96, "byteLength": 32},
                  {"buffer": 0, "byteOffset": 128, "byteLength": 12}],
  "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
                 "min": [-1, -1, 0], "max": [1, 1, 0]},
                {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC3"},
                {"bufferView": 2, "componentType": 5126, "count": 4, "type": "VEC2"},
                {"bufferView": 3, "componentType": 5123, "count": 6, "type": "SCALAR"}]
})";
  std::ofstream(gltf) << json;
}

// A glTF file around the same quad (mesh 0, its one primitive using material 0), with the
// JSON pieces given as written: `materials` and `images` are JSON arrays (textures[i] takes
// images[i]), `nodes` the node array, `sceneNodes` the scene's root list, `extra` further
// top-level members ("\"extensionsRequired\": [...]," and the like, ending in a comma).
inline void writeGltfFile(const std::filesystem::path& gltf, const std::string& materials,
                          const std::string& images = "[]",
                          const std::string& nodes = R"([{"mesh": 0}])",
                          const std::string& sceneNodes = "[0]", const std::string& extra = "") {
  // The buffer of writeGltfQuad, without its JSON.
  const float factor[4] = {1, 1, 1, 1};
  writeGltfQuad(gltf, "", factor);
  std::filesystem::path binPath = gltf;
  binPath.replace_extension(".bin");
  std::string textures = "[";
  int count = 0;
  for (std::size_t i = images.find("{"); i != std::string::npos; i = images.find("{", i + 1)) {
    textures += std::string(count > 0 ? ", " : "") + "{\"source\": " + std::to_string(count) + "}";
    ++count;
  }
  textures += "]";
  std::string json = "{\n  \"asset\": {\"version\": \"2.0\"},\n  " + extra +
                     "\n  \"scene\": 0, \"scenes\": [{\"nodes\": " + sceneNodes +
                     "}],\n  \"nodes\": " + nodes + ",\n";
  json +=
      R"(  "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2},
                              "indices": 3, "material": 0}]}],
)";
  json += "  \"materials\": " + materials + ",\n";
  if (count > 0) json += "  \"textures\": " + textures + ", \"images\": " + images + ",\n";
  json += R"(  "buffers": [{"byteLength": 140, "uri": ")" + binPath.filename().string() + R"("}],
  "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 48},
                  {"buffer": 0, "byteOffset": 48, "byteLength": 48},
                  {"buffer": 0, "byteOffset": 96, "byteLength": 32},
                  {"buffer": 0, "byteOffset": 128, "byteLength": 12}],
  "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
                 "min": [-1, -1, 0], "max": [1, 1, 0]},
                {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC3"},
                {"bufferView": 2, "componentType": 5126, "count": 4, "type": "VEC2"},
                {"bufferView": 3, "componentType": 5123, "count": 6, "type": "SCALAR"}]
})";
  std::ofstream(gltf) << json;
}

}  // namespace flypath::testing
