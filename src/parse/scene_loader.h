#pragma once

// scenes/*.yaml -> SceneDescription -> Scene. The keys are documented in README.md
// ("Scene files").

#include <string>

#include "parse/yaml_document.h"
#include "scene/scene.h"
#include "scene/scene_builder.h"
#include "scene/scene_description.h"

namespace flypath::parse {

// Reads a scene file without building anything. Throws Error listing every problem found.
scene::SceneDescription loadSceneDescription(const std::string& file);
scene::SceneDescription parseSceneDescription(YamlDocument& doc);

// loadSceneDescription, then scene::buildScene.
scene::Scene loadScene(const std::string& file, const scene::BuildProgress& progress = {});

// Limits that keep a typo from becoming an hour of work or an exhausted memory.
inline constexpr int kMaxImageSide = 16384;
inline constexpr int kMaxSamplesPerPixel = 1 << 16;
inline constexpr int kMaxBounces = 1024;
inline constexpr int kMaxResolution = 4096;  // tessellation segments per direction

}  // namespace flypath::parse
