#pragma once

// Mesh files in: OBJ, PLY and glTF (.gltf, .glb) through Assimp, as one TriangleMesh per
// file. Paths in scenes are relative to the scene file.

#include <filesystem>
#include <string>
#include <vector>

#include "core/source_loc.h"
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

}  // namespace flypath::geometry
