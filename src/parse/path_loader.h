#pragma once

// paths/*.yaml -> CameraPath. The keys are documented in README.md ("Path files").

#include <string>

#include "parse/yaml_document.h"
#include "path/camera_path.h"

namespace flypath::parse {

// Reads a path file. Throws Error listing every problem found, each as file:line:col.
path::CameraPath loadCameraPath(const std::string& file);

// The same from a parsed document (tests parse strings).
path::CameraPath parseCameraPath(YamlDocument& doc);

// The most frames a path may have: a day at 24 fps is about two million.
inline constexpr int kMaxFrameCount = 10'000'000;

}  // namespace flypath::parse
