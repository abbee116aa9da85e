// The exported cameras opened by Blender itself (3.4, `blender -b --factory-startup`): the
// .py run as a script and the .gltf imported (bpy.ops.import_scene.gltf), each followed by a
// probe script that prints the camera's evaluated world matrix and vertical fov at several
// frames, compared with `flypath sample`; and a Cycles render from the exported camera of a
// scene that `flypath tessellate` wrote to OBJ, whose silhouettes must lie within 1 px of a
// flypath frame's. Skipped, with a message, where Blender is not installed.

#include <algorithm>

#include <OpenImageIO/imageio.h>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include "cli_test_support.h"
#include "export_lens_paths.h"

namespace {

using namespace flypath::testing;

// Prints, per frame listed after "FRAMES" in argv, the camera object's evaluated
// world matrix (row-major), its vertical fov from view_frame, and the scene's settings.
const char* const kProbe = R"PY(
import math, sys
import bpy
scene = bpy.context.scene
names = [o.name for o in bpy.data.objects if o.name.startswith("flypath_camera")]
print("PROBE-CAMERAS", len(names))
obj = bpy.data.objects["flypath_camera"]
frames = [int(a) for a in sys.argv[sys.argv.index("FRAMES") + 1:]]
for f in frames:
    for subframe in (0.0, 0.5):
        scene.frame_set(f, subframe=subframe)
        m = obj.matrix_world
        corners = obj.data.view_frame(scene=scene)
        vfov = 2 * math.degrees(math.atan(max(abs(v.y) for v in corners) / -corners[0].z))
        print("PROBE", f, subframe, " ".join(repr(m[r][c]) for r in range(4) for c in range(4)),
              repr(vfov))
        dof = obj.data.dof
        print("PROBE-DOF", f, subframe, int(dof.use_dof), repr(dof.focus_distance),
              repr(dof.aperture_fstop), repr(obj.data.lens))
interp = set()
if obj.animation_data and obj.animation_data.action:
    for curve in obj.animation_data.action.fcurves:
        interp |= {p.interpolation for p in curve.keyframe_points}
# A glTF node's extras become the object's custom properties in Blender's importer.
print("PROBE-EXTRAS", len(obj["flypath_aperture"]) if "flypath_aperture" in obj else -1)
print("PROBE-SCENE", scene.render.resolution_x, scene.render.resolution_y, scene.render.fps,
      repr(scene.render.fps_base), scene.frame_start, scene.frame_end, scene.camera.name,
      ",".join(sorted(interp)))
)PY";

const char* const kImportGltf = R"PY(
import sys
import numpy
# Blender 3.4's glTF importer uses numpy.bool, which Debian 12's numpy 1.24 removed.
if not hasattr(numpy, "bool"):
    numpy.bool = bool
import bpy
argv = sys.argv[sys.argv.index("--") + 1:]
bpy.context.scene.render.fps = int(argv[1])
bpy.context.scene.render.resolution_x = 640
bpy.context.scene.render.resolution_y = 360
bpy.ops.import_scene.gltf(filepath=argv[0])
)PY";

bool blenderInstalled() {
  return std::system("command -v blender >/dev/null 2>&1") == 0;
}

struct ProbeFrame {
  int frame;
  double subframe;
  double m[16];  // row-major
  double fov;
};

// The camera's depth of field at a frame, as Blender evaluates it.
struct ProbeDof {
  int frame;
  double subframe;
  bool useDof;
  double focusDistance, fstop, lens;  // lens in mm
};

struct Probe {
  std::vector<ProbeFrame> frames;
  std::vector<ProbeDof> dof;
  int extrasApertures = -1;        // length of the imported glTF's flypath_aperture (-1: none)
  std::vector<std::string> scene;  // PROBE-SCENE fields
  int cameras = 0;
};

Probe parseProbe(const std::string& out) {
  Probe probe;
  for (const std::string& line : lines(out)) {
    std::istringstream words(line);
    std::string tag;
    words >> tag;
    if (tag == "PROBE") {
      ProbeFrame f;
      words >> f.frame >> f.subframe;
      for (double& v : f.m) words >> v;
      words >> f.fov;
      probe.frames.push_back(f);
    } else if (tag == "PROBE-DOF") {
      ProbeDof d;
      int useDof;
      words >> d.frame >> d.subframe >> useDof >> d.focusDistance >> d.fstop >> d.lens;
      d.useDof = useDof != 0;
      probe.dof.push_back(d);
    } else if (tag == "PROBE-EXTRAS") {
      words >> probe.extrasApertures;
    } else if (tag == "PROBE-SCENE") {
      for (std::string w; words >> w;) probe.scene.push_back(w);
    } else if (tag == "PROBE-CAMERAS") {
      words >> probe.cameras;
    }
  }
  return probe;
}

class BlenderReader : public FlypathCli {
 protected:
  void SetUp() override {
    if (!blenderInstalled())
      GTEST_SKIP() << "Blender is not installed (apt-get install blender): the exported .py and "
                      ".gltf are not checked in Blender here";
    FlypathCli::SetUp();
    writeFile(root_ / "probe.py", kProbe);
  }

  // Runs Blender headless (bounded: 300 s) with the given arguments, output in `out`.
  RunResult blender(const std::string& arguments) const {
    const fs::path out = root_ / "io" / "blender.txt";
    const std::string command = "timeout 300 blender -b --factory-startup " + arguments + " >" +
                                shellQuote(out.string()) + " 2>&1";
    const int raw = std::system(command.c_str());
    RunResult r;
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    r.out = readFile(out);
    return r;
  }

  // The scene and path rendered by flypath (work_/flypath/frame_####.exr) and, from the
  // exported .py and the tessellated OBJ, by Cycles (work_/blender_####.png) at `frames`
  // with `samples` per pixel.
  void renderInFlypathAndCycles(const char* sceneText, const char* pathText,
                                const std::vector<int>& frames, int samples);

  nlohmann::json sample(const std::string& path) const {
    const RunResult r = run({"sample", path, "--format", "json", "-q"});
    EXPECT_EQ(r.status, 0) << describe(r);
    return nlohmann::json::parse(r.out);
  }

  // Blender keeps floats: the matrices agree to float rounding.
  static void expectProbeIsSample(const Probe& probe, const nlohmann::json& sampled,
                                  size_t expectedFrames = 0) {
    if (expectedFrames) {
      ASSERT_EQ(probe.frames.size(), expectedFrames);
    }
    for (const ProbeFrame& p : probe.frames) {
      const nlohmann::json& s = sampled.at("frames").at(size_t(p.frame));
      SCOPED_TRACE("frame " + std::to_string(p.frame) + " + " + std::to_string(p.subframe));
      const glm::dvec3 position(s.at("x"), s.at("y"), s.at("z"));
      const glm::dvec3 gaze(s.at("gx"), s.at("gy"), s.at("gz"));
      const glm::dvec3 up(s.at("ux"), s.at("uy"), s.at("uz"));
      const glm::dvec3 right = glm::cross(gaze, up);
      for (int k = 0; k < 3; ++k) {
        // Columns of Blender's matrix_world: right, up, back (-gaze), position.
        EXPECT_NEAR(p.m[4 * k + 0], right[k], 2e-6) << "right " << k;
        EXPECT_NEAR(p.m[4 * k + 1], up[k], 2e-6) << "up " << k;
        EXPECT_NEAR(p.m[4 * k + 2], -gaze[k], 2e-6) << "back " << k;
        EXPECT_NEAR(p.m[4 * k + 3], position[k], 2e-6 * std::max(1.0, std::abs(position[k])))
            << "position " << k;
      }
      const double fov = s.contains("fov") ? s.at("fov").get<double>()
                                           : sampled.at("summary").at("fov").get<double>();
      EXPECT_NEAR(p.fov, fov, 1e-5);
    }
  }
};

TEST_F(BlenderReader, TheScriptMakesTheSampledCameraAndUpdatesItByName) {
  const std::string path = examplePath("flythrough.yaml");
  ASSERT_EQ(
      run({"export", path, "-o", (work_ / "cams.py").string(), "--size", "640x360", "-q"}).status,
      0);
  const std::vector<int> frames = {0, 1, 37, 100, 144};
  std::string frameArgs;
  for (int f : frames) frameArgs += " " + std::to_string(f);
  const RunResult r =
      blender("--python " + shellQuote((work_ / "cams.py").string()) + " --python " +
              shellQuote((root_ / "probe.py").string()) + " -- --blend " +
              shellQuote((work_ / "out.blend").string()) + " FRAMES" + frameArgs);
  ASSERT_EQ(r.status, 0) << r.out;
  const Probe probe = parseProbe(r.out);
  expectProbeIsSample(probe, sample(path), 2 * frames.size());
  EXPECT_EQ(probe.scene, (std::vector<std::string>{"640", "360", "24", "1.0", "0", "144",
                                                   "flypath_camera", "CONSTANT"}));
  EXPECT_EQ(probe.cameras, 1);
  ASSERT_TRUE(fs::exists(work_ / "out.blend")) << r.out;

  // Run into the saved file with another path's cameras: the same camera, new keys.
  const std::string orbit = examplePath("orbit.yaml");
  ASSERT_EQ(run({"export", orbit, "-o", (work_ / "orbit.py").string(), "-q"}).status, 0);
  const RunResult again =
      blender(shellQuote((work_ / "out.blend").string()) + " --python " +
              shellQuote((work_ / "orbit.py").string()) + " --python " +
              shellQuote((root_ / "probe.py").string()) + " -- FRAMES 0 96 192");
  ASSERT_EQ(again.status, 0) << again.out;
  const Probe updated = parseProbe(again.out);
  EXPECT_EQ(updated.cameras, 1) << again.out;
  expectProbeIsSample(updated, sample(orbit), 6);
  EXPECT_EQ(updated.scene.at(4), "0");
  EXPECT_EQ(updated.scene.at(5), "192");
}

// Also with the lens in the node's extras: the importer still reads the camera, and keeps the
// extras as the object's custom properties (glTF has no lens: its camera is a pinhole). The
// lens path keeps its fov constant: Blender 3.4's importer does not read the fov's
// KHR_animation_pointer channel (an animated fov stays at the first frame's).
TEST_F(BlenderReader, TheImportedGltfIsTheSampledCamera) {
  writeFile(root_ / "lens.yaml", kLookAtLensPath);
  writeFile(root_ / "import.py", kImportGltf);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {examplePath("flythrough.yaml"), " 0 1 37 100 144"},
      {(root_ / "lens.yaml").string(), " 0 1 12 24"}};
  for (const auto& [path, frames] : cases) {
    SCOPED_TRACE(path);
    ASSERT_EQ(run({"export", path, "-o", (work_ / "cams.gltf").string(), "--size", "640x360", "-q"})
                  .status,
              0);
    const RunResult r = blender("--python " + shellQuote((root_ / "import.py").string()) +
                                " --python " + shellQuote((root_ / "probe.py").string()) + " -- " +
                                shellQuote((work_ / "cams.gltf").string()) + " 24 FRAMES" + frames);
    ASSERT_EQ(r.status, 0) << r.out;
    const Probe probe = parseProbe(r.out);
    ASSERT_FALSE(probe.frames.empty()) << r.out;
    const nlohmann::json sampled = sample(path);
    // Two probes (whole and half frame) per frame listed.
    expectProbeIsSample(probe, sampled, 2 * size_t(std::count(frames.begin(), frames.end(), ' ')));
    const bool lens = path.find("lens.yaml") != std::string::npos;
    EXPECT_EQ(probe.extrasApertures, lens ? int(sampled.at("frames").size()) : -1) << r.out;
    for (const ProbeDof& d : probe.dof) EXPECT_FALSE(d.useDof) << "frame " << d.frame;
  }
}

// The lens of the .py: per frame, Blender's dof.use_dof is on where the aperture is open,
// focus_distance is `sample`'s focus, and the lens radius Cycles takes,
// (lens * 1e-3) / (2 * aperture_fstop) in scene units with lens in mm
// (intern/cycles/blender/camera.cpp, blender_camera_from_object), is `sample`'s aperture: to
// float rounding (Blender keeps floats). Half frames too: the keys are CONSTANT.
TEST_F(BlenderReader, TheScriptKeysTheLensThatCyclesRendersWith) {
  writeFile(root_ / "lens.yaml", kLensPath);
  const std::string path = (root_ / "lens.yaml").string();
  ASSERT_EQ(
      run({"export", path, "-o", (work_ / "cams.py").string(), "--size", "640x360", "-q"}).status,
      0);
  const RunResult r =
      blender("--python " + shellQuote((work_ / "cams.py").string()) + " --python " +
              shellQuote((root_ / "probe.py").string()) + " -- FRAMES 0 1 8 24 36 48");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("with 49 keyframes (with depth of field)"), std::string::npos) << r.out;
  const Probe probe = parseProbe(r.out);
  ASSERT_EQ(probe.dof.size(), 12u) << r.out;
  const nlohmann::json sampled = sample(path);
  expectProbeIsSample(probe, sampled, 12);
  int open = 0;
  for (const ProbeDof& d : probe.dof) {
    const nlohmann::json& s = sampled.at("frames").at(size_t(d.frame));
    SCOPED_TRACE("frame " + std::to_string(d.frame) + " + " + std::to_string(d.subframe));
    const double aperture = s.at("aperture"), focus = s.at("focus");
    EXPECT_EQ(d.useDof, aperture > 0.0);
    EXPECT_NEAR(d.focusDistance, focus, 1e-6 * std::max(1.0, focus));
    if (aperture > 0.0) {
      ++open;
      const double radius = d.lens * 1e-3 / (2.0 * d.fstop);
      EXPECT_NEAR(radius, aperture, 1e-6 * aperture) << "fstop " << d.fstop << ", lens " << d.lens;
    }
  }
  EXPECT_EQ(open, 10);  // frame 0 closed, the rest open
}

// Blender's bundled Nuke .chan importer (io_anim_nuke_chan) reads the rotations in the order
// it is given, with Blender's Euler semantics ('ZXY': z applied first, R = Ry Rx Rz, as
// Nuke's default); z_up off, since the file holds flypath's world as it is.
const char* const kImportChan = R"PY(
import sys
import bpy
argv = sys.argv[sys.argv.index("--") + 1:]
scene = bpy.context.scene
scene.render.resolution_x = 640
scene.render.resolution_y = 360
bpy.ops.preferences.addon_enable(module="io_anim_nuke_chan")
data = bpy.data.cameras.new("flypath_camera")
obj = bpy.data.objects.new("flypath_camera", data)
scene.collection.objects.link(obj)
obj.rotation_mode = "QUATERNION"
bpy.context.view_layer.objects.active = obj
result = bpy.ops.import_scene.import_chan(filepath=argv[0], rotation_order="ZXY", z_up=False,
                                          sensor_width=32.0, sensor_height=18.0)
print("IMPORTED", result)
)PY";

TEST_F(BlenderReader, BlendersChanImporterReadsTheSampledCameraInZxyOrder) {
  const std::string path = examplePath("flythrough.yaml");
  ASSERT_EQ(run({"export", path, "-o", (work_ / "cams.chan").string(), "-q"}).status, 0);
  writeFile(root_ / "chan.py", kImportChan);
  const RunResult r =
      blender("--python " + shellQuote((root_ / "chan.py").string()) + " --python " +
              shellQuote((root_ / "probe.py").string()) + " -- " +
              shellQuote((work_ / "cams.chan").string()) + " FRAMES 0 1 37 100 144");
  ASSERT_EQ(r.status, 0) << r.out;
  ASSERT_NE(r.out.find("IMPORTED {'FINISHED'}"), std::string::npos) << r.out;
  Probe probe = parseProbe(r.out);
  // Keys at whole frames (the importer's keys are Bezier: half frames are not compared).
  std::erase_if(probe.frames, [](const ProbeFrame& f) { return f.subframe != 0.0; });
  ASSERT_EQ(probe.frames.size(), 5u) << r.out;
  expectProbeIsSample(probe, sample(path));
}

// A scene of primitives, emissive on black with no bounces, so a flypath pixel's value is its
// coverage; Blender renders the tessellated OBJ with a transparent film, alpha = coverage.
const char* const kPrimitives =
    R"(render: {width: 160, height: 90, spp: 16, max_bounces: 0, background: [0, 0, 0]}
materials:
  glow: {color: [0, 0, 0], emission: [1, 1, 1]}
objects:
  - {type: sphere, center: [0, 0, 1], radius: 1, material: glow, tessellation: {tolerance: 0.0005}}
  - {type: nurbs_torus, center: [2.6, 1.2, 0.5], major_radius: 0.9, minor_radius: 0.3,
     material: glow, tessellation: {tolerance: 0.0005}}
  - {type: nurbs_sphere, center: [-2.4, 1.6, 0.7], radius: 0.7, material: glow,
     tessellation: {tolerance: 0.0005}}
)";

const char* const kPrimitivesPath = R"(fps: 24
frames: 25
curve:
  type: bezier
  points: [[-2.5, -6.5, 2.2], [1, -7.5, 3.5], [5, -4.5, 1.8]]
camera: {look: {at: [0.2, 0.8, 0.8]}, fov: 45, roll: 8}
)";

const char* const kCycles = R"PY(
import sys
import bpy
argv = sys.argv[sys.argv.index("--") + 1:]
obj_file, out_pattern, frames = argv[0], argv[1], [int(f) for f in argv[2:]]
for name in ("Cube", "Light"):
    if name in bpy.data.objects:
        bpy.data.objects.remove(bpy.data.objects[name])
# flypath's OBJ is in flypath's z-up world: import it as it is.
bpy.ops.wm.obj_import(filepath=obj_file, forward_axis="Y", up_axis="Z")
scene = bpy.context.scene
scene.render.engine = "CYCLES"
scene.cycles.device = "CPU"
scene.cycles.samples = 16
scene.cycles.use_denoising = False
scene.cycles.pixel_filter_type = "BOX"
scene.cycles.filter_width = 1.0
scene.cycles.max_bounces = 0
scene.render.film_transparent = True
scene.render.threads_mode = "FIXED"
scene.render.threads = 2
scene.render.image_settings.file_format = "PNG"
scene.render.image_settings.color_mode = "RGBA"
for f in frames:
    scene.frame_set(f)
    scene.render.filepath = out_pattern % f
    bpy.ops.render.render(write_still=True)
    print("RENDERED", f)
)PY";

void BlenderReader::renderInFlypathAndCycles(const char* sceneText, const char* pathText,
                                             const std::vector<int>& frames, int samples) {
  writeFile(root_ / "scene.yaml", sceneText);
  writeFile(root_ / "path.yaml", pathText);
  std::string cycles = kCycles;
  cycles.replace(cycles.find("samples = 16"), 12, "samples = " + std::to_string(samples));
  writeFile(root_ / "cycles.py", cycles);
  const std::string scene = (root_ / "scene.yaml").string(), path = (root_ / "path.yaml").string();
  RunResult r = run({"tessellate", scene, "-o", (root_ / "scene.obj").string(), "-q"});
  ASSERT_EQ(r.status, 0) << describe(r);
  r = run({"export", path, "-o", (root_ / "cams.py").string(), "--scene", scene, "-q"});
  ASSERT_EQ(r.status, 0) << describe(r);
  fs::create_directories(work_ / "flypath");
  std::string frameList, frameArgs;
  for (int f : frames) {
    frameList += (frameList.empty() ? "" : ",") + std::to_string(f);
    frameArgs += " " + std::to_string(f);
  }
  r = run({"render", scene, path, "-o", (work_ / "flypath/frame_####.exr").string(), "--frames",
           frameList, "-q"});
  ASSERT_EQ(r.status, 0) << describe(r);
  // Blender: the camera script first, then the OBJ and the render.
  r = blender("--python " + shellQuote((root_ / "cams.py").string()) + " --python " +
              shellQuote((root_ / "cycles.py").string()) + " -- " +
              shellQuote((root_ / "scene.obj").string()) + " " +
              shellQuote((work_ / "blender_%04d.png").string()) + frameArgs);
  ASSERT_EQ(r.status, 0) << r.out;
}

// One channel of an image (-1: the last), as floats.
std::vector<float> channel(const fs::path& file, int channel, int& width, int& height) {
  auto in = OIIO::ImageInput::open(file.string());
  EXPECT_TRUE(in) << file;
  if (!in) return {};
  const OIIO::ImageSpec& spec = in->spec();
  width = spec.width;
  height = spec.height;
  std::vector<float> pixels(size_t(width) * height * spec.nchannels);
  in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, pixels.data());
  std::vector<float> values(size_t(width) * height);
  for (size_t i = 0; i < values.size(); ++i)
    values[i] = pixels[i * spec.nchannels + size_t(channel < 0 ? spec.nchannels - 1 : channel)];
  return values;
}

// The pixels whose value is above one half.
std::vector<bool> mask(const fs::path& file, int channelIndex, int& width, int& height) {
  const std::vector<float> values = channel(file, channelIndex, width, height);
  std::vector<bool> inside(values.size());
  for (size_t i = 0; i < values.size(); ++i) inside[i] = values[i] > 0.5f;
  return inside;
}

// Pixels of `a` with no pixel of `b` within `radius` (8-neighbourhood, Chebyshev distance).
int farFrom(const std::vector<bool>& a, const std::vector<bool>& b, int w, int h, int radius) {
  int count = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (!a[size_t(y) * w + x]) continue;
      bool near = false;
      for (int dy = -radius; dy <= radius && !near; ++dy)
        for (int dx = -radius; dx <= radius && !near; ++dx) {
          const int u = x + dx, v = y + dy;
          near = u >= 0 && v >= 0 && u < w && v < h && b[size_t(v) * w + u];
        }
      count += near ? 0 : 1;
    }
  return count;
}

TEST_F(BlenderReader, CyclesSilhouettesFromTheExportedCameraMatchAFlypathFrame) {
  renderInFlypathAndCycles(kPrimitives, kPrimitivesPath, {0, 24}, 16);
  if (HasFatalFailure()) return;
  for (const std::string frame : {"0000", "0024"}) {
    SCOPED_TRACE("frame " + frame);
    int w = 0, h = 0, bw = 0, bh = 0;
    const std::vector<bool> ours = mask(work_ / ("flypath/frame_" + frame + ".exr"), 0, w, h);
    const std::vector<bool> theirs = mask(work_ / ("blender_" + frame + ".png"), -1, bw, bh);
    ASSERT_EQ(w, 160);
    ASSERT_EQ(h, 90);
    ASSERT_EQ(bw, w);
    ASSERT_EQ(bh, h);
    const long oursArea = std::count(ours.begin(), ours.end(), true);
    const long theirsArea = std::count(theirs.begin(), theirs.end(), true);
    // Not a vacuous comparison: the objects cover a good part of the frame, not all of it.
    EXPECT_GT(oursArea, w * h / 16);
    EXPECT_LT(oursArea, w * h / 2);
    // Every silhouette pixel of one image lies within 1 px of the other's.
    EXPECT_EQ(farFrom(ours, theirs, w, h, 1), 0) << oursArea << " vs " << theirsArea;
    EXPECT_EQ(farFrom(theirs, ours, w, h, 1), 0) << oursArea << " vs " << theirsArea;
    int differing = 0;
    for (size_t i = 0; i < ours.size(); ++i) differing += ours[i] != theirs[i];
    std::printf("frame %s: %ld px inside (flypath), %ld (Cycles), %d differ (edge pixels)\n",
                frame.c_str(), oursArea, theirsArea, differing);
  }
}

// Depth of field through the exported lens. A glowing sphere 10 units ahead (8.5 px radius),
// the lens keyed: closed at frame 0, open (radius 0.3) focused at 5 at frame 1, focused on the
// sphere at frame 2. Each pixel's value is the fraction of its camera rays that hit the sphere
// (flypath: emission 1 on black, no bounces; Cycles: the alpha of a transparent film), so the
// picture is the sphere's disc spread by the lens: its second moment about the centroid,
// R^2 = sum v r^2 / sum v, grows by rho^2 / 2 for a blur disc of radius rho, where
// rho = a |d - f| / d on the plane in focus = 10.2 px here. Cycles renders from the f-stop the
// .py keyed; its spread must be flypath's, and the closed and the focused frames must stay
// as sharp as the pinhole's.
const char* const kDefocusScene =
    R"(render: {width: 160, height: 120, spp: 256, max_bounces: 0, background: [0, 0, 0]}
materials:
  glow: {color: [0, 0, 0], emission: [1, 1, 1]}
objects:
  - {type: sphere, center: [0, 0, 0], radius: 0.25, material: glow, tessellation: {tolerance: 0.0002}}
)";

const char* const kDefocusPath = R"(fps: 2
frames: 3
curve:
  type: bezier
  points: [[0, -10, 0], [0, -9.999, 0]]
camera:
  look: {at: [0, 0, 0]}
  fov: 20
  aperture: [{time: 0, value: 0}, {time: 0.5, value: 0.3}]
  focus: [{time: 0.5, value: 5}, {time: 1, value: 10}]
)";

struct Spread {
  double total = 0, cx = 0, cy = 0, r2 = 0;  // sum, centroid (px), second moment (px^2)
};

Spread spreadOf(const std::vector<float>& v, int w, int h) {
  Spread s;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double value = v[size_t(y) * w + x];
      s.total += value;
      s.cx += value * (x + 0.5);
      s.cy += value * (y + 0.5);
    }
  s.cx /= s.total;
  s.cy /= s.total;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double dx = x + 0.5 - s.cx, dy = y + 0.5 - s.cy;
      s.r2 += v[size_t(y) * w + x] * (dx * dx + dy * dy);
    }
  s.r2 /= s.total;
  return s;
}

TEST_F(BlenderReader, CyclesDefocusThroughTheExportedLensIsFlypaths) {
  renderInFlypathAndCycles(kDefocusScene, kDefocusPath, {0, 1, 2}, 256);
  if (HasFatalFailure()) return;
  std::vector<Spread> ours, theirs;
  for (const std::string frame : {"0000", "0001", "0002"}) {
    int w = 0, h = 0, bw = 0, bh = 0;
    const std::vector<float> a = channel(work_ / ("flypath/frame_" + frame + ".exr"), 0, w, h);
    const std::vector<float> b = channel(work_ / ("blender_" + frame + ".png"), -1, bw, bh);
    ours.push_back(spreadOf(a, w, h));
    theirs.push_back(spreadOf(b, bw, bh));
    ASSERT_EQ(w, 160);
    ASSERT_EQ(bw, w);
    ASSERT_EQ(bh, h);
    std::printf(
        "frame %s: flypath sum %.1f centre (%.2f, %.2f) R^2 %.2f px^2; Cycles sum %.1f "
        "centre (%.2f, %.2f) R^2 %.2f px^2\n",
        frame.c_str(), ours.back().total, ours.back().cx, ours.back().cy, ours.back().r2,
        theirs.back().total, theirs.back().cx, theirs.back().cy, theirs.back().r2);
  }
  // The blur disc's radius on the film: a |d - f| / d over the pixel's size at the focus.
  const double pixel = 5.0 * 2.0 * std::tan(10.0 * std::acos(-1.0) / 180.0) / 120.0;
  const double rho = 0.3 * 5.0 / 10.0 / pixel;
  const double blurOurs = ours[1].r2 - ours[0].r2, blurTheirs = theirs[1].r2 - theirs[0].r2;
  std::printf("blur: rho %.3f px, rho^2/2 %.2f px^2; flypath %.2f, Cycles %.2f px^2\n", rho,
              rho * rho / 2, blurOurs, blurTheirs);
  EXPECT_NEAR(blurOurs, rho * rho / 2, 0.03 * rho * rho / 2);
  EXPECT_NEAR(blurTheirs, blurOurs, 0.03 * blurOurs);
  for (size_t f = 0; f < 3; ++f) {
    SCOPED_TRACE("frame " + std::to_string(f));
    // The same light (the sphere's area) in the same place.
    EXPECT_NEAR(theirs[f].total, ours[f].total, 0.03 * ours[f].total);
    EXPECT_NEAR(theirs[f].cx, ours[f].cx, 0.25);
    EXPECT_NEAR(theirs[f].cy, ours[f].cy, 0.25);
  }
  // Closed, and focused on the sphere: as sharp as the pinhole (the sphere's own disc).
  EXPECT_NEAR(theirs[0].r2, ours[0].r2, 0.05 * ours[0].r2);
  EXPECT_NEAR(ours[2].r2, ours[0].r2, 0.05 * ours[0].r2);
  EXPECT_NEAR(theirs[2].r2, ours[0].r2, 0.05 * ours[0].r2);
}

}  // namespace
