#include <nlohmann/json.hpp>

#include "export/camera_conventions.h"
#include "export/format_writers.h"
#include "sequence/frame_pattern.h"

namespace flypath::exporting {

ExportedFiles writeTransformsJson(const CameraExport& cameras) {
  using nlohmann::json;
  const sequence::FramePattern pattern(cameras.framePattern, SourceLoc{"--frames-pattern", 0, 0});
  const double aspect = double(cameras.width) / double(cameras.height);
  const path::CameraFrame& first = cameras.frames.front();
  bool fovAnimated = false;
  for (const path::CameraFrame& frame : cameras.frames)
    fovAnimated = fovAnimated || frame.fovYDegrees != first.fovYDegrees;

  json file;
  file["camera_angle_x"] = horizontalFovRadians(first.fovYDegrees, aspect);
  file["camera_angle_y"] = radians(first.fovYDegrees);
  file["fl_x"] = focalLengthPixels(first.fovYDegrees, cameras.height);
  file["fl_y"] = focalLengthPixels(first.fovYDegrees, cameras.height);
  // Principal point at the image centre: pixel (i, j) covers [i, i+1) x [j, j+1).
  file["cx"] = 0.5 * cameras.width;
  file["cy"] = 0.5 * cameras.height;
  file["w"] = cameras.width;
  file["h"] = cameras.height;
  file["k1"] = 0;
  file["k2"] = 0;
  file["p1"] = 0;
  file["p2"] = 0;
  file["camera_model"] = "OPENCV";
  const bool lens = lensOpens(cameras);
  json frames = json::array();
  for (const path::CameraFrame& frame : cameras.frames) {
    const glm::dmat4 m = path::worldFromCamera(frame);
    json matrix = json::array();
    for (int row = 0; row < 4; ++row)
      matrix.push_back({m[0][row], m[1][row], m[2][row], m[3][row]});
    json entry = {{"file_path", pattern.fileName(frame.frame)}, {"transform_matrix", matrix}};
    if (fovAnimated) {
      entry["camera_angle_x"] = horizontalFovRadians(frame.fovYDegrees, aspect);
      entry["fl_x"] = focalLengthPixels(frame.fovYDegrees, cameras.height);
      entry["fl_y"] = focalLengthPixels(frame.fovYDegrees, cameras.height);
    }
    entry["flypath_frame"] = frame.frame;
    if (lens) {
      // No lens in the format: flypath's, for the record (instant-ngp and nerfstudio ignore
      // these keys).
      entry["flypath_aperture"] = frame.apertureRadius;
      entry["flypath_focus"] = frame.focusDistance;
    }
    frames.push_back(entry);
  }
  file["frames"] = frames;
  return {ExportedFile{"", file.dump(2) + "\n"}};
}

}  // namespace flypath::exporting
