#pragma once

// The structure of a glTF 2.0 document, checked against the specification before Assimp reads
// it: Assimp 5.2's glTF2 importer trusts much of what it reads (a sparse accessor's views and
// indices, accessors' byte ranges, texture transforms' arrays, mesh names' types, primitive
// counts) and crashes on files that break the rules, so flypath refuses those first, each
// problem located in the file, with what the specification allows.
//
// Checked (glTF 2.0 sections in the messages): the top-level lists are arrays of objects;
// every property flypath or Assimp reads has its JSON type, required properties are there,
// enumerations (componentType, type, mode, filters, alphaMode) hold allowed values; every index
// names an entry that exists (scene, scenes' nodes, children, meshes, attributes, indices,
// materials, accessors' and images' bufferViews, sparse indices and values, buffers, textures'
// sources and samplers, materials' textures); byte ranges: a bufferView within its buffer,
// an accessor's last element within its bufferView, sparse indices and values within theirs,
// a buffer's data (the .glb's BIN chunk, a data: URI, a file beside it) at least byteLength
// long; sparse indices below the accessor's count and increasing; attributes of the kinds the
// specification names, of its types and component types, all of one count; primitives with
// enough vertices for their mode; nodes forming trees (no cycles, one parent at most, scenes
// listing roots); images with a uri or a bufferView and mimeType; JSON nested at most
// kGltfJsonDepthLimit deep.

#include <cstddef>
#include <filesystem>
#include <string>

#include <nlohmann/json_fwd.hpp>

namespace flypath::geometry {

constexpr int kGltfJsonDepthLimit = 64;
// Elements an accessor without a bufferView may hold (it is zeros but for its sparse values,
// made in memory by Assimp).
constexpr std::size_t kGltfMaxElementsWithoutBufferView = std::size_t(1) << 20;

struct GltfSource {
  std::filesystem::path file;         // the .gltf or .glb, for locations and external buffers
  const std::string* json = nullptr;  // its JSON text (a .glb's JSON chunk)
  bool binary = false;                // a .glb: problems are located at the file
  const std::string* bin = nullptr;   // the .glb's BIN chunk, null when it has none
};

// Checks `document` (parsed from source.json) and throws flypath::Error with every problem
// found (up to a screenful), each at its place in a .gltf (file:line:col) or at the .glb.
void checkGltfStructure(const nlohmann::json& document, const GltfSource& source);

}  // namespace flypath::geometry
