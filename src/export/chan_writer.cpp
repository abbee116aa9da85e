#include <fmt/format.h>

#include "export/camera_conventions.h"
#include "export/format_writers.h"

namespace flypath::exporting {

ExportedFiles writeNukeChan(const CameraExport& cameras) {
  // No comment lines: Nuke's chan reader takes every line as numbers.
  std::string text;
  for (const path::CameraFrame& frame : cameras.frames) {
    const glm::dmat4 m = path::worldFromCamera(frame);
    const std::array<double, 3> r = nukeEulerZxyDegrees(glm::dmat3(m));
    text += fmt::format("{} {} {} {} {} {} {} {}\n", frame.frame, m[3].x, m[3].y, m[3].z, r[0],
                        r[1], r[2], frame.fovYDegrees);
  }
  return {ExportedFile{"", text}};
}

}  // namespace flypath::exporting
