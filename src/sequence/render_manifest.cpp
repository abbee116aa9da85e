#include "sequence/render_manifest.h"

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string_view>
#include <vector>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/error.h"

namespace flypath::sequence {

namespace {

// Both FNV-1a streams of the fingerprint advanced over `bytes` in one pass (two independent
// multiply chains, so the pair costs about what one does).
void fnv1aPair(std::string_view bytes, std::uint64_t& a, std::uint64_t& b) {
  for (unsigned char c : bytes) {
    a = (a ^ c) * 0x100000001b3ull;
    b = (b ^ c) * 0x100000001b3ull;
  }
}

std::string fingerprintText(std::uint64_t a, std::uint64_t b) {
  char text[33];
  std::snprintf(text, sizeof text, "%016llx%016llx", static_cast<unsigned long long>(a),
                static_cast<unsigned long long>(b));
  return text;
}

constexpr std::uint64_t kBasisA = 0xcbf29ce484222325ull;
constexpr std::uint64_t kBasisB = 0x84222325cbf29ce4ull;

using Pairs = std::vector<std::pair<std::string, std::string>>;

nlohmann::ordered_json pairsJson(const Pairs& pairs) {
  nlohmann::ordered_json object = nlohmann::ordered_json::object();
  for (const auto& [name, value] : pairs) object[name] = value;
  return object;
}

bool readPairs(const nlohmann::ordered_json& json, const char* key, Pairs& into) {
  if (!json.contains(key)) return true;
  const nlohmann::ordered_json& object = json.at(key);
  if (!object.is_object()) return false;
  for (const auto& [name, value] : object.items()) {
    if (!value.is_string()) return false;
    into.emplace_back(name, value.get<std::string>());
  }
  return true;
}

const std::string* find(const Pairs& pairs, const std::string& name) {
  for (const auto& [key, value] : pairs)
    if (key == name) return &value;
  return nullptr;
}

std::string shortHash(const std::string& hash) {
  return hash.size() > 8 ? hash.substr(0, 8) + "…" : hash;
}

// "name a → b" for every name of `before` or `now` whose value differs.
void addChanges(const Pairs& before, const Pairs& now, bool fingerprints,
                std::vector<std::string>& changes) {
  auto describe = [&](const std::string& name, const std::string* a, const std::string* b) {
    const std::string from = a ? (fingerprints ? shortHash(*a) : *a) : "(none)";
    const std::string to = b ? (fingerprints ? shortHash(*b) : *b) : "(none)";
    if (fingerprints) return "the " + name + "'s contents (fingerprint " + from + " → " + to + ")";
    return name + " " + from + " → " + to;
  };
  for (const auto& [name, value] : now) {
    const std::string* old = find(before, name);
    if (!old || *old != value) changes.push_back(describe(name, old, &value));
  }
  for (const auto& [name, value] : before)
    if (!find(now, name)) changes.push_back(describe(name, &value, nullptr));
}

std::filesystem::path manifestPath(const std::filesystem::path& folder) {
  return (folder.empty() ? std::filesystem::path(".") : folder) / kManifestFileName;
}

}  // namespace

std::string fingerprint(std::string_view bytes) {
  std::uint64_t a = kBasisA, b = kBasisB;
  fnv1aPair(bytes, a, b);
  return fingerprintText(a, b);
}

std::string fileFingerprint(const std::filesystem::path& file) {
  // In pieces: a mesh file of many megabytes is never held whole for this.
  std::ifstream in(file, std::ios::binary);
  if (!in) throw IoError(SourceLoc{file.string(), 0, 0}, "cannot read the file");
  std::uint64_t a = kBasisA, b = kBasisB;
  std::vector<char> buffer(1 << 20);
  while (in) {
    in.read(buffer.data(), std::streamsize(buffer.size()));
    fnv1aPair(std::string_view(buffer.data(), std::size_t(in.gcount())), a, b);
  }
  if (in.bad()) throw IoError(SourceLoc{file.string(), 0, 0}, "cannot read the file");
  return fingerprintText(a, b);
}

std::string manifestText(const RenderManifest& manifest) {
  nlohmann::ordered_json json;
  json["flypath_manifest"] = 1;
  json["version"] = manifest.version;
  json["pattern"] = manifest.pattern;
  json["inputs"] = pairsJson(manifest.inputs);
  json["settings"] = pairsJson(manifest.settings);
  json["notes"] = pairsJson(manifest.notes);
  return json.dump(2) + "\n";
}

std::optional<RenderManifest> readManifest(const std::filesystem::path& folder) {
  const std::filesystem::path file = manifestPath(folder);
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) return std::nullopt;
  std::ifstream in(file, std::ios::binary);
  if (!in) throw IoError(SourceLoc{file.string(), 0, 0}, "cannot read the manifest");
  std::ostringstream text;
  text << in.rdbuf();
  const SourceLoc at{file.string(), 0, 0};
  const std::string broken =
      "this is not a flypath manifest (it should hold the settings the folder's frames were "
      "rendered with); remove it, or render with --overwrite";
  nlohmann::ordered_json json = nlohmann::ordered_json::parse(text.str(), nullptr, /*allow_exceptions=*/false);
  if (!json.is_object() || !json.contains("flypath_manifest")) throw Error(at, broken);
  RenderManifest manifest;
  if (!json.contains("version") || !json["version"].is_string() || !json.contains("pattern") ||
      !json["pattern"].is_string())
    throw Error(at, broken);
  manifest.version = json["version"].get<std::string>();
  manifest.pattern = json["pattern"].get<std::string>();
  if (!readPairs(json, "inputs", manifest.inputs) ||
      !readPairs(json, "settings", manifest.settings) || !readPairs(json, "notes", manifest.notes))
    throw Error(at, broken);
  return manifest;
}

std::vector<std::string> manifestChanges(const RenderManifest& before, const RenderManifest& now) {
  std::vector<std::string> changes;
  if (before.version != now.version)
    changes.push_back("flypath version " + before.version + " → " + now.version);
  if (before.pattern != now.pattern)
    changes.push_back("frame pattern " + before.pattern + " → " + now.pattern);
  addChanges(before.inputs, now.inputs, true, changes);
  addChanges(before.settings, now.settings, false, changes);
  return changes;
}

std::vector<std::string> publishManifest(const std::filesystem::path& folder,
                                         const RenderManifest& manifest, bool replace) {
  const std::filesystem::path file = manifestPath(folder);
  // A complete temporary file first, so the manifest never exists half written.
  AtomicFile temporary(file.string(), true);
  temporary.stream() << manifestText(manifest);
  if (replace) {
    temporary.commit();
    return {};
  }
  temporary.stream().flush();
  if (!temporary.stream())
    throw IoError(SourceLoc{file.string(), 0, 0},
                  "cannot write the manifest: the write failed (is the disk full?)");
  // link(2) fails with EEXIST instead of replacing: the first shard's manifest wins, the
  // others compare theirs with it.
  if (::link(temporary.temporaryPath().c_str(), file.c_str()) == 0) return {};
  const int code = errno;
  if (code != EEXIST)
    throw IoError(SourceLoc{file.string(), 0, 0},
                  std::string("cannot write the manifest: ") + std::strerror(code));
  const std::optional<RenderManifest> existing = readManifest(folder);
  if (!existing) return publishManifest(folder, manifest, replace);  // removed meanwhile
  return manifestChanges(*existing, manifest);
}

}  // namespace flypath::sequence
