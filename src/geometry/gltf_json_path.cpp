#include "geometry/gltf_json_path.h"

#include <algorithm>

namespace flypath::geometry {

namespace {

bool isSpace(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

std::size_t skipSpace(const std::string& text, std::size_t at) {
  while (at < text.size() && isSpace(text[at])) ++at;
  return at;
}

// The offset just past the string that starts (with its quote) at `at`.
std::size_t skipString(const std::string& text, std::size_t at) {
  for (++at; at < text.size(); ++at) {
    if (text[at] == '\\') {
      ++at;
    } else if (text[at] == '"') {
      return at + 1;
    }
  }
  return std::string::npos;
}

// The offset just past the value that starts at `at` (no leading space). Iterative: the
// nesting may be deep.
std::size_t skipValue(const std::string& text, std::size_t at) {
  if (at >= text.size()) return std::string::npos;
  if (text[at] == '"') return skipString(text, at);
  if (text[at] != '{' && text[at] != '[') {
    while (at < text.size() && !isSpace(text[at]) && text[at] != ',' && text[at] != ']' &&
           text[at] != '}')
      ++at;
    return at;
  }
  std::size_t depth = 0;
  while (at < text.size()) {
    const char c = text[at];
    if (c == '"') {
      at = skipString(text, at);
      if (at == std::string::npos) return at;
      continue;
    }
    if (c == '{' || c == '[') ++depth;
    if (c == '}' || c == ']') {
      if (--depth == 0) return at + 1;
    }
    ++at;
  }
  return std::string::npos;
}

// The member `name` of the object starting at `at`: the offset of its value (the last one of
// that name), or npos.
std::size_t memberValue(const std::string& text, std::size_t at, const std::string& name) {
  if (at >= text.size() || text[at] != '{') return std::string::npos;
  std::size_t found = std::string::npos;
  at = skipSpace(text, at + 1);
  while (at < text.size() && text[at] == '"') {
    const std::size_t keyEnd = skipString(text, at);
    if (keyEnd == std::string::npos) return found;
    const bool match = text.compare(at + 1, keyEnd - at - 2, name) == 0;
    at = skipSpace(text, keyEnd);
    if (at >= text.size() || text[at] != ':') return found;
    at = skipSpace(text, at + 1);
    if (match) found = at;
    at = skipValue(text, at);
    if (at == std::string::npos) return found;
    at = skipSpace(text, at);
    if (at < text.size() && text[at] == ',') at = skipSpace(text, at + 1);
  }
  return found;
}

// Element `index` of the array starting at `at`: the offset of its value, or npos.
std::size_t elementValue(const std::string& text, std::size_t at, std::size_t index) {
  if (at >= text.size() || text[at] != '[') return std::string::npos;
  at = skipSpace(text, at + 1);
  for (std::size_t k = 0; at < text.size() && text[at] != ']'; ++k) {
    if (k == index) return at;
    at = skipValue(text, at);
    if (at == std::string::npos) return at;
    at = skipSpace(text, at);
    if (at < text.size() && text[at] == ',') at = skipSpace(text, at + 1);
  }
  return std::string::npos;
}

}  // namespace

JsonPath JsonPath::operator/(const std::string& member) const {
  JsonPath path = *this;
  path.steps_.emplace_back(member);
  return path;
}

JsonPath JsonPath::operator/(std::size_t index) const {
  JsonPath path = *this;
  path.steps_.emplace_back(index);
  return path;
}

std::string JsonPath::text() const {
  if (steps_.empty()) return "the top level";
  std::string out;
  for (const auto& step : steps_) {
    if (const std::string* member = std::get_if<std::string>(&step)) {
      out += (out.empty() ? "" : ".") + *member;
    } else {
      out += "[" + std::to_string(std::get<std::size_t>(step)) + "]";
    }
  }
  return out;
}

std::size_t JsonPath::offsetIn(const std::string& json) const {
  std::size_t at = skipSpace(json, 0);
  for (const auto& step : steps_) {
    if (at == std::string::npos) return at;
    if (const std::string* member = std::get_if<std::string>(&step)) {
      at = memberValue(json, at, *member);
    } else {
      at = elementValue(json, at, std::get<std::size_t>(step));
    }
  }
  return at < json.size() ? at : std::string::npos;
}

SourceLoc textLocation(const std::filesystem::path& file, const std::string& text,
                       std::size_t offset) {
  offset = std::min(offset, text.size());
  int line = 1, column = 1;
  for (std::size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return SourceLoc{file.string(), line, column};
}

std::size_t jsonNestingBeyond(const std::string& json, int limit) {
  int depth = 0;
  for (std::size_t at = 0; at < json.size(); ++at) {
    const char c = json[at];
    if (c == '"') {
      at = skipString(json, at);
      if (at == std::string::npos) return at;
      --at;
    } else if (c == '{' || c == '[') {
      if (++depth > limit) return at;
    } else if (c == '}' || c == ']') {
      --depth;
    }
  }
  return std::string::npos;
}

}  // namespace flypath::geometry
