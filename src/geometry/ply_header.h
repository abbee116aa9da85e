#pragma once

// A PLY file's header checked before Assimp sees it. Assimp 5.2 (Debian 12) loops forever on
// some malformed headers (a property line with extra words and no end_header: found by
// fuzz_mesh_ply, tests/fuzz/regressions/mesh_ply/), so importMesh refuses a header that is
// not well formed with a located error instead of handing it over.

#include <istream>
#include <optional>
#include <string>

namespace flypath::geometry {

// What is wrong with the PLY header at the start of `in`, or nothing. The grammar (Paul
// Bourke's PLY specification): "ply"; "format ascii|binary_little_endian|binary_big_endian
// 1.0"; then "comment ...", "obj_info ...", "element NAME COUNT" (COUNT a whole number) and
// its "property TYPE NAME" or "property list COUNT_TYPE TYPE NAME" lines, TYPE one of char,
// uchar, short, ushort, int, uint, float, double or int8 ... float64; ended by
// "end_header". Lines may end in \r\n. The message starts with "line N: ".
std::optional<std::string> plyHeaderProblem(std::istream& in);

}  // namespace flypath::geometry
