#pragma once

// The render command's side of .flypath-manifest.json (sequence/render_manifest.h): which
// settings go into it, and the refusal to resume frames of other settings.

#include <filesystem>
#include <string>
#include <vector>

#include "render/render_options.h"
#include "scene/scene_description.h"
#include "sequence/render_manifest.h"

namespace flypath::app {

// What the manifest records for a render: the contents of the scene, the path, every mesh
// file the scene uses, its environment map, and the files these pull in (an OBJ's MTL files
// and their textures, a glTF's buffers and images, the textures the scene's materials name); the
// resolved size, spp, bounces, seed and seed mode; the file format and what changes its bytes
// (alpha, EXR compression, the exposure of tone-mapped formats: `exposure` as set, "auto" or the
// stops); and, as a note, the Embree kernels asked for (--isa).
sequence::RenderManifest renderManifest(const std::string& sceneFile, const std::string& pathFile,
                                        const scene::SceneDescription& scene,
                                        const render::ResolvedSettings& settings,
                                        const std::string& outputPattern, bool alpha,
                                        const std::string& exrCompression,
                                        const std::string& exposure, const std::string& isa,
                                        const char* version);

enum class ManifestPolicy {
  Refuse,     // different settings are an error (exit 2), before anything is touched
  Replace,    // --overwrite: the frames are rendered again, the manifest replaced
  MixAnyway,  // --resume-anyway: warn, keep the frames, record the new settings
};

// Compares `manifest` with the folder's manifest, if any. Refuse: throws Error located at
// the manifest naming every change ("spp 2 → 4") and the ways out. Returns the changes (for
// the MixAnyway warning). Reads only.
std::vector<std::string> checkManifest(const std::filesystem::path& folder,
                                       const sequence::RenderManifest& manifest,
                                       ManifestPolicy policy);

// Writes the manifest (created atomically if absent; replaced when `replace`). Throws Error
// if another process created one with other settings meanwhile.
void writeManifest(const std::filesystem::path& folder, const sequence::RenderManifest& manifest,
                   bool replace);

}  // namespace flypath::app
