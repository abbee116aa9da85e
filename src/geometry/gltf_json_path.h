#pragma once

// Where a value sits in a glTF file's JSON: a path of member names and array indices
// ("accessors[3].sparse.values"), its text for messages, and its line and column in the file.
// nlohmann::json keeps no positions, so the path is found again in the text, only when a
// message needs it (geometry/gltf_structure.h reports problems by path).

#include <cstddef>
#include <filesystem>
#include <string>
#include <variant>
#include <vector>

#include "core/source_loc.h"

namespace flypath::geometry {

class JsonPath {
 public:
  JsonPath() = default;
  // This path extended by a member name or an array index.
  JsonPath operator/(const std::string& member) const;
  JsonPath operator/(std::size_t index) const;

  // "accessors[3].sparse.values"; "the top level" for the empty path.
  std::string text() const;
  // The byte offset (0-based) where the value this path names starts in `json`, the JSON text
  // it was parsed from (the last of repeated member names, as nlohmann keeps the last); npos
  // when the text has no such value. Linear in the text: for messages, not for lookups.
  std::size_t offsetIn(const std::string& json) const;

 private:
  std::vector<std::variant<std::string, std::size_t>> steps_;
};

// The 1-based line and column of byte `offset` (0-based) of `text`.
SourceLoc textLocation(const std::filesystem::path& file, const std::string& text,
                       std::size_t offset);

// Where objects and arrays in `json` (valid JSON text) first nest more than `limit` deep: the
// byte offset of the bracket that opens level limit + 1, or npos when they never do.
std::size_t jsonNestingBeyond(const std::string& json, int limit);

}  // namespace flypath::geometry
