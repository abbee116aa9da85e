#pragma once

// .flypath-manifest.json: what the frames of an output folder were rendered from, so that
// --resume never mixes frames of different settings. One small JSON file per folder, the
// same bytes for every shard of a job (no shard, frame list, host, time or thread count in
// it), created atomically so that shards starting together on a shared folder agree.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace flypath::sequence {

inline constexpr const char* kManifestFileName = ".flypath-manifest.json";

// Everything that changes the pixels of a frame file. `settings` are (name, value) pairs in
// a fixed order, compared and reported by name ("spp 2 → 4").
struct RenderManifest {
  std::string version;                                        // flypath's
  std::string pattern;                                        // the frame file name pattern
  std::vector<std::pair<std::string, std::string>> inputs;    // "scene" -> fingerprint, ...
  std::vector<std::pair<std::string, std::string>> settings;  // "spp" -> "4", ...
  // Facts about determinism a reader should know (e.g. which Embree kernels rendered).
  std::vector<std::pair<std::string, std::string>> notes;
};

// A 128-bit fingerprint of `bytes` as 32 hex digits (two independent 64-bit FNV-1a hashes;
// enough to tell edited files apart, not a defence against a forger).
std::string fingerprint(std::string_view bytes);

// The fingerprint of a file's contents; throws IoError when it cannot be read.
std::string fileFingerprint(const std::filesystem::path& file);

// The manifest as canonical JSON text (keys in the struct's order, one per line).
std::string manifestText(const RenderManifest& manifest);

// Reads the manifest of `folder`: nothing when there is none; throws Error located at the
// file when it is not a flypath manifest.
std::optional<RenderManifest> readManifest(const std::filesystem::path& folder);

// What changed from `before` to `now`, one phrase each, e.g. "spp 2 → 4", "the scene's
// contents (fingerprint 1f3a… → 9c0d…)", "flypath version 0.1.0 → 0.2.0". Empty when the
// frames of both are interchangeable. Notes are not compared.
std::vector<std::string> manifestChanges(const RenderManifest& before, const RenderManifest& now);

// Writes `manifest` into `folder` whole or not at all. Without `replace`, the file is created
// only if there is none (link(2) of a complete temporary file: atomic even when many shards
// start at once on a shared folder); an existing one is left alone and read back, and the
// changes from it returned (empty: it says the same). With `replace`, it is renamed over any
// existing one. Throws IoError when the folder is unwritable.
std::vector<std::string> publishManifest(const std::filesystem::path& folder,
                                         const RenderManifest& manifest, bool replace);

}  // namespace flypath::sequence
