#include "export/export_format.h"

#include <filesystem>

#include "export/format_writers.h"

namespace flypath::exporting {

const std::vector<ExportFormat>& exportFormats() {
  static const std::vector<ExportFormat> formats = {
      {"blender", "cams.py", false, "Blender Python script (keyframed camera)",
       &writeBlenderScript},
      {"gltf", "cams.gltf", false, "glTF 2.0 animated perspective camera (y-up)", &writeGltf},
      {"chan", "cams.chan", false, "Nuke .chan (frame tx ty tz rx ry rz vfov, ZXY)",
       &writeNukeChan},
      {"nerfstudio", "camera_path.json", false, "nerfstudio camera path for ns-render",
       &writeNerfstudioCameraPath},
      {"transforms", "transforms.json", false, "instant-ngp / nerfstudio dataset transforms",
       &writeTransformsJson},
      {"colmap", "sparse/0/", true, "COLMAP text model folder (OpenCV axes)", &writeColmapModel},
  };
  return formats;
}

const ExportFormat* findExportFormat(std::string_view name) {
  for (const ExportFormat& format : exportFormats())
    if (format.name == name) return &format;
  return nullptr;
}

const ExportFormat* exportFormatFromPath(const std::string& output) {
  if (!output.empty() && output.back() == '/') return findExportFormat("colmap");
  const std::filesystem::path file(output);
  const std::string name = file.filename().string();
  const std::string extension = file.extension().string();
  if (extension == ".py") return findExportFormat("blender");
  if (extension == ".gltf") return findExportFormat("gltf");
  if (extension == ".chan") return findExportFormat("chan");
  if (name == "transforms.json") return findExportFormat("transforms");
  if (name == "camera_path.json") return findExportFormat("nerfstudio");
  return nullptr;
}

std::string exportFormatNames() {
  std::string names;
  for (const ExportFormat& format : exportFormats())
    names += (names.empty() ? "" : ", ") + std::string(format.name);
  return names;
}

}  // namespace flypath::exporting
