#pragma once

// Paths with a thin lens for the export tests (export_command_test, export_blender_test).

namespace flypath::testing {

// The lens opens after frame 0 and closes down, while the focus is pulled from 4 to 9 and the
// fov zooms (the f-stop of Blender follows the lens in mm).
const char* const kLensPath = R"(fps: 24
frames: 49
curve:
  type: bezier
  points: [[0, -8, 2], [3, -6, 2.5], [6, -2, 2]]
camera:
  fov: [{time: 0, value: 40}, {time: 2, value: 30}]
  aperture: [{time: 0, value: 0}, {time: 0.5, value: 0.08}, {time: 1.5, value: 0.02}]
  focus: [{time: 0, value: 4}, {time: 2, value: 9, ease: in_out}]
)";

// An open lens focused on the look-at point as the camera moves.
const char* const kLookAtLensPath = R"(fps: 24
frames: 25
curve:
  type: bezier
  points: [[-6, -6, 3], [0, -9, 4], [6, -6, 3]]
camera: {look: {at: [0, 0, 1]}, aperture: 0.05}
)";

}  // namespace flypath::testing
