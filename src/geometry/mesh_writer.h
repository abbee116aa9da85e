#pragma once

// Mesh files out: Wavefront OBJ (one object per mesh) and PLY (binary little-endian or
// ASCII; all meshes as one). Numbers are written in the shortest form that reads back to the
// same double (std::to_chars), so a file read back gives the values written, exactly. Files
// appear whole or not at all (core/atomic_file.h).

#include <filesystem>
#include <span>

#include "core/source_loc.h"
#include "geometry/triangle_mesh.h"

namespace flypath::geometry {

enum class MeshFileFormat {
  kObj,        // o / v / vt / vn / f, 1-based indices; vt and vn where the mesh has them
  kPlyBinary,  // binary_little_endian 1.0; double x y z [nx ny nz] [u v]; uint indices
  kPlyAscii,   // the same properties as text
};

// The format for a file name: .obj -> kObj, .ply -> kPlyBinary (case-insensitive). Throws
// flypath::Error at `where` for any other extension.
MeshFileFormat meshFileFormatFor(const std::filesystem::path& file, const SourceLoc& where = {});

// Writes `meshes` to `file`. OBJ: one `o` per mesh (its name, blanks replaced by '_', or
// "object<k>" when empty). PLY has no objects: the meshes are concatenated (an attribute
// that only some meshes have is completed as in appendMesh). Throws flypath::Error for a
// mesh whose arrays or indices are inconsistent, flypath::IoError when the file cannot be
// written (missing folder, no permission, full disk).
void writeMeshes(const std::filesystem::path& file, std::span<const TriangleMesh> meshes,
                 MeshFileFormat format);

}  // namespace flypath::geometry
