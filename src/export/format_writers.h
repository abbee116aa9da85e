#pragma once

// The writers of the export formats, one per file (see export_format.h for the table that
// names them). Each takes the exported cameras and returns the files' text; numbers are
// written in the shortest form that reads back exactly (so a file holds flypath's doubles,
// even where its reader then keeps floats). The conventions, per format, are in the README's
// "Exporting cameras" table.

#include "export/camera_export.h"

namespace flypath::exporting {

// Blender (>= 3.4) Python script for `blender -b --python cams.py [-- --blend out.blend]`:
// creates or updates (by name, "flypath_camera") a camera object with one keyframe per frame,
// CONSTANT interpolation, at flypath's frame numbers: matrix_world = worldFromCamera (Blender
// cameras look down -Z with +Y up, as flypath's do; Blender is z-up and the world is written
// as it is), lens for the frame's vertical fov with sensor_fit VERTICAL, and the scene's
// resolution, fps (fps / fps_base for fractional rates), frame range and active camera. The
// thin lens, when it opens at any frame, is keyed on the camera data: dof.use_dof (radius
// > 0), dof.focus_distance, and dof.aperture_fstop = lens * 1e-3 / (2 radius), the inverse of
// Cycles' lens radius (lens * 1e-3) / (2 fstop) in scene units (intern/cycles/blender/
// camera.cpp).
ExportedFiles writeBlenderScript(const CameraExport& cameras);

// glTF 2.0 (.gltf, buffer embedded as a base64 data URI): one perspective camera (yfov in
// radians, aspectRatio = width / height, znear 0.01, no zfar) on node "flypath_camera", and an
// animation "flypath_camera" with STEP translation and rotation samplers at times frame / fps.
// glTF is y-up: the world is turned by gltfFromWorld (for z up, (x, y, z) -> (x, z, -y)). The
// node's extras hold the frame numbers and fovs; an animated fov also goes out as a
// KHR_animation_pointer channel (listed in extensionsUsed, not required). glTF cameras have
// no lens: when it opens, the extras also hold flypath_aperture and flypath_focus per frame.
ExportedFiles writeGltf(const CameraExport& cameras);

// Nuke .chan: one line per frame, "frame tx ty tz rx ry rz vfov", world coordinates as they
// are, rotations in degrees for Nuke's default order ZXY (R = Ry Rx Rz), vfov in degrees.
// No lens: the format has no column for it.
ExportedFiles writeNukeChan(const CameraExport& cameras);

// nerfstudio's camera path (`ns-render camera-path --camera-path-filename camera_path.json`):
// camera_path[{camera_to_world: 16 numbers row-major (OpenGL camera axes: x right, y up, z
// back; world as it is), fov: vertical, degrees, aspect}], render_height, render_width, fps,
// seconds (frame count / fps), camera_type "perspective"; flypath_frames and, when the lens
// opens, flypath_aperture and flypath_focus (nerfstudio has no lens), aligned with camera_path.
ExportedFiles writeNerfstudioCameraPath(const CameraExport& cameras);

// instant-ngp / nerfstudio dataset transforms.json: camera_angle_x (horizontal fov, radians),
// camera_angle_y, fl_x, fl_y, cx, cy, w, h, and frames[{file_path, transform_matrix (4x4 rows,
// camera to world, OpenGL camera axes)}], the file paths being the frame files of
// `flypath render -o <framePattern>`; an animated fov also gives each frame its fl_x, fl_y
// and camera_angle_x; when the lens opens, each frame's flypath_aperture and flypath_focus
// (the format has no lens).
ExportedFiles writeTransformsJson(const CameraExport& cameras);

// COLMAP text model: cameras.txt (PINHOLE: fx fy cx cy; one camera, or one per distinct fov),
// images.txt (per frame: IMAGE_ID QW QX QY QZ TX TY TZ CAMERA_ID NAME, the world-to-camera
// rotation and translation in OpenCV axes: x right, y down, z forward; then an empty line of
// 2D points), and points3D.txt without points. No lens: COLMAP's camera models have none.
ExportedFiles writeColmapModel(const CameraExport& cameras);

}  // namespace flypath::exporting
