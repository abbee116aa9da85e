#pragma once

// Value readers shared by the scene file's sections: numbers in a range, colours, directions.
// Each records a located error in the document and returns nothing when the value is not
// allowed (the style of yaml_document.h's readers).

#include <optional>
#include <string>
#include <string_view>

#include <glm/vec3.hpp>

#include "parse/yaml_document.h"

namespace flypath::parse {

// Stores the value that was read, if any; false when the reader recorded a problem instead.
template <class T, class U>
bool assignIfRead(T& into, const std::optional<U>& value) {
  if (value) into = *value;
  return value.has_value();
}

// A number within [lo, hi] (or > lo when `openLow`), else an error naming the range with
// `allowed`.
std::optional<double> readNumberIn(YamlDocument& doc, const YAML::Node& node,
                                   const std::string& what, double lo, double hi, bool openLow,
                                   const std::string& allowed);

// A whole number from lo to hi.
std::optional<int> readIntegerIn(YamlDocument& doc, const YAML::Node& node, const std::string& what,
                                 int lo, int hi);

// A linear RGB triple with no negative component.
std::optional<glm::dvec3> readColor(YamlDocument& doc, const YAML::Node& node,
                                    const std::string& what);

// A non-zero vector, normalized.
std::optional<glm::dvec3> readDirection(YamlDocument& doc, const YAML::Node& node,
                                        const std::string& what);

// A positive number under `key` of `reader`, required.
std::optional<double> requirePositive(YamlDocument& doc, const MapReader& reader,
                                      std::string_view key);

}  // namespace flypath::parse
