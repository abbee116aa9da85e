#pragma once

// The table of export formats: name (as given to --format), the file it is usually written
// to, whether it is a folder, and its writer. Adding a format is adding a row.

#include <string>
#include <string_view>
#include <vector>

#include "export/camera_export.h"

namespace flypath::exporting {

struct ExportFormat {
  std::string_view name;         // "blender"
  std::string_view typicalFile;  // "cams.py"; the extension (or whole name) that implies it
  bool folder = false;           // written as a folder of files (colmap)
  std::string_view summary;      // one line for --help
  ExportedFiles (*write)(const CameraExport& cameras) = nullptr;
  // Where the thin lens (camera.aperture, camera.focus) goes, for --help; and, for a format
  // whose reader has no lens, what the export warns when the lens opens (empty: none).
  std::string_view lens;
  std::string_view lensWarning;
};

// Every format, in the order of the README's table.
const std::vector<ExportFormat>& exportFormats();

// The format named `name`, or nullptr.
const ExportFormat* findExportFormat(std::string_view name);

// The format an output path implies, or nullptr where it is ambiguous: ".py" blender, ".gltf"
// gltf, ".chan" chan, a file named "transforms.json" transforms, "camera_path.json"
// nerfstudio, and a path ending in '/' colmap. Other .json names could be either JSON format.
const ExportFormat* exportFormatFromPath(const std::string& output);

// "blender, gltf, chan, nerfstudio, transforms, colmap", for messages.
std::string exportFormatNames();

}  // namespace flypath::exporting
