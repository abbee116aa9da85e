#pragma once

// Mesh files in: OBJ, PLY and glTF (.gltf, .glb) through Assimp, as one TriangleMesh per
// file. Paths in scenes are relative to the scene file.

#include <filesystem>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "core/source_loc.h"
#include "geometry/gltf_facts.h"
#include "geometry/referenced_file.h"
#include "geometry/triangle_mesh.h"

namespace flypath::geometry {

// The file extensions importMesh accepts (lower case, with the dot); glTF only where the
// installed Assimp reads it.
std::vector<std::string> importableExtensions();

// `meshPath` as written in `sceneFile`: an absolute path as it is, a relative one taken
// relative to the scene file's folder.
std::filesystem::path resolveMeshPath(const std::filesystem::path& sceneFile,
                                      const std::filesystem::path& meshPath);

struct ImportedMesh {
  TriangleMesh mesh;  // named after the file's stem
  MeshRepair repair;  // what removeDegenerateTriangles had to drop or fix
};

// Loads every mesh of the file, node transforms applied, as one mesh: polygons triangulated,
// smooth normals generated where the file has none, points and lines dropped, then
// removeDegenerateTriangles (so NaN or degenerate triangles in the file never reach the
// renderer) and identical vertices joined. Throws flypath::Error at `where` (or at the file
// when `where` is empty) when the file does not exist, is not a regular file, has an
// extension not in importableExtensions(), cannot be parsed, or holds no valid triangle;
// flypath::IoError when it exists but cannot be read.
ImportedMesh importMesh(const std::filesystem::path& file, const SourceLoc& where = {});

// A material as a mesh file gives it: glTF 2.0's metallic-roughness (baseColorFactor and
// baseColorTexture, metallicFactor, roughnessFactor and metallicRoughnessTexture,
// emissiveFactor and emissiveTexture x KHR_materials_emissive_strength, normalTexture,
// alphaMode, alphaCutoff, doubleSided, KHR_texture_transform) or OBJ/MTL's Kd and map_Kd
// (roughness 1, not metallic: MTL's Phong exponents have no faithful GGX reading; two-sided).
struct ImportedMaterial {
  std::string name;
  glm::dvec3 color{0.8};     // linear base colour, each component in [0, 1]
  std::string colorTexture;  // the texture multiplying `color` (and `alpha`): a path, or empty
  double roughness = 1.0;
  double metallic = 0.0;
  // glTF's metallicRoughnessTexture (linear; green multiplies roughness, blue metallic).
  std::string metallicRoughnessTexture;
  glm::dvec3 emission{0.0};     // linear radiance
  std::string emissionTexture;  // sRGB, multiplying `emission`; or empty
  std::string normalTexture;    // tangent-space normal map (glTF's convention); or empty
  double normalScale = 1.0;     // scales the map's x and y
  double alpha = 1.0;           // baseColorFactor's alpha
  AlphaMode alphaMode = AlphaMode::Opaque;
  double alphaCutoff = 0.5;  // Mask: alpha below it is cut out
  bool doubleSided = true;   // false: the back of each face is not there (glTF's culling)
  TextureTransform colorTransform, metallicRoughnessTransform, normalTransform, emissionTransform;
};

// The triangles of a file that share one material.
struct MeshPart {
  TriangleMesh mesh;
  int material = -1;  // index into ImportedModel::materials; -1: the file names none
  std::string node;   // importGltfScene: the name of the node it belongs to
};

struct ImportedModel {
  std::vector<MeshPart> parts;  // in the file's material order, empty parts left out
  std::vector<ImportedMaterial> materials;
  MeshRepair repair;
};

// Like importMesh, but one mesh per material, with the file's materials. Texture paths are
// resolved against the file's folder; a texture embedded in the file (glTF's .glb) is
// written once to a file under the system's temporary folder named by its content. With
// `yUpToZUp` every position and normal is turned from glTF's y-up axes to z-up as Blender's
// importer does, (x, y, z) -> (x, -z, y). Throws as importMesh does, and Error at `where`
// for a texture file that does not exist.
ImportedModel importModel(const std::filesystem::path& file, const SourceLoc& where = {},
                          bool yUpToZUp = false);

// The files reading `file` (a mesh file) reads besides it, that exist: an OBJ's MTL files
// and their map_Kd textures, a glTF's external buffers and images (geometry/obj_reader.h,
// gltf_facts.h); none for PLY. Reads little: no geometry is parsed.
std::vector<ReferencedFile> meshFileReferences(const std::filesystem::path& file);

// A glTF file as a scene: like importModel, but one part per (node, material) of every node
// that holds a mesh, in the order of a depth-first walk of the node tree, each node's mesh
// placed by its world transform (the product of the local transforms, matrix or
// translation x rotation x scale, from the root down: glTF 2.0 section 3.5.3), then turned by
// `yUpToZUp`. A mesh that several nodes use appears once per node. Throws as importModel does,
// and Error at `where` for a file that is not glTF.
ImportedModel importGltfScene(const std::filesystem::path& file, const SourceLoc& where = {},
                              bool yUpToZUp = false);

}  // namespace flypath::geometry
