#pragma once

// What every export format is written from: the cameras of the exported frames and the image
// they belong to; and what a writer produces: files as text in memory, so the command writes
// them whole or not at all and tests read them without touching the disk.

#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "path/camera_frame.h"

namespace flypath::exporting {

struct CameraExport {
  std::vector<path::CameraFrame> frames;  // ascending frame numbers, at least one
  double fps = 24.0;                      // of the path
  int width = 1280;                       // image size in pixels
  int height = 720;
  glm::dvec3 worldUp{0.0, 0.0, 1.0};  // the path's camera.up (unit)
  // The frame files that `flypath render -o PATTERN` writes (transforms, colmap), e.g.
  // "frames/frame_####.png".
  std::string framePattern = "frames/frame_####.png";
  std::string sourceName;  // the path file, for comments in the files
};

// One file of an export. `name` is empty for a single-file format (the file is the -o
// argument itself) and a plain file name inside the -o folder for a folder format (colmap).
struct ExportedFile {
  std::string name;
  std::string text;
};
using ExportedFiles = std::vector<ExportedFile>;

// Whether the thin lens (camera.aperture, camera.focus) opens at any of the exported frames:
// then every format writes it where it has a place, and says where it has none.
inline bool lensOpens(const CameraExport& cameras) {
  for (const path::CameraFrame& frame : cameras.frames)
    if (frame.apertureRadius > 0.0) return true;
  return false;
}

}  // namespace flypath::exporting
