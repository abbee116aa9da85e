#pragma once

// The object types of a scene file, each written once: one table entry holds the type's name,
// the keys it takes besides the common ones, and the function that reads them (pbrt's
// Shape::Create dispatch; Mitsuba's checked property bag). The loader's choices, its key
// checks and its messages all come from this table; README.md ("Scene files") lists the same
// types, and a test holds the two together.

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "parse/yaml_document.h"
#include "scene/scene_description.h"

namespace flypath::parse {

// Keys every object takes, before those of its type.
inline constexpr std::string_view kCommonObjectKeys[] = {"type", "name", "material", "transform"};

// One object type. `parse` reads the type's own keys from `reader` (already checked against
// kCommonObjectKeys + `keys`) into `object`, recording every problem in the document, and
// returns false if there was any.
struct ObjectType {
  std::string_view name;
  KeyList keys;
  bool (*parse)(YamlDocument& doc, const MapReader& reader, const std::string& what,
                scene::ObjectDescription& object);
};

// Every object type, in the order messages list them.
std::span<const ObjectType> objectTypes();

// The entry of type `name`, or null.
const ObjectType* findObjectType(std::string_view name);

// One entry of `objects:` (named `what`, e.g. "objects[2]"): its type from the table, the
// common keys (name, material among `materials`, transform), then the type's own keys.
std::optional<scene::ObjectDescription> parseObject(YamlDocument& doc, const YAML::Node& node,
                                                    const std::string& what,
                                                    const std::vector<scene::Material>& materials);

// "nurbs_patch, nurbs_model, ..., plane": the type names for messages.
std::string objectTypeList();

}  // namespace flypath::parse
