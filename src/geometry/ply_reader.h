#pragma once

// PLY files read by flypath itself: binary (little or big endian) and ASCII, as fast as
// their bytes can be read (Assimp 5.2 spends most of its time in post-processing that a PLY
// of indexed triangles does not need; see README, "Mesh files").

#include <filesystem>

#include "core/source_loc.h"
#include "geometry/mesh_import.h"

namespace flypath::geometry {

// Reads a PLY file (Paul Bourke's specification; the header is checked by plyHeaderProblem
// first): the `vertex` element's x, y, z, its normal (nx, ny, nz) and texture coordinates
// (s, t or u, v or texture_u, texture_v) if it has them, and the `face` element's list
// `vertex_indices` (or `vertex_index`), polygons triangulated as fans; other properties and
// elements are skipped. ASCII rows are one per line. Normals are computed (area-weighted)
// where the file has none; then removeDegenerateTriangles. One part, no material.
// `yUpToZUp` turns positions and normals (x, y, z) -> (x, -z, y). Throws flypath::Error at
// `loc` for a malformed header or body ("cannot load the mesh file 'F': line L, column C:
// ..." for text, "... byte B: ..." for binary), an index out of range, no face or no valid
// triangle; IoError when the file cannot be read.
ImportedModel readPlyFile(const std::filesystem::path& file, const SourceLoc& loc,
                          bool yUpToZUp = false);

}  // namespace flypath::geometry
