// End-to-end tests of `flypath export`: every format, read back by the independent readers of
// tests/export/exported_cameras.h, gives the cameras of `flypath sample` (to 1e-9; glTF's
// float32 samplers to float rounding, its rest pose to 1e-9; the glTF valid by the schema's
// rules, tests/export/gltf_schema_rules.h), for a z-up velocity path, a
// look-at orbit, a y-up path with roll, and two paths with a thin lens (keyed aperture with a
// focus pull; a look-at focus); the lens is in every format that has a place for it, exactly
// as `sample` gives it, and the others warn that it is not there; the transforms' file paths
// are the files `flypath render` writes; bad input is refused with the house errors and
// nothing written.

#include <algorithm>

#include <nlohmann/json.hpp>

#include "cli_test_support.h"
#include "export/exported_cameras.h"
#include "export/gltf_schema_rules.h"
#include "export_lens_paths.h"

namespace {

using namespace flypath::testing;

// A y-up path with roll and a different fps.
const char* const kYUpPath = R"(fps: 30
frames: 31
curve:
  type: bezier
  points: [[0, 1, 5], [4, 2, 3], [8, 1.5, -2]]
camera: {up: [0, 1, 0], roll: 12, fov: 35}
)";

struct SampleCamera {
  int frame;
  glm::dvec3 position, gaze, up;
  double fov;
  double aperture, focus;  // 0, 0 where `sample` reports no lens
};

class ExportCommand : public FlypathCli {
 protected:
  void SetUp() override {
    FlypathCli::SetUp();
    writeFile(root_ / "yup.yaml", kYUpPath);
    writeFile(root_ / "lens.yaml", kLensPath);
    writeFile(root_ / "lookat_lens.yaml", kLookAtLensPath);
  }

  std::vector<SampleCamera> sample(const std::string& path) const {
    const RunResult r = run({"sample", path, "--format", "json", "-q"});
    EXPECT_EQ(r.status, 0) << describe(r);
    const nlohmann::json json = nlohmann::json::parse(r.out);
    std::vector<SampleCamera> cameras;
    for (const nlohmann::json& f : json.at("frames")) {
      const double fov = f.contains("fov") ? f.at("fov").get<double>()
                                           : json.at("summary").at("fov").get<double>();
      cameras.push_back({f.at("frame"),
                         {f.at("x"), f.at("y"), f.at("z")},
                         {f.at("gx"), f.at("gy"), f.at("gz")},
                         {f.at("ux"), f.at("uy"), f.at("uz")},
                         fov,
                         f.value("aperture", 0.0),
                         f.value("focus", 0.0)});
    }
    return cameras;
  }

  std::string exportText(const std::string& path, const std::string& file,
                         std::vector<std::string> extra = {}) const {
    std::vector<std::string> args = {"export", path, "-o", (work_ / file).string(), "-q"};
    args.insert(args.end(), extra.begin(), extra.end());
    const RunResult r = run(args);
    EXPECT_EQ(r.status, 0) << describe(r);
    EXPECT_EQ(r.err, "");
    return readFile(work_ / file);
  }

  // Every read camera is the sampled one: position, gaze (-z), up (y), right = gaze x up,
  // orthonormal and right-handed, fov; and the lens, where the file holds one, exactly.
  static void expectSampled(const std::vector<ReadCamera>& read,
                            const std::vector<SampleCamera>& sampled, double tolerance,
                            const std::string& what) {
    ASSERT_FALSE(read.empty()) << what;
    bool lensOpens = false;
    for (const SampleCamera& s : sampled) lensOpens = lensOpens || s.aperture > 0.0;
    for (const ReadCamera& camera : read) {
      ASSERT_GE(camera.frame, 0) << what;
      ASSERT_LT(camera.frame, int(sampled.size())) << what;
      const SampleCamera& s = sampled[size_t(camera.frame)];
      const glm::dmat4& m = camera.worldFromCamera;
      const glm::dvec3 right(m[0]), up(m[1]), back(m[2]), position(m[3]);
      SCOPED_TRACE(what + ", frame " + std::to_string(camera.frame));
      for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(position[k], s.position[k], tolerance * std::max(1.0, std::abs(s.position[k])));
        EXPECT_NEAR(-back[k], s.gaze[k], tolerance);
        EXPECT_NEAR(up[k], s.up[k], tolerance);
        EXPECT_NEAR(right[k], glm::cross(s.gaze, s.up)[k], tolerance);
      }
      EXPECT_NEAR(glm::dot(right, up), 0.0, tolerance);
      EXPECT_NEAR(glm::dot(up, back), 0.0, tolerance);
      EXPECT_NEAR(glm::dot(back, right), 0.0, tolerance);
      EXPECT_NEAR(glm::length(right), 1.0, tolerance);
      EXPECT_NEAR(glm::length(up), 1.0, tolerance);
      EXPECT_NEAR(glm::dot(glm::cross(right, up), back), 1.0, tolerance);
      EXPECT_NEAR(camera.fovYDegrees, s.fov, 1e-9);
      if (camera.aperture) {
        EXPECT_EQ(*camera.aperture, s.aperture);
        if (lensOpens) {
          EXPECT_EQ(*camera.focus, s.focus);
        }
      }
    }
  }

  // The formats that have a place for the lens carry it at every frame of a path that opens it.
  static void expectLens(const std::vector<ReadCamera>& read, bool expected,
                         const std::string& what) {
    for (const ReadCamera& camera : read)
      EXPECT_EQ(camera.aperture.has_value() && camera.focus.has_value(), expected)
          << what << ", frame " << camera.frame;
  }

  std::vector<std::string> paths() const {
    return {examplePath("flythrough.yaml"), examplePath("orbit.yaml"),
            (root_ / "yup.yaml").string(), lensPath(), (root_ / "lookat_lens.yaml").string()};
  }
  std::string lensPath() const { return (root_ / "lens.yaml").string(); }
  static bool opensLens(const std::string& path) {
    return path.find("lens.yaml") != std::string::npos;
  }
};

int frameOfName(const std::string& name) {
  return std::stoi(name.substr(name.find_last_of('_') + 1));
}

TEST_F(ExportCommand, BlenderScriptGivesTheSampledCameras) {
  for (const std::string& path : paths()) {
    const std::string script = exportText(path, "cams.py");
    const std::vector<ReadCamera> read = readBlenderScript(script);
    const std::vector<SampleCamera> sampled = sample(path);
    EXPECT_EQ(read.size(), sampled.size());
    expectSampled(read, sampled, 1e-9, "blender " + path);
    expectLens(read, true, "blender " + path);  // APERTURES, FOCUS always (0 for a pinhole)
  }
}

TEST_F(ExportCommand, NukeChanGivesTheSampledCameras) {
  for (const std::string& path : paths()) {
    const std::vector<ReadCamera> read = readNukeChan(exportText(path, "cams.chan"));
    const std::vector<SampleCamera> sampled = sample(path);
    EXPECT_EQ(read.size(), sampled.size());
    expectSampled(read, sampled, 1e-9, "chan " + path);
    expectLens(read, false, "chan " + path);
  }
}

TEST_F(ExportCommand, NerfstudioCameraPathGivesTheSampledCameras) {
  for (const std::string& path : paths()) {
    const std::string text = exportText(path, "camera_path.json", {"--size", "320x240"});
    const std::vector<ReadCamera> read = readNerfstudioCameraPath(text);
    expectSampled(read, sample(path), 1e-9, "nerfstudio " + path);
    expectLens(read, opensLens(path), "nerfstudio " + path);
    const nlohmann::json file = nlohmann::json::parse(text);
    EXPECT_EQ(file.at("render_width"), 320);
    EXPECT_EQ(file.at("render_height"), 240);
    EXPECT_DOUBLE_EQ(file.at("camera_path").at(0).at("aspect").get<double>(), 320.0 / 240.0);
  }
}

TEST_F(ExportCommand, ColmapModelGivesTheSampledCameras) {
  for (const std::string& path : paths()) {
    exportText(path, "sparse/", {"--frames", "0-20x5"});
    std::vector<std::string> names;
    const std::vector<ReadCamera> read =
        readColmapModel(readFile(work_ / "sparse/cameras.txt"),
                        readFile(work_ / "sparse/images.txt"), frameOfName, &names);
    ASSERT_EQ(read.size(), 5u);
    EXPECT_EQ(names.front(), "frames/frame_0000.png");
    EXPECT_EQ(names.back(), "frames/frame_0020.png");
    expectSampled(read, sample(path), 1e-9, "colmap " + path);
    expectLens(read, false, "colmap " + path);
    EXPECT_TRUE(fs::exists(work_ / "sparse/points3D.txt"));
    fs::remove_all(work_ / "sparse");
  }
}

TEST_F(ExportCommand, GltfGivesTheSampledCamerasToFloatPrecisionAndItsRestPoseExactly) {
  const std::vector<std::pair<std::string, bool>> cases = {{examplePath("flythrough.yaml"), true},
                                                           {examplePath("orbit.yaml"), true},
                                                           {(root_ / "yup.yaml").string(), false},
                                                           {lensPath(), true}};
  for (const auto& [path, zUp] : cases) {
    const std::vector<SampleCamera> sampled = sample(path);
    const std::string text = exportText(path, "cams.gltf");
    const nlohmann::json gltf = nlohmann::json::parse(text);
    const double fps = zUp ? 24.0 : 30.0;
    const std::vector<ReadCamera> read = readGltf(text, fps, zUp);
    EXPECT_EQ(read.size(), sampled.size());
    expectSampled(read, sampled, 2e-6, "gltf " + path);
    expectLens(read, opensLens(path), "gltf " + path);
    // Valid by the rules of the glTF 2.0 schema (tests/export/gltf_schema_rules.h).
    std::string problems;
    for (const std::string& p : gltfSchemaProblems(text)) problems += p + "\n";
    EXPECT_EQ(problems, "") << path;
    // The samplers hold the nearest floats of the exact values.
    for (const ReadCamera& camera : read) {
      const glm::dvec3 p = sampled[size_t(camera.frame)].position;
      const std::vector<float> expected =
          zUp ? std::vector<float>{float(p.x), float(p.z), float(-p.y)}
              : std::vector<float>{float(p.x), float(p.y), float(p.z)};
      EXPECT_EQ(camera.gltfTranslation, expected) << "frame " << camera.frame;
    }
    // The node's rest pose (JSON doubles) is frame 0 to 1e-9.
    const nlohmann::json& node = gltf.at("nodes").at(0);
    const std::vector<double> t = node.at("translation"), q = node.at("rotation");
    ReadCamera rest;
    const glm::dmat3 worldFromGltf =
        zUp ? glm::dmat3(glm::dvec3(1, 0, 0), glm::dvec3(0, 0, 1), glm::dvec3(0, -1, 0))
            : glm::dmat3(1.0);
    rest.worldFromCamera =
        glm::dmat4(worldFromGltf * glm::mat3_cast(glm::dquat(q[3], q[0], q[1], q[2])));
    rest.worldFromCamera[3] = glm::dvec4(worldFromGltf * glm::dvec3(t[0], t[1], t[2]), 1.0);
    rest.fovYDegrees =
        toDegrees(gltf.at("cameras").at(0).at("perspective").at("yfov").get<double>());
    expectSampled({rest}, sampled, 1e-9, "gltf rest pose " + path);
  }
}

TEST_F(ExportCommand, TransformsFilePathsAreTheFramesRenderWrites) {
  const char* const scene = R"(render: {width: 32, height: 18, spp: 1, max_bounces: 0}
objects:
  - {type: sphere, center: [0, 0, 1], radius: 1}
)";
  writeFile(root_ / "scene.yaml", scene);
  const std::string path = examplePath("orbit.yaml");
  const std::string text = exportText(path, "transforms.json",
                                      {"--scene", (root_ / "scene.yaml").string(), "--frames",
                                       "0-40x20", "--frames-pattern", "out/frame_####.png"});
  std::vector<std::string> files;
  const std::vector<ReadCamera> read = readTransformsJson(text, &files);
  expectSampled(read, sample(path), 1e-9, "transforms");
  ASSERT_EQ(files, (std::vector<std::string>{"out/frame_0000.png", "out/frame_0020.png",
                                             "out/frame_0040.png"}));
  const nlohmann::json file = nlohmann::json::parse(text);
  EXPECT_EQ(file.at("w"), 32);
  EXPECT_EQ(file.at("h"), 18);
  // The render of the same frames into the export's folder writes exactly those files.
  fs::create_directories(work_ / "out");
  const RunResult r = run({"render", (root_ / "scene.yaml").string(), path, "-o",
                           (work_ / "out/frame_####.png").string(), "--frames", "0-40x20", "-q"});
  ASSERT_EQ(r.status, 0) << describe(r);
  for (const std::string& f : files) EXPECT_TRUE(fs::exists(work_ / f)) << f;
}

TEST_F(ExportCommand, FormatFollowsTheNameOrIsAsked) {
  exportText(examplePath("orbit.yaml"), "anything.txt", {"--format", "chan"});
  EXPECT_EQ(readNukeChan(readFile(work_ / "anything.txt")).size(), 193u);
}

TEST_F(ExportCommand, TransformsCarryTheLensOfEachFrame) {
  const std::string text = exportText(lensPath(), "transforms.json", {"--frames", "0-48x4"});
  const std::vector<ReadCamera> read = readTransformsJson(text);
  ASSERT_EQ(read.size(), 13u);
  expectSampled(read, sample(lensPath()), 1e-9, "transforms lens");
  expectLens(read, true, "transforms lens");
  EXPECT_EQ(*read.front().aperture, 0.0);  // frame 0: still closed
  EXPECT_GT(*read[2].aperture, 0.0);
}

// Where a format has no place for the lens, the export says so on stderr, naming the frames
// where it opens; blender carries it and says nothing; a pinhole path warns nowhere; -q is
// silent.
TEST_F(ExportCommand, FormatsWithoutALensWarnThatItIsNotThere) {
  const std::string prefix =
      lensPath() + ": warning: the lens opens (camera.aperture > 0) at frame(s) 1-48; ";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"cams.py", ""},
      {"cams.gltf",
       "glTF 2.0 cameras have no lens: the aperture and focus go in the camera node's extras "
       "(flypath_aperture, flypath_focus), which glTF readers such as Blender's importer "
       "ignore; their camera is a pinhole"},
      {"cams.chan",
       "Nuke .chan has no column for the lens: the aperture and focus are not exported; the "
       "camera is a pinhole"},
      {"camera_path.json",
       "nerfstudio's camera path has no lens: the aperture and focus go in flypath_aperture "
       "and flypath_focus, which ns-render ignores; it renders every frame sharp"},
      {"transforms.json",
       "transforms.json has no lens: the aperture and focus go in each frame's flypath_aperture "
       "and flypath_focus, which instant-ngp and nerfstudio ignore; they take the frames for "
       "pinhole images, though the rendered frames have depth of field"},
      {"sparse/",
       "COLMAP's camera models have no lens: the aperture and focus are not exported; the "
       "cameras are pinholes, though the rendered frames have depth of field"},
  };
  fs::create_directories(work_);
  for (const auto& [file, warning] : cases) {
    SCOPED_TRACE(file);
    const RunResult r = run({"export", lensPath(), "-o", (work_ / file).string()});
    ASSERT_EQ(r.status, 0) << describe(r);
    const std::vector<std::string> err = lines(r.err);
    ASSERT_FALSE(err.empty());
    if (warning.empty()) {
      EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;
    } else {
      EXPECT_EQ(err.front(), prefix + warning);
      EXPECT_EQ(std::count(err.begin(), err.end(), prefix + warning), 1) << r.err;
    }
    EXPECT_NE(err.back().find("wrote 49 cameras (frames 0-48, 1280x720, 24 fps)"),
              std::string::npos)
        << r.err;
    // A path without a lens: no warning; -q: nothing at all.
    const RunResult pinhole =
        run({"export", examplePath("orbit.yaml"), "-o", (work_ / file).string()});
    ASSERT_EQ(pinhole.status, 0) << describe(pinhole);
    EXPECT_EQ(pinhole.err.find("warning"), std::string::npos) << pinhole.err;
    const RunResult quiet = run({"export", lensPath(), "-o", (work_ / file).string(), "-q"});
    ASSERT_EQ(quiet.status, 0) << describe(quiet);
    EXPECT_EQ(quiet.err, "");
  }
}

TEST_F(ExportCommand, BadInputIsRefusedAndNothingIsWritten) {
  const std::string path = examplePath("orbit.yaml");
  struct Case {
    std::vector<std::string> args;
    int status;
    std::string error;
  };
  writeFile(work_ / "file", "x");
  const std::vector<Case> cases = {
      {{"-o", (work_ / "cams.py").string(), "--format", "maya"},
       2,
       "--format: error: unknown export format 'maya'; the formats are blender, gltf, chan, "
       "nerfstudio, transforms, colmap\n"},
      {{"-o", (work_ / "cams.json").string()},
       2,
       "--output: error: cannot tell the export format from '" + (work_ / "cams.json").string() +
           "'; give --format (blender, gltf, chan, nerfstudio, transforms, colmap), or name the "
           "file *.py, *.gltf, *.chan, camera_path.json or transforms.json, or a folder ending "
           "in '/'\n"},
      {{"-o", (work_ / "cams.py").string(), "--frames", "0-500"},
       2,
       "--frames: error: frame 500 in '0-500' is outside the path's frames 0-192\n"},
      {{"-o", (work_ / "transforms.json").string(), "--frames-pattern", "out/frame.png"},
       2,
       "--frames-pattern: error: the output pattern 'out/frame.png' has no frame number "
       "placeholder; use #### or %04d\n"},
      {{"-o", (work_ / "cams.py").string(), "--size", "0x10"},
       2,
       "--size: error: '0x10' is not a size; give WIDTHxHEIGHT, e.g. 1280x720, each from 1 to "
       "16384\n"},
      {{"-o", (work_ / "file/cams.py").string()},
       1,
       (work_ / "file/cams.py").string() + ": error: cannot write the file: " +
           (work_ / "file").string() + " is a file, not a folder\n"},
      {{"-o", (work_ / "file/sparse/").string()},
       1,
       (work_ / "file/sparse/cameras.txt").string() + ": error: cannot write the file: " +
           (work_ / "file").string() + " is a file, not a folder\n"},
      {{"-o", (work_ / "cams.py").string(), "--scene", (root_ / "missing.yaml").string()},
       2,
       (root_ / "missing.yaml").string() + ": error: cannot read the file: No such file or "
                                           "directory\n"},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args = {"export", path};
    args.insert(args.end(), c.args.begin(), c.args.end());
    const RunResult r = run(args);
    EXPECT_EQ(r.status, c.status) << describe(r);
    if (!c.error.empty()) {
      EXPECT_EQ(r.err, c.error);
    }
    EXPECT_NE(r.err.find("error: "), std::string::npos) << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(workFiles(), (std::set<std::string>{"file"})) << c.args[1];
  }
}

// A bad path file is refused with its location, whatever the format, and nothing is written.
TEST_F(ExportCommand, ABadPathFileIsALocatedErrorAndNothingIsWritten) {
  writeFile(root_ / "bad.yaml",
            "fps: 24\nframes: 10\ncurve:\n  type: bezier\n  points: [[0,0,0],[1,0,0]]\n"
            "camera: {fovv: 50}\n");
  fs::create_directories(work_);
  for (const std::string name :
       {"cams.py", "cams.gltf", "cams.chan", "camera_path.json", "transforms.json", "sparse/"}) {
    const RunResult r =
        run({"export", (root_ / "bad.yaml").string(), "-o", (work_ / name).string()});
    EXPECT_EQ(r.status, 2) << describe(r);
    EXPECT_EQ(r.err, (root_ / "bad.yaml").string() +
                         ":6:10: error: unknown key 'fovv' in camera; did you mean 'fov'?\n");
    EXPECT_TRUE(workFiles().empty()) << name;
  }
}

// `ulimit -f`: a file larger than the limit is a write error (exit 1, "File too large"), not a
// kill, and leaves nothing: neither the file nor its temporary (for colmap, none of the three).
TEST_F(ExportCommand, AFileSizeLimitIsAWriteErrorAndLeavesNothing) {
  fs::create_directories(work_);
  for (const std::string name : {"cams.gltf", "sparse/"}) {
    std::string command = "ulimit -f 4; exec " + shellQuote(FLYPATH_BINARY) + " export " +
                          shellQuote(examplePath("orbit.yaml")) + " -o " +
                          shellQuote((work_ / name).string()) + " -q";
    const std::string err = (root_ / "io" / "limited.err").string();
    const int raw = std::system(("sh -c " + shellQuote(command) + " 2>" + shellQuote(err)).c_str());
    ASSERT_TRUE(WIFEXITED(raw)) << name;
    EXPECT_EQ(WEXITSTATUS(raw), 1) << readFile(err);
    EXPECT_NE(readFile(err).find("error: cannot write the file: File too large"), std::string::npos)
        << readFile(err);
    // colmap's folder is created before the write; nothing is in it.
    for (const auto& entry : fs::recursive_directory_iterator(work_))
      EXPECT_TRUE(entry.is_directory()) << entry.path();
  }
}

}  // namespace
