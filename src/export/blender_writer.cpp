#include <cmath>

#include <fmt/format.h>

#include "export/format_writers.h"

namespace flypath::exporting {

namespace {

// The script's body: plain Blender API, no add-ons. Arguments after `--`: --blend FILE.
const char* const kBlenderScript = R"PY(
import math
import sys

import bpy
from mathutils import Matrix


def main():
    # Arguments after "--" may also belong to other scripts: only --blend FILE is ours.
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    blend = None
    if "--blend" in argv:
        if argv.index("--blend") + 1 >= len(argv):
            sys.exit("usage: blender -b [file.blend] --python cams.py [-- --blend out.blend]")
        blend = argv[argv.index("--blend") + 1]

    scene = bpy.context.scene
    scene.render.resolution_x = WIDTH
    scene.render.resolution_y = HEIGHT
    scene.render.resolution_percentage = 100
    scene.render.pixel_aspect_x = 1
    scene.render.pixel_aspect_y = 1
    scene.render.fps = FPS_INT
    scene.render.fps_base = FPS_BASE
    scene.frame_start = FRAMES[0]
    scene.frame_end = FRAMES[-1]

    # Create the camera, or reuse the one of an earlier run (by name).
    obj = bpy.data.objects.get(NAME)
    if obj is None or obj.type != "CAMERA":
        data = bpy.data.cameras.new(NAME)
        obj = bpy.data.objects.new(NAME, data)
        scene.collection.objects.link(obj)
    elif obj.name not in scene.objects:
        scene.collection.objects.link(obj)
    cam = obj.data
    cam.type = "PERSP"
    cam.sensor_fit = "VERTICAL"
    cam.sensor_height = SENSOR_HEIGHT
    cam.sensor_width = SENSOR_HEIGHT * WIDTH / HEIGHT
    cam.shift_x = 0.0
    cam.shift_y = 0.0
    cam.clip_start = 0.01
    cam.clip_end = 10000.0
    obj.rotation_mode = "QUATERNION"
    obj.parent = None
    obj.animation_data_clear()
    cam.animation_data_clear()
    # A pinhole unless the lens opens (below); a focus object would override focus_distance.
    cam.dof.use_dof = False
    cam.dof.focus_object = None
    scene.camera = obj

    # One keyframe per frame: location, rotation (quaternions kept in one hemisphere) and lens.
    count = len(FRAMES)
    channels = [("location", i) for i in range(3)] + [("rotation_quaternion", i) for i in range(4)]
    obj_action = bpy.data.actions.new(NAME + "_action")
    obj.animation_data_create().action = obj_action
    cam_action = bpy.data.actions.new(NAME + "_lens")
    cam.animation_data_create().action = cam_action
    values = [[] for _ in channels]
    lenses = []
    previous = None
    for frame, m, fov in zip(FRAMES, MATRICES, FOVS):
        matrix = Matrix([m[0:4], m[4:8], m[8:12], m[12:16]])
        location, rotation, _ = matrix.decompose()
        if previous is not None and previous.dot(rotation) < 0:
            rotation.negate()
        previous = rotation
        for k, value in enumerate(list(location) + list(rotation)):
            values[k].append(value)
        lenses.append(0.5 * SENSOR_HEIGHT / math.tan(0.5 * math.radians(fov)))

    def keyframes(action, path, index, samples):
        curve = action.fcurves.new(path, index=index)
        curve.keyframe_points.add(count)
        coords = []
        for frame, value in zip(FRAMES, samples):
            coords += [frame, value]
        curve.keyframe_points.foreach_set("co", coords)
        for point in curve.keyframe_points:
            point.interpolation = "CONSTANT"
        curve.update()

    for (path, index), samples in zip(channels, values):
        keyframes(obj_action, path, index, samples)
    keyframes(cam_action, "lens", 0, lenses)

    # Depth of field: flypath's thin lens of radius APERTURES (scene units) focused at FOCUS
    # along the gaze. Cycles takes the lens radius, in scene units, as
    # (lens * 1e-3) / (2 * aperture_fstop) with lens in mm (intern/cycles/blender/camera.cpp),
    # and puts the plane in focus at focus_distance along the view axis, as flypath does; so
    # aperture_fstop = lens * 1e-3 / (2 * radius) with that frame's lens. A closed lens
    # (radius 0) is use_dof off, its f-stop held from the frame before.
    lens_open = any(a > 0 for a in APERTURES)
    if lens_open:
        fstops = []
        for lens, aperture in zip(lenses, APERTURES):
            held = fstops[-1] if fstops else None
            fstops.append(lens * 1e-3 / (2.0 * aperture) if aperture > 0 else held)
        first = next(f for f in fstops if f is not None)
        fstops = [first if f is None else f for f in fstops]
        keyframes(cam_action, "dof.use_dof", 0, [1.0 if a > 0 else 0.0 for a in APERTURES])
        keyframes(cam_action, "dof.focus_distance", 0, [max(d, 0.0) for d in FOCUS])
        keyframes(cam_action, "dof.aperture_fstop", 0, fstops)
    scene.frame_set(FRAMES[0])

    print("flypath: camera %r with %d keyframes%s, frames %d-%d, %dx%d at %g fps"
          % (NAME, count, " (with depth of field)" if lens_open else "", FRAMES[0], FRAMES[-1],
             WIDTH, HEIGHT, FPS_INT / FPS_BASE))
    if blend:
        bpy.ops.wm.save_as_mainfile(filepath=blend)
        print("flypath: saved %s" % blend)


main()
)PY";

}  // namespace

ExportedFiles writeBlenderScript(const CameraExport& cameras) {
  std::string text;
  text += "# Cameras exported by flypath from " + cameras.sourceName + ".\n";
  text +=
      "# Run: blender -b --python cams.py [-- --blend out.blend]   (Blender >= 3.4), or\n"
      "#      blender scene.blend --python cams.py   to add the camera to a scene.\n"
      "# World coordinates as in the path (Blender is z-up); MATRICES are camera-to-world,\n"
      "# row-major (Blender cameras look down -Z with +Y up); FOVS vertical, in degrees;\n"
      "# APERTURES the thin lens's radius in scene units (0: a pinhole) and FOCUS the distance\n"
      "# of the plane in focus along the gaze, as `flypath sample` gives them.\n";
  // Blender keeps an integer fps and a divisor: 23.976 is 24 / 1.001.
  const int fpsInt = std::max(1, static_cast<int>(std::lround(cameras.fps)));
  text += fmt::format("NAME = \"flypath_camera\"\nWIDTH = {}\nHEIGHT = {}\n", cameras.width,
                      cameras.height);
  text += fmt::format("FPS_INT = {}\nFPS_BASE = {}\nSENSOR_HEIGHT = 24.0\n", fpsInt,
                      double(fpsInt) / cameras.fps);
  // One Python list a line: FRAMES, FOVS, APERTURES, FOCUS.
  auto list = [&](const char* name, auto value) {
    text += std::string(name) + " = [";
    for (size_t i = 0; i < cameras.frames.size(); ++i)
      text += fmt::format("{}{}", i ? ", " : "", value(cameras.frames[i]));
    text += "]\n";
  };
  list("FRAMES", [](const path::CameraFrame& f) { return f.frame; });
  list("FOVS", [](const path::CameraFrame& f) { return f.fovYDegrees; });
  list("APERTURES", [](const path::CameraFrame& f) { return f.apertureRadius; });
  list("FOCUS", [](const path::CameraFrame& f) { return f.focusDistance; });
  text += "MATRICES = [\n";
  for (const path::CameraFrame& frame : cameras.frames) {
    const glm::dmat4 m = path::worldFromCamera(frame);
    text += "    [";
    for (int row = 0; row < 4; ++row)
      for (int col = 0; col < 4; ++col)
        text += fmt::format("{}{}", row || col ? ", " : "", m[col][row]);
    text += "],\n";
  }
  text += "]\n";
  text += kBlenderScript;
  return {ExportedFile{"", text}};
}

}  // namespace flypath::exporting
