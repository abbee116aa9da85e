#pragma once

// Reading YAML input files with every value's source location, so that each problem is
// reported as file:line:col. The only place besides the loaders that knows yaml-cpp.

#include <functional>
#include <initializer_list>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>
#include <yaml-cpp/yaml.h>

#include "core/error.h"

namespace flypath::parse {

// A list of allowed keys or choices; a braced list {"a", "b"} converts to it.
using KeyList = std::span<const std::string_view>;

// A parsed YAML file and the diagnostics gathered while reading it. Readers record problems
// and carry on, so one run reports every problem of a file; throwIfErrors() ends the load.
class YamlDocument {
 public:
  // Reads and parses `path`; throws Error for an unreadable file or a YAML syntax error.
  static YamlDocument load(const std::string& path);
  // Parses `text` as if it were the file `name` (for tests and stdin).
  static YamlDocument fromString(const std::string& text, const std::string& name);

  const YAML::Node& root() const { return root_; }
  const std::string& fileName() const { return fileName_; }

  // The 1-based location of `node` (yaml-cpp's marks are 0-based). An empty value (`fps:`)
  // has no text of its own, and yaml-cpp marks it where the next token starts, often on the
  // next line: such a value, once a MapReader has seen it, is located at its key.
  SourceLoc locate(const YAML::Node& node) const;
  // Records that the empty `value` belongs to the key at `keyLoc` (MapReader does this).
  void noteEmptyValue(const YAML::Node& value, SourceLoc keyLoc);

  void error(const YAML::Node& at, std::string message);
  void error(SourceLoc at, std::string message);
  bool hasErrors() const { return !diagnostics_.empty(); }
  // Throws Error with every diagnostic so far, in file order, if there is any.
  void throwIfErrors() const;

 private:
  YamlDocument(YAML::Node root, std::string fileName);

  YAML::Node root_;
  std::string fileName_;
  std::vector<Diagnostic> diagnostics_;
  std::vector<std::pair<YAML::Node, SourceLoc>> emptyValues_;
};

// A YAML mapping whose keys are checked against the keys it allows: an unknown key is an
// error with a suggestion ("unknown key 'fsp' in the path; did you mean 'fps'?"), a
// duplicate key is an error, and missing required keys are reported at the mapping.
class MapReader {
 public:
  // `what` names the mapping in messages ("the path", "curve", "camera.look").
  // `nestedKeys` ("camera.up", ...) are keys of the mapping's sections: an unknown key that
  // is one of them is pointed to its section ("did you mean 'camera.up'?").
  MapReader(YamlDocument& doc, const YAML::Node& node, std::string what, KeyList allowedKeys,
            KeyList nestedKeys = {});
  MapReader(YamlDocument& doc, const YAML::Node& node, std::string what,
            std::initializer_list<std::string_view> allowedKeys)
      : MapReader(doc, node, std::move(what), KeyList(allowedKeys.begin(), allowedKeys.size())) {}

  bool valid() const { return valid_; }
  bool has(std::string_view key) const;
  // The value of `key`, or an undefined node if it is absent.
  YAML::Node get(std::string_view key) const;
  // The value of `key`; absent, it is an error "missing key ..." at the mapping.
  std::optional<YAML::Node> require(std::string_view key) const;
  // "curve.order" for key "order" of "curve".
  std::string keyName(std::string_view key) const;
  const YAML::Node& node() const { return node_; }
  YamlDocument& document() const { return doc_; }

 private:
  YamlDocument& doc_;
  YAML::Node node_;
  std::string what_;
  bool valid_ = false;
};

// Value readers. Each returns nothing and records an error at the node when the value is not
// what `what` (the key's name, e.g. "curve.order") allows. Numbers must be plain (unquoted),
// finite YAML numbers.
std::optional<double> readNumber(YamlDocument& doc, const YAML::Node& node,
                                 const std::string& what);
std::optional<int> readInteger(YamlDocument& doc, const YAML::Node& node, const std::string& what);
std::optional<std::string> readString(YamlDocument& doc, const YAML::Node& node,
                                      const std::string& what);
std::optional<bool> readBool(YamlDocument& doc, const YAML::Node& node, const std::string& what);
// One of `allowed`, with a suggestion when it is close to one of them.
std::optional<std::string> readChoice(YamlDocument& doc, const YAML::Node& node,
                                      const std::string& what, KeyList allowed);
inline std::optional<std::string> readChoice(YamlDocument& doc, const YAML::Node& node,
                                             const std::string& what,
                                             std::initializer_list<std::string_view> allowed) {
  return readChoice(doc, node, what, KeyList(allowed.begin(), allowed.size()));
}
std::optional<glm::dvec3> readVec3(YamlDocument& doc, const YAML::Node& node,
                                   const std::string& what);
std::optional<std::vector<double>> readNumberList(YamlDocument& doc, const YAML::Node& node,
                                                  const std::string& what);
std::optional<std::vector<glm::dvec3>> readVec3List(YamlDocument& doc, const YAML::Node& node,
                                                    const std::string& what);

// The closest of `candidates` to `word` by edit distance, if it is close enough to be a
// likely typo.
std::optional<std::string> closestMatch(std::string_view word, KeyList candidates);
// "'a', 'b' or 'c'"
std::string listChoices(KeyList choices);

}  // namespace flypath::parse
