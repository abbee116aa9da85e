#pragma once

// What flypath reads from a glTF 2.0 file's JSON itself, beside Assimp (which reads the
// geometry, the node tree and the textures' images): the checks that come before Assimp sees
// the file (JSON syntax, glTF version, extensions the file requires), located in the file,
// and the material values Assimp 5.2 hands over only in a converted form or not at all
// (KHR_texture_transform as written, KHR_materials_emissive_strength, alphaMode and
// alphaCutoff, doubleSided, the normal texture's scale).

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "core/source_loc.h"
#include "geometry/referenced_file.h"

namespace flypath::geometry {

// KHR_texture_transform of one texture reference, in glTF's own texture coordinates (origin
// at the image's top-left, v down): uv' = translate(offset) rotate(rotation) scale(scale) uv,
// the rotation in radians, counter-clockwise in the image as the extension defines it.
struct TextureTransform {
  glm::dvec2 offset{0.0};
  double rotation = 0.0;
  glm::dvec2 scale{1.0};
  bool identity() const {
    return offset == glm::dvec2(0.0) && rotation == 0.0 && scale == glm::dvec2(1.0);
  }
};

enum class AlphaMode { Opaque, Mask, Blend };

// One entry of the file's `materials`, as the JSON says it (the specification's defaults
// where it says nothing).
struct GltfMaterialFacts {
  std::string name;
  glm::dvec4 baseColorFactor{1.0};
  AlphaMode alphaMode = AlphaMode::Opaque;
  double alphaCutoff = 0.5;
  bool doubleSided = false;
  double emissiveStrength = 1.0;  // KHR_materials_emissive_strength
  double normalScale = 1.0;       // normalTexture.scale
  TextureTransform baseColor, metallicRoughness, normal, emissive;
};

struct GltfFacts {
  std::vector<GltfMaterialFacts> materials;
  // The file as Assimp is to read it: the same glTF with each material's name replaced by
  // gltfMaterialTag(its index) (Assimp 5.2 orders its materials by first use and drops unused
  // ones, and glTF names may be missing or repeated, so the tag is what matches Assimp's
  // material m to the file's entry), without what flypath does not render (animations, skins,
  // cameras, lights, morph targets: see assimpDocument in gltf_facts.cpp); a .glb as its
  // header, this JSON chunk and its BIN chunk.
  std::string taggedFile;
};

// The external buffers and images of a .gltf or .glb (their `uri`s, resolved against the
// file's folder, percent-decoded too; data URIs and the .glb's own chunk are in the file
// itself), each once, only those that exist (a missing one is the loader's error). Nothing
// when the file cannot be read or its JSON does not parse (readGltfFacts says why).
std::vector<ReferencedFile> gltfReferencedFiles(const std::filesystem::path& file);

// The name readGltfFacts gives material `index` in GltfFacts::taggedFile.
std::string gltfMaterialTag(std::size_t index);
// The index a tag names, or -1 when `name` is not a tag.
int gltfMaterialIndex(const std::string& name);

// The glTF extensions a file may require and still be read: they change materials only.
// Anything else in `extensionsRequired` (KHR_draco_mesh_compression, EXT_meshopt_compression,
// KHR_mesh_quantization, KHR_texture_basisu, ...) is an error.
const std::vector<std::string>& supportedRequiredGltfExtensions();

// True for .gltf and .glb (any case).
bool isGltfFile(const std::filesystem::path& file);

// Reads the JSON of `file` (a .gltf, or the JSON chunk of a .glb) and checks it before Assimp
// does. Throws flypath::Error for: JSON that does not parse (at its line and column in a
// .gltf, at its byte in a .glb's chunk), a malformed .glb header or BIN chunk, a top level that
// is not an object, an `asset.version` that is not 2.x, an extension in `extensionsRequired`
// that is not supported (at that name in the file), and every structural problem
// checkGltfStructure finds (geometry/gltf_structure.h: indices, byte ranges, types, node
// trees). Errors without a place in the file are located at `where`.
GltfFacts readGltfFacts(const std::filesystem::path& file, const SourceLoc& where);

}  // namespace flypath::geometry
