#include "parse/yaml_document.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

namespace flypath::parse {

namespace {

// The kind of YAML value a node holds, for "expected X, got Y" messages.
std::string describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null:
      return "nothing";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Map:
      return "a mapping";
    case YAML::NodeType::Scalar: {
      std::string text = node.Scalar();
      if (text.size() > 40) text = text.substr(0, 37) + "...";
      return "'" + text + "'";
    }
    default:
      return "nothing";
  }
}

// Optimal string alignment distance: insertions, deletions, substitutions and swaps of
// adjacent letters each count 1, so "fsp" is one step from "fps".
size_t editDistance(std::string_view a, std::string_view b) {
  std::vector<std::vector<size_t>> d(a.size() + 1, std::vector<size_t>(b.size() + 1));
  for (size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (size_t i = 1; i <= a.size(); ++i)
    for (size_t j = 1; j <= b.size(); ++j) {
      d[i][j] = std::min(
          {d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[a.size()][b.size()];
}

}  // namespace

YamlDocument::YamlDocument(YAML::Node root, std::string fileName)
    : root_(std::move(root)), fileName_(std::move(fileName)) {}

YamlDocument YamlDocument::fromString(const std::string& text, const std::string& name) {
  try {
    return YamlDocument(YAML::Load(text), name);
  } catch (const YAML::Exception& e) {
    // e.msg is the bare message; e.what() repeats the location in yaml-cpp's own format.
    SourceLoc loc{name, e.mark.is_null() ? 0 : e.mark.line + 1,
                  e.mark.is_null() ? 0 : e.mark.column + 1};
    throw Error(loc, "invalid YAML: " + e.msg);
  }
}

YamlDocument YamlDocument::load(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int code = errno;
    throw Error(SourceLoc{path, 0, 0}, std::string("cannot read the file: ") + std::strerror(code));
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw Error(SourceLoc{path, 0, 0}, "cannot read the file");
  return fromString(text.str(), path);
}

SourceLoc YamlDocument::locate(const YAML::Node& node) const {
  if (!node.IsDefined()) return SourceLoc{fileName_, 0, 0};
  if (node.IsNull())
    for (const auto& [value, keyLoc] : emptyValues_)
      if (value.is(node)) return keyLoc;
  const YAML::Mark mark = node.Mark();
  if (mark.is_null()) return SourceLoc{fileName_, 0, 0};
  return SourceLoc{fileName_, mark.line + 1, mark.column + 1};
}

void YamlDocument::noteEmptyValue(const YAML::Node& value, SourceLoc keyLoc) {
  emptyValues_.emplace_back(value, std::move(keyLoc));
}

void YamlDocument::error(const YAML::Node& at, std::string message) {
  error(locate(at), std::move(message));
}

void YamlDocument::error(SourceLoc at, std::string message) {
  diagnostics_.push_back(Diagnostic{std::move(at), std::move(message)});
}

void YamlDocument::throwIfErrors() const {
  if (diagnostics_.empty()) return;
  std::vector<Diagnostic> sorted = diagnostics_;
  std::stable_sort(sorted.begin(), sorted.end(), [](const Diagnostic& a, const Diagnostic& b) {
    return std::pair(a.loc.line, a.loc.column) < std::pair(b.loc.line, b.loc.column);
  });
  throw Error(std::move(sorted));
}

std::optional<std::string> closestMatch(std::string_view word, KeyList candidates) {
  std::optional<std::string> best;
  // Close enough to be a typo: one edit for short words, a third of the letters for long ones.
  size_t bestDistance = std::max<size_t>(1, word.size() / 3) + 1;
  for (std::string_view candidate : candidates) {
    const size_t distance = editDistance(word, candidate);
    if (distance < bestDistance) {
      bestDistance = distance;
      best = std::string(candidate);
    }
  }
  return best;
}

std::string listChoices(KeyList choices) {
  std::string text;
  size_t index = 0;
  for (std::string_view choice : choices) {
    if (index > 0) text += (index + 1 == choices.size()) ? " or " : ", ";
    text += "'" + std::string(choice) + "'";
    ++index;
  }
  return text;
}

MapReader::MapReader(YamlDocument& doc, const YAML::Node& node, std::string what,
                     KeyList allowedKeys, KeyList nestedKeys)
    : doc_(doc), node_(node), what_(std::move(what)) {
  if (!node.IsMap()) {
    doc.error(node, what_ + " must be a mapping of keys to values, got " + describe(node));
    return;
  }
  valid_ = true;
  std::vector<std::string> seen;
  for (const auto& entry : node) {
    if (!entry.first.IsScalar()) {
      doc.error(entry.first, "keys in " + what_ + " must be plain names");
      continue;
    }
    const std::string key = entry.first.Scalar();
    if (entry.second.IsNull()) doc.noteEmptyValue(entry.second, doc.locate(entry.first));
    if (std::find(seen.begin(), seen.end(), key) != seen.end()) {
      doc.error(entry.first, "duplicate key '" + key + "' in " + what_);
      continue;
    }
    seen.push_back(key);
    const bool allowed = std::any_of(allowedKeys.begin(), allowedKeys.end(),
                                     [&](std::string_view k) { return k == key; });
    if (allowed) continue;
    std::string message = "unknown key '" + key + "' in " + what_;
    const auto nested = std::find_if(nestedKeys.begin(), nestedKeys.end(), [&](std::string_view k) {
      const size_t dot = k.rfind('.');
      return dot != std::string_view::npos && k.substr(dot + 1) == key;
    });
    if (nested != nestedKeys.end())
      message += "; did you mean '" + std::string(*nested) + "'?";
    else if (auto suggestion = closestMatch(key, allowedKeys))
      message += "; did you mean '" + *suggestion + "'?";
    else
      message += "; allowed keys are " + listChoices(allowedKeys);
    doc.error(entry.first, message);
  }
}

bool MapReader::has(std::string_view key) const {
  return valid_ && node_[std::string(key)].IsDefined();
}

YAML::Node MapReader::get(std::string_view key) const {
  if (!valid_) return YAML::Node(YAML::NodeType::Undefined);
  // A const lookup never inserts the key.
  const YAML::Node& constNode = node_;
  return constNode[std::string(key)];
}

std::optional<YAML::Node> MapReader::require(std::string_view key) const {
  if (!valid_) return std::nullopt;
  YAML::Node value = get(key);
  if (!value.IsDefined()) {
    doc_.error(node_, "missing key '" + keyName(key) + "'");
    return std::nullopt;
  }
  return value;
}

std::string MapReader::keyName(std::string_view key) const {
  // Top-level mappings are named "the path", "the scene": their keys stand alone.
  if (what_.rfind("the ", 0) == 0) return std::string(key);
  return what_ + "." + std::string(key);
}

std::optional<double> readNumber(YamlDocument& doc, const YAML::Node& node,
                                 const std::string& what) {
  // A quoted scalar is a string in YAML, even if it looks like a number.
  if (!node.IsScalar() || node.Tag() == "!") {
    doc.error(node, what + " must be a number, got " + describe(node));
    return std::nullopt;
  }
  const std::string& text = node.Scalar();
  static const char* const kNotFinite[] = {".nan",  ".NaN",  ".NAN",  ".inf",  ".Inf",  ".INF",
                                           "-.inf", "-.Inf", "-.INF", "+.inf", "+.Inf", "+.INF"};
  if (std::find(std::begin(kNotFinite), std::end(kNotFinite), text) != std::end(kNotFinite)) {
    doc.error(node, what + " is " + text + "; it must be a finite number");
    return std::nullopt;
  }
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  const bool outOfRange = errno == ERANGE;
  if (text.empty() || end != text.c_str() + text.size() ||
      text.find_first_of("xXpP") != std::string::npos) {
    doc.error(node, what + " must be a number, got " + describe(node));
    return std::nullopt;
  }
  // Spellings strtod reads as NaN or infinity (nan, NaN, inf, Infinity) are not finite either.
  if (std::isnan(value) || (std::isinf(value) && !outOfRange)) {
    doc.error(node, what + " is " + text + "; it must be a finite number");
    return std::nullopt;
  }
  // Overflow. (Underflow also sets ERANGE, but its result, 0 or a subnormal, is the nearest
  // double and is kept.)
  if (std::isinf(value)) {
    doc.error(node, what + " is " + text + ", out of the range of double; it must be finite");
    return std::nullopt;
  }
  return value;
}

std::optional<int> readInteger(YamlDocument& doc, const YAML::Node& node, const std::string& what) {
  const std::optional<double> value = readNumber(doc, node, what);
  if (!value) return std::nullopt;
  if (*value != std::floor(*value) || std::abs(*value) > 1e9) {
    doc.error(node, what + " must be a whole number, got " + node.Scalar());
    return std::nullopt;
  }
  return static_cast<int>(*value);
}

std::optional<std::string> readString(YamlDocument& doc, const YAML::Node& node,
                                      const std::string& what) {
  if (!node.IsScalar()) {
    doc.error(node, what + " must be a text value, got " + describe(node));
    return std::nullopt;
  }
  return node.Scalar();
}

std::optional<bool> readBool(YamlDocument& doc, const YAML::Node& node, const std::string& what) {
  bool value = false;
  if (!node.IsScalar() || !YAML::convert<bool>::decode(node, value)) {
    doc.error(node, what + " must be true or false, got " + describe(node));
    return std::nullopt;
  }
  return value;
}

std::optional<std::string> readChoice(YamlDocument& doc, const YAML::Node& node,
                                      const std::string& what, KeyList allowed) {
  if (!node.IsScalar()) {
    doc.error(node, what + " must be " + listChoices(allowed) + ", got " + describe(node));
    return std::nullopt;
  }
  const std::string value = node.Scalar();
  for (std::string_view choice : allowed)
    if (choice == value) return value;
  std::string message = what + " '" + value + "' is not known; it must be " + listChoices(allowed);
  if (auto suggestion = closestMatch(value, allowed))
    message += " (did you mean '" + *suggestion + "'?)";
  doc.error(node, message);
  return std::nullopt;
}

std::optional<glm::dvec3> readVec3(YamlDocument& doc, const YAML::Node& node,
                                   const std::string& what) {
  if (!node.IsSequence() || node.size() != 3) {
    doc.error(node, what + " must be a list of three numbers [x, y, z], got " +
                        (node.IsSequence() ? "a list of " + std::to_string(node.size())
                                           : describe(node)));
    return std::nullopt;
  }
  glm::dvec3 value(0.0);
  bool ok = true;
  for (int i = 0; i < 3; ++i) {
    const std::optional<double> x = readNumber(doc, node[i], what + "[" + std::to_string(i) + "]");
    if (x)
      value[i] = *x;
    else
      ok = false;
  }
  if (!ok) return std::nullopt;
  return value;
}

std::optional<std::vector<double>> readNumberList(YamlDocument& doc, const YAML::Node& node,
                                                  const std::string& what) {
  if (!node.IsSequence()) {
    doc.error(node, what + " must be a list of numbers, got " + describe(node));
    return std::nullopt;
  }
  std::vector<double> values;
  bool ok = true;
  for (size_t i = 0; i < node.size(); ++i) {
    const std::optional<double> x = readNumber(doc, node[i], what + "[" + std::to_string(i) + "]");
    if (x)
      values.push_back(*x);
    else
      ok = false;
  }
  if (!ok) return std::nullopt;
  return values;
}

std::optional<std::vector<glm::dvec3>> readVec3List(YamlDocument& doc, const YAML::Node& node,
                                                    const std::string& what) {
  if (!node.IsSequence()) {
    doc.error(node, what + " must be a list of points [[x, y, z], ...], got " + describe(node));
    return std::nullopt;
  }
  std::vector<glm::dvec3> values;
  bool ok = true;
  for (size_t i = 0; i < node.size(); ++i) {
    const std::optional<glm::dvec3> p =
        readVec3(doc, node[i], what + "[" + std::to_string(i) + "]");
    if (p)
      values.push_back(*p);
    else
      ok = false;
  }
  if (!ok) return std::nullopt;
  return values;
}

}  // namespace flypath::parse
