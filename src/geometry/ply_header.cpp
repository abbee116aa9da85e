#include "geometry/ply_header.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <sstream>
#include <string_view>
#include <vector>

namespace flypath::geometry {

namespace {

constexpr std::array<std::string_view, 16> kTypes = {
    "char", "uchar", "short", "ushort", "int",   "uint",   "float",   "double",
    "int8", "uint8", "int16", "uint16", "int32", "uint32", "float32", "float64"};

// The header is a few hundred bytes; a "header" beyond this is not one.
constexpr size_t kMaxHeaderLines = 10000;

bool isType(const std::string& word) {
  return std::find(kTypes.begin(), kTypes.end(), word) != kTypes.end();
}

bool isCount(const std::string& word) {
  unsigned long long value = 0;
  const auto [end, code] = std::from_chars(word.data(), word.data() + word.size(), value);
  return !word.empty() && code == std::errc() && end == word.data() + word.size();
}

std::vector<std::string> words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> result;
  for (std::string word; in >> word;) result.push_back(word);
  return result;
}

std::string shown(const std::string& line) {
  return "'" + (line.size() > 60 ? line.substr(0, 60) + "..." : line) + "'";
}

}  // namespace

std::optional<std::string> plyHeaderProblem(std::istream& in) {
  std::string line;
  bool inElement = false;
  for (size_t number = 1; number <= kMaxHeaderLines && std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string at = "line " + std::to_string(number) + ": ";
    if (line.find('\0') != std::string::npos)
      return at + "the PLY header holds a NUL byte; it must be text up to end_header";
    const std::vector<std::string> w = words(line);
    if (number == 1) {
      if (line != "ply") return at + "a PLY file starts with the line 'ply'";
      continue;
    }
    if (number == 2) {
      if (w.size() != 3 || w[0] != "format" ||
          (w[1] != "ascii" && w[1] != "binary_little_endian" && w[1] != "binary_big_endian") ||
          w[2] != "1.0")
        return at + shown(line) +
               " is not 'format ascii|binary_little_endian|binary_big_endian 1.0'";
      continue;
    }
    if (w.empty()) return at + "an empty line in the PLY header";
    if (w[0] == "comment" || w[0] == "obj_info") continue;
    if (w[0] == "end_header") {
      if (w.size() != 1) return at + shown(line) + ": end_header stands alone on its line";
      return std::nullopt;
    }
    if (w[0] == "element") {
      if (w.size() != 3 || !isCount(w[2]))
        return at + shown(line) + " is not 'element NAME COUNT' (COUNT a whole number)";
      inElement = true;
      continue;
    }
    if (w[0] == "property") {
      if (!inElement) return at + "a property before any element";
      const bool scalar = w.size() == 3 && isType(w[1]);
      const bool list = w.size() == 5 && w[1] == "list" && isType(w[2]) && isType(w[3]);
      if (!scalar && !list)
        return at + shown(line) +
               " is not 'property TYPE NAME' or 'property list COUNT_TYPE TYPE NAME'";
      continue;
    }
    return at + shown(line) +
           " is not a PLY header line (comment, obj_info, element, property or end_header)";
  }
  return "the PLY header has no end_header line";
}

}  // namespace flypath::geometry
