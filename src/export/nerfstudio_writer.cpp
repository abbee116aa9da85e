#include <nlohmann/json.hpp>

#include "export/format_writers.h"

namespace flypath::exporting {

ExportedFiles writeNerfstudioCameraPath(const CameraExport& cameras) {
  using nlohmann::json;
  const double aspect = double(cameras.width) / double(cameras.height);
  json path = json::array();
  for (const path::CameraFrame& frame : cameras.frames) {
    const glm::dmat4 m = path::worldFromCamera(frame);
    json matrix = json::array();
    for (int row = 0; row < 4; ++row)
      for (int col = 0; col < 4; ++col) matrix.push_back(m[col][row]);
    path.push_back({{"camera_to_world", matrix}, {"fov", frame.fovYDegrees}, {"aspect", aspect}});
  }
  json file;
  file["camera_type"] = "perspective";
  file["render_height"] = cameras.height;
  file["render_width"] = cameras.width;
  file["fps"] = cameras.fps;
  // ns-render plays the list at fps for `seconds`: one frame each.
  file["seconds"] = double(cameras.frames.size()) / cameras.fps;
  file["camera_path"] = path;
  file["flypath_frames"] = json::array();
  for (const path::CameraFrame& frame : cameras.frames)
    file["flypath_frames"].push_back(frame.frame);
  if (lensOpens(cameras)) {
    // nerfstudio's cameras have no lens: flypath's, aligned with camera_path, for the record
    // (ns-render ignores them).
    file["flypath_aperture"] = json::array();
    file["flypath_focus"] = json::array();
    for (const path::CameraFrame& frame : cameras.frames) {
      file["flypath_aperture"].push_back(frame.apertureRadius);
      file["flypath_focus"].push_back(frame.focusDistance);
    }
  }
  return {ExportedFile{"", file.dump(2) + "\n"}};
}

}  // namespace flypath::exporting
