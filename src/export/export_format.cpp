#include "export/export_format.h"

#include <filesystem>

#include "export/format_writers.h"

namespace flypath::exporting {

const std::vector<ExportFormat>& exportFormats() {
  static const std::vector<ExportFormat> formats = {
      {"blender", "cams.py", false, "Blender Python script (keyframed camera)", &writeBlenderScript,
       "depth of field keyed: dof.use_dof, focus_distance, aperture_fstop", ""},
      {"gltf", "cams.gltf", false, "glTF 2.0 animated perspective camera (y-up)", &writeGltf,
       "node extras flypath_aperture, flypath_focus (glTF has no lens)",
       "glTF 2.0 cameras have no lens: the aperture and focus go in the camera node's extras "
       "(flypath_aperture, flypath_focus), which glTF readers such as Blender's importer "
       "ignore; their camera is a pinhole"},
      {"chan", "cams.chan", false, "Nuke .chan (frame tx ty tz rx ry rz vfov, ZXY)", &writeNukeChan,
       "none (no column for it)",
       "Nuke .chan has no column for the lens: the aperture and focus are not exported; the "
       "camera is a pinhole"},
      {"nerfstudio", "camera_path.json", false, "nerfstudio camera path for ns-render",
       &writeNerfstudioCameraPath, "flypath_aperture, flypath_focus (ns-render ignores them)",
       "nerfstudio's camera path has no lens: the aperture and focus go in flypath_aperture "
       "and flypath_focus, which ns-render ignores; it renders every frame sharp"},
      {"transforms", "transforms.json", false, "instant-ngp / nerfstudio dataset transforms",
       &writeTransformsJson, "per frame flypath_aperture, flypath_focus (readers ignore them)",
       "transforms.json has no lens: the aperture and focus go in each frame's flypath_aperture "
       "and flypath_focus, which instant-ngp and nerfstudio ignore; they take the frames for "
       "pinhole images, though the rendered frames have depth of field"},
      {"colmap", "sparse/0/", true, "COLMAP text model folder (OpenCV axes)", &writeColmapModel,
       "none (COLMAP's camera models have no lens)",
       "COLMAP's camera models have no lens: the aperture and focus are not exported; the "
       "cameras are pinholes, though the rendered frames have depth of field"},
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
