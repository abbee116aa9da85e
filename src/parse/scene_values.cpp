#include "parse/scene_values.h"

#include <limits>

#include <glm/geometric.hpp>

#include "spline/number_text.h"

namespace flypath::parse {

using spline::numberText;

std::optional<double> readNumberIn(YamlDocument& doc, const YAML::Node& node,
                                   const std::string& what, double lo, double hi, bool openLow,
                                   const std::string& allowed) {
  const std::optional<double> value = readNumber(doc, node, what);
  if (!value) return std::nullopt;
  if ((openLow ? !(*value > lo) : *value < lo) || *value > hi) {
    doc.error(node, what + " " + numberText(*value) + " is out of range; " + allowed);
    return std::nullopt;
  }
  return value;
}

std::optional<int> readIntegerIn(YamlDocument& doc, const YAML::Node& node, const std::string& what,
                                 int lo, int hi) {
  const std::optional<int> value = readInteger(doc, node, what);
  if (!value) return std::nullopt;
  if (*value < lo || *value > hi) {
    doc.error(node, what + " " + std::to_string(*value) + " is out of range; it must be from " +
                        std::to_string(lo) + " to " + std::to_string(hi));
    return std::nullopt;
  }
  return value;
}

// A linear RGB triple with no negative component.
std::optional<glm::dvec3> readColor(YamlDocument& doc, const YAML::Node& node,
                                    const std::string& what) {
  const std::optional<glm::dvec3> color = readVec3(doc, node, what);
  if (color && (color->x < 0 || color->y < 0 || color->z < 0)) {
    doc.error(node, what + " has a negative component; colours are linear RGB values >= 0");
    return std::nullopt;
  }
  return color;
}

std::optional<glm::dvec3> readDirection(YamlDocument& doc, const YAML::Node& node,
                                        const std::string& what) {
  const std::optional<glm::dvec3> v = readVec3(doc, node, what);
  if (!v) return std::nullopt;
  if (!(glm::length(*v) > 0.0)) {
    doc.error(node, what + " is the zero vector; it must give a direction");
    return std::nullopt;
  }
  return glm::normalize(*v);
}

std::optional<double> requirePositive(YamlDocument& doc, const MapReader& reader,
                                      std::string_view key) {
  const std::optional<YAML::Node> node = reader.require(key);
  if (!node) return std::nullopt;
  return readNumberIn(doc, *node, reader.keyName(key), 0, std::numeric_limits<double>::max(), true,
                      "it must be greater than 0");
}

}  // namespace flypath::parse
