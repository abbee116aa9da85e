#include <map>

#include <fmt/format.h>

#include "export/camera_conventions.h"
#include "export/format_writers.h"
#include "sequence/frame_pattern.h"

namespace flypath::exporting {

ExportedFiles writeColmapModel(const CameraExport& cameras) {
  const sequence::FramePattern pattern(cameras.framePattern, SourceLoc{"--frames-pattern", 0, 0});
  // One PINHOLE camera per distinct fov (one for a constant fov), numbered from 1.
  std::map<double, int> cameraIds;
  std::string camerasText =
      "# Camera list with one line of data per camera:\n"
      "#   CAMERA_ID, MODEL, WIDTH, HEIGHT, PARAMS[]\n";
  std::vector<int> frameCamera;
  for (const path::CameraFrame& frame : cameras.frames) {
    auto [it, added] = cameraIds.emplace(frame.fovYDegrees, int(cameraIds.size()) + 1);
    if (added) {
      const double f = focalLengthPixels(frame.fovYDegrees, cameras.height);
      camerasText += fmt::format("{} PINHOLE {} {} {} {} {} {}\n", it->second, cameras.width,
                                 cameras.height, f, f, 0.5 * cameras.width, 0.5 * cameras.height);
    }
    frameCamera.push_back(it->second);
  }
  camerasText.insert(camerasText.find("PARAMS[]\n") + 9,
                     fmt::format("# Number of cameras: {}\n", cameraIds.size()));

  std::string images = fmt::format(
      "# Image list with two lines of data per image:\n"
      "#   IMAGE_ID, QW, QX, QY, QZ, TX, TY, TZ, CAMERA_ID, NAME\n"
      "#   POINTS2D[] as (X, Y, POINT3D_ID)\n"
      "# Number of images: {}, mean observations per image: 0\n",
      cameras.frames.size());
  for (size_t i = 0; i < cameras.frames.size(); ++i) {
    const path::CameraFrame& frame = cameras.frames[i];
    const glm::dmat4 cameraFromWorld = openCvCameraFromWorld(path::worldFromCamera(frame));
    const glm::dquat q = quaternionFromRotation(glm::dmat3(cameraFromWorld));
    images += fmt::format("{} {} {} {} {} {} {} {} {} {}\n\n", i + 1, q.w, q.x, q.y, q.z,
                          cameraFromWorld[3].x, cameraFromWorld[3].y, cameraFromWorld[3].z,
                          frameCamera[i], pattern.fileName(frame.frame));
  }
  const std::string points =
      "# 3D point list with one line of data per point:\n"
      "#   POINT3D_ID, X, Y, Z, R, G, B, ERROR, TRACK[] as (IMAGE_ID, POINT2D_IDX)\n"
      "# Number of points: 0, mean track length: 0\n";
  return {ExportedFile{"cameras.txt", camerasText}, ExportedFile{"images.txt", images},
          ExportedFile{"points3D.txt", points}};
}

}  // namespace flypath::exporting
