#pragma once

// Wavefront OBJ files read by flypath itself, in parallel: the cost of loading a big mesh is
// close to the cost of reading its bytes (Assimp 5.2 takes 10-20 times that on the same
// file; see README, "Mesh files").

#include <filesystem>
#include <vector>

#include "core/source_loc.h"
#include "geometry/mesh_import.h"
#include "geometry/referenced_file.h"

namespace flypath::geometry {

// Reads an OBJ file (Wavefront's "Object Files" appendix B1 of the Advanced Visualizer
// manual): `v x y z [w | r g b]`, `vt u [v [w]]`, `vn x y z`, polygonal `f` faces with
// corners `v`, `v/vt`, `v//vn` or `v/vt/vn` (1-based indices, negative ones counting back
// from the latest element), `usemtl` and `mtllib` (Kd, Ke and map_Kd of the MTL files; a
// missing MTL file is no error, as in other readers). Polygons are triangulated as fans from
// their first corner; faces of one or two corners (points and lines) and every other
// statement (`o`, `g`, `s`, `l`, `p`, free-form geometry) are ignored. Corners that share
// position, texture and normal indices share a vertex; normals are computed (area-weighted)
// where the file has none; then removeDegenerateTriangles.
//
// With `byMaterial` one part per material in the order of first use (faces before any
// `usemtl`, or naming a material no MTL file defines, in a part without material); else one
// part. `yUpToZUp` turns positions and normals (x, y, z) -> (x, -z, y). The file is split into
// chunks of whole lines parsed on all hardware threads; the result does not depend on how
// many. Throws flypath::Error at `loc` for a malformed statement ("cannot load the mesh file
// 'F': line L, column C: what is wrong; what is allowed"), an index out of range, a texture
// that does not exist, no face or no valid triangle; IoError when the file cannot be read.
ImportedModel readObjFile(const std::filesystem::path& file, const SourceLoc& loc, bool byMaterial,
                          bool yUpToZUp = false);

// The MTL files `file`'s mtllib statements name and the map_Kd textures in them, resolved as
// readObjFile resolves them (against the OBJ file's folder), each once, only those that exist
// (a missing one is readObjFile's error, or none). Reads the file without parsing its
// geometry; nothing when it cannot be read.
std::vector<ReferencedFile> objReferencedFiles(const std::filesystem::path& file);

}  // namespace flypath::geometry
