#include "app/render_manifest_check.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <variant>

#include <fmt/format.h>

#include "core/error.h"
#include "geometry/mesh_import.h"

namespace flypath::app {

namespace {

std::string joined(const std::vector<std::string>& items) {
  std::string text;
  for (const std::string& item : items) text += (text.empty() ? "" : ", ") + item;
  return text;
}

std::string extensionOf(const std::string& pattern) {
  std::string extension = std::filesystem::path(pattern).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension == ".jpeg") extension = ".jpg";
  if (extension == ".tiff") extension = ".tif";
  return extension.empty() ? extension : extension.substr(1);
}

const char* kRefusal =
    "; render them into another folder, or pass --overwrite to render every frame again, or "
    "--resume-anyway to keep them and mix the settings";

}  // namespace

sequence::RenderManifest renderManifest(const std::string& sceneFile, const std::string& pathFile,
                                        const scene::SceneDescription& scene,
                                        const render::ResolvedSettings& settings,
                                        const std::string& outputPattern, bool alpha,
                                        const std::string& exrCompression,
                                        const std::string& exposure, const std::string& isa,
                                        const char* version) {
  sequence::RenderManifest manifest;
  manifest.version = version;
  manifest.pattern = std::filesystem::path(outputPattern).filename().string();
  manifest.inputs.emplace_back("scene", sequence::fileFingerprint(sceneFile));
  manifest.inputs.emplace_back("path", sequence::fileFingerprint(pathFile));
  for (const scene::ObjectDescription& object : scene.objects)
    if (const auto* mesh = std::get_if<scene::MeshShape>(&object.shape)) {
      const std::string name = "mesh " + std::filesystem::path(mesh->file).filename().string();
      const bool seen = std::any_of(manifest.inputs.begin(), manifest.inputs.end(),
                                    [&](const auto& input) { return input.first == name; });
      if (!seen) manifest.inputs.emplace_back(name, sequence::fileFingerprint(mesh->file));
    }
  if (scene.environment.kind == scene::Environment::Kind::Map && !scene.environment.file.empty())
    manifest.inputs.emplace_back(
        "environment " + std::filesystem::path(scene.environment.file).filename().string(),
        sequence::fileFingerprint(scene.environment.file));
  // The files the scene pulls in besides: the mesh files' own (an OBJ's MTL files and
  // textures, a glTF's buffers and images) and the textures its materials name, each once,
  // named by their path from the scene file's folder. Missing ones are left to the scene
  // build's located error.
  const std::filesystem::path sceneFolder = std::filesystem::path(sceneFile).parent_path();
  std::vector<std::filesystem::path> seen;
  const auto pullIn = [&](const std::string& kind, const std::filesystem::path& file) {
    std::error_code ec;
    const std::filesystem::path normal = file.lexically_normal();
    if (std::find(seen.begin(), seen.end(), normal) != seen.end() ||
        !std::filesystem::is_regular_file(normal, ec))
      return;
    seen.push_back(normal);
    std::filesystem::path shown = normal.lexically_relative(sceneFolder);
    if (shown.empty()) shown = normal;
    manifest.inputs.emplace_back(kind + " " + shown.generic_string(),
                                 sequence::fileFingerprint(normal));
  };
  for (const scene::ObjectDescription& object : scene.objects)
    if (const auto* mesh = std::get_if<scene::MeshShape>(&object.shape))
      for (const geometry::ReferencedFile& file : geometry::meshFileReferences(mesh->file))
        pullIn(file.kind, file.file);
  for (const scene::Material& material : scene.materials)
    for (const std::string* texture : {&material.colorTexture, &material.metallicRoughnessTexture,
                                       &material.emissionTexture, &material.normalTexture})
      if (!texture->empty()) pullIn("texture", *texture);
  const std::string format = extensionOf(outputPattern);
  auto& s = manifest.settings;
  s.emplace_back("size", std::to_string(settings.width) + "x" + std::to_string(settings.height));
  s.emplace_back("spp", std::to_string(settings.samplesPerPixel));
  s.emplace_back("bounces", std::to_string(settings.maxBounces));
  s.emplace_back("seed", std::to_string(settings.seed));
  s.emplace_back("seed_mode",
                 settings.seedMode == render::SeedMode::Animated ? "animated" : "fixed");
  if (scene.render.shutter > 0.0)
    s.emplace_back("shutter", fmt::format("{}", scene.render.shutter));
  s.emplace_back("format", format);
  s.emplace_back("alpha", alpha ? "yes" : "no");
  if (format == "exr")
    s.emplace_back("exr_compression", exrCompression);
  else
    s.emplace_back("exposure", exposure);
  manifest.notes.emplace_back("embree_isa", isa.empty() ? "auto (the best the CPU has)" : isa);
  return manifest;
}

std::vector<std::string> checkManifest(const std::filesystem::path& folder,
                                       const sequence::RenderManifest& manifest,
                                       ManifestPolicy policy) {
  const std::filesystem::path file =
      (folder.empty() ? std::filesystem::path(".") : folder) / sequence::kManifestFileName;
  std::optional<sequence::RenderManifest> existing;
  try {
    existing = sequence::readManifest(folder);
  } catch (const IoError&) {
    throw;
  } catch (const Error&) {
    if (policy == ManifestPolicy::Refuse) throw;
    return {"an unreadable manifest"};
  }
  if (!existing) return {};
  const std::vector<std::string> changes = sequence::manifestChanges(*existing, manifest);
  if (!changes.empty() && policy == ManifestPolicy::Refuse)
    throw Error(SourceLoc{file.string(), 0, 0},
                "the frames in this folder were rendered with other settings: " + joined(changes) +
                    kRefusal);
  return changes;
}

void writeManifest(const std::filesystem::path& folder, const sequence::RenderManifest& manifest,
                   bool replace) {
  const std::vector<std::string> changes = sequence::publishManifest(folder, manifest, replace);
  if (!changes.empty()) {
    const std::filesystem::path file =
        (folder.empty() ? std::filesystem::path(".") : folder) / sequence::kManifestFileName;
    throw Error(SourceLoc{file.string(), 0, 0},
                "another render started in this folder at the same time with other settings: " +
                    joined(changes) + kRefusal);
  }
}

}  // namespace flypath::app
