#pragma once

// What flypath's own OBJ and PLY readers (geometry/obj_reader.h, geometry/ply_reader.h)
// share: the file read whole, text split into chunks of whole lines for parallel parsing,
// numbers read with std::from_chars, and errors located in the mesh file.

#include <charconv>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "core/source_loc.h"
#include "geometry/mesh_import.h"

namespace flypath::geometry::mesh_text {

// The whole file, or throws IoError at `loc` when it cannot be read.
std::string readWholeFile(const std::filesystem::path& file, const SourceLoc& loc);

// [begin, end) byte offsets of up to `count` pieces of `text`, each ending just after a
// newline (the last at the end of the text), so that no line is split.
std::vector<std::pair<std::size_t, std::size_t>> lineChunks(std::string_view text,
                                                            std::size_t count);

// How many pieces to parse in parallel: four per thread of the calling arena, none below
// 256 KB.
std::size_t chunkCountFor(std::size_t bytes);

// Runs body(i) for i in [0, count) on the threads of the calling TBB arena and waits; the
// first exception (by index) is rethrown.
void parallelFor(std::size_t count, const std::function<void(std::size_t)>& body);

// A number as the C locale writes it: an optional sign (+ or -), digits with an optional
// point and exponent, or inf/nan. A value beyond double precision becomes +-inf (or 0 when
// too small), as strtod gives it. Advances `p`; false if no number starts at `p`.
inline bool readDouble(const char*& p, const char* end, double& value) {
  const char* start = p;
  if (start < end && *start == '+') ++start;
  auto [next, error] = std::from_chars(start, end, value);
  if (next == start) return false;
  if (error == std::errc::result_out_of_range) {
    // from_chars leaves the value alone: tell overflow from underflow by the exponent sign.
    const std::string_view text(start, std::size_t(next - start));
    const std::size_t e = text.find_first_of("eE");
    const bool tiny = e != std::string_view::npos && e + 1 < text.size() && text[e + 1] == '-';
    const bool negative = text[0] == '-';
    value = tiny ? (negative ? -0.0 : 0.0)
                 : (negative ? -std::numeric_limits<double>::infinity()
                             : std::numeric_limits<double>::infinity());
  }
  p = next;
  // Microsoft's C library writes 1.#INF, 1.#IND and 1.#QNAN: read them as what they mean.
  if (p < end && *p == '#') {
    const std::string_view rest(p, std::size_t(end - p));
    const bool negative = value < 0;
    for (std::string_view word : {"#INF", "#IND", "#QNAN", "#SNAN"})
      if (rest.substr(0, word.size()) == word) {
        p += word.size();
        while (p < end && *p >= '0' && *p <= '9') ++p;  // 1.#INF00
        value = word == "#INF" ? std::numeric_limits<double>::infinity()
                               : std::numeric_limits<double>::quiet_NaN();
        if (negative) value = -value;
        break;
      }
  }
  return true;
}

// A whole number with an optional sign. Advances `p`; false if none starts at `p` or it does
// not fit in 64 bits.
inline bool readInteger(const char*& p, const char* end, long long& value) {
  const char* start = p;
  if (start < end && *start == '+') ++start;
  auto [next, error] = std::from_chars(start, end, value);
  if (next == start || error != std::errc()) return false;
  p = next;
  return true;
}

inline bool isBlank(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

// The error of a mesh file the readers cannot load, at `loc` (the scene's entry, or the
// file): "cannot load the mesh file 'F': line L, column C: what is wrong; what is allowed".
// Line and column are 1-based; a column of 0 is left out.
[[noreturn]] void throwAt(const SourceLoc& loc, const std::filesystem::path& file, std::size_t line,
                          std::size_t column, const std::string& message);

// One part's triangles become a mesh the renderer can take: normals computed where the file
// has none, then removeDegenerateTriangles. Throws the importers' errors when the file has
// no triangle at all or no valid one (the same texts as the Assimp path of mesh_import).
void finishModel(ImportedModel& model, const std::filesystem::path& file, const SourceLoc& loc,
                 std::size_t trianglesRead);

}  // namespace flypath::geometry::mesh_text
