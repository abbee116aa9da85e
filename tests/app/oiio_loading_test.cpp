// OpenImageIO is loaded only by the processes that read or write an image through it
// (image/oiio_module.h): the real binary is run with the dynamic loader reporting every file
// it loads (LD_DEBUG=files, glibc's ld.so), and its report must name libOpenImageIO, or not.
// Also the errors for a missing or broken module.

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cli_test_support.h"
#include "image/oiio_module_abi.h"
#include "tiny_render_scene.h"

namespace flypath::testing {
namespace {

class OiioLoading : public TinyRenderCli {
 protected:
  // Runs `program` (flypath by default) with `args` and the environment `variables`
  // ("NAME=value") added.
  RunResult runWith(const std::vector<std::string>& variables, const std::vector<std::string>& args,
                    const std::string& program = FLYPATH_BINARY) const {
    std::vector<std::string> prefix{"env"};
    prefix.insert(prefix.end(), variables.begin(), variables.end());
    return runProgram(prefix, program, args);
  }

  // The files the dynamic loader loaded while flypath ran `args` (its "file=NAME" lines).
  struct Loaded {
    RunResult run;
    std::vector<std::string> files;
    bool has(const std::string& part) const {
      for (const std::string& file : files)
        if (file.find(part) != std::string::npos) return true;
      return false;
    }
  };
  Loaded loadedBy(const std::vector<std::string>& args,
                  const std::string& program = FLYPATH_BINARY) const {
    Loaded loaded;
    loaded.run = runWith({"LD_DEBUG=files"}, args, program);
    for (const std::string& line : lines(loaded.run.err)) {
      const size_t at = line.find("file=");
      if (at == std::string::npos) continue;
      const size_t end = line.find_first_of(" \t[", at);
      loaded.files.push_back(line.substr(at + 5, end == std::string::npos ? end : end - at - 5));
    }
    // The report is there at all (a loader that ignored LD_DEBUG would prove nothing).
    EXPECT_TRUE(loaded.has("libc.so")) << describe(loaded.run);
    return loaded;
  }

  void expectNotLoaded(const std::vector<std::string>& args, int status) const {
    const Loaded loaded = loadedBy(args);
    EXPECT_EQ(loaded.run.status, status) << describe(loaded.run);
    EXPECT_FALSE(loaded.has("libOpenImageIO")) << describe(loaded.run);
    EXPECT_FALSE(loaded.has("flypath_oiio")) << describe(loaded.run);
    // Nor anything else OpenImageIO alone pulls in.
    EXPECT_FALSE(loaded.has("libopencv")) << describe(loaded.run);
    EXPECT_FALSE(loaded.has("libavcodec")) << describe(loaded.run);
  }

  void expectLoaded(const std::vector<std::string>& args) const {
    const Loaded loaded = loadedBy(args);
    EXPECT_EQ(loaded.run.status, 0) << describe(loaded.run);
    EXPECT_TRUE(loaded.has("flypath_oiio.so")) << describe(loaded.run);
    EXPECT_TRUE(loaded.has("libOpenImageIO.so")) << describe(loaded.run);
  }

  std::string modulePath() const { return oiioModulePath().string(); }
};

TEST_F(OiioLoading, VersionAndHelpDoNotLoadOpenImageIo) {
  expectNotLoaded({"--version"}, 0);
  expectNotLoaded({"--help"}, 0);
  expectNotLoaded({"render", "--help"}, 0);
}

TEST_F(OiioLoading, CheckAndSampleDoNotLoadOpenImageIo) {
  expectNotLoaded({"check", examplePath("waypoints.yaml")}, 0);
  expectNotLoaded({"sample", examplePath("waypoints.yaml"), "-o", (work_ / "s.csv").string()}, 0);
  EXPECT_TRUE(fs::exists(work_ / "s.csv"));
}

TEST_F(OiioLoading, PlotAndTessellateDoNotLoadOpenImageIo) {
  // Cairo writes the plot's PNG; the tessellation is OBJ.
  expectNotLoaded({"plot", pathFile().string(), "--scene", sceneFile().string(), "-o",
                   (work_ / "plot.png").string(), "-q"},
                  0);
  expectNotLoaded({"tessellate", sceneFile().string(), "-o", (work_ / "t.obj").string(), "-q"}, 0);
  // Nor with the demo scene's sky (an EXR environment map) and textures, which are never drawn.
  const std::string demo = std::string(FLYPATH_SOURCE_DIR) + "/scenes/demo.yaml";
  expectNotLoaded({"plot", examplePath("waypoints.yaml"), "--scene", demo, "-o",
                   (work_ / "demo.png").string(), "-q"},
                  0);
  expectNotLoaded({"plot", examplePath("waypoints.yaml"), "--scene", demo, "-o",
                   (work_ / "demo.html").string(), "-q"},
                  0);
}

TEST_F(OiioLoading, UsageErrorsDoNotLoadOpenImageIo) {
  expectNotLoaded({"rendr"}, 2);
  expectNotLoaded(renderArgs(work_, {"--spp", "many"}), 2);
  expectNotLoaded(renderArgs(work_, {"--resume", "--overwrite"}), 2);
  expectNotLoaded(renderArgs(work_, {"--exr-compression", "lzw"}, "f_###.exr"), 2);
  expectNotLoaded(renderArgs(work_, {}, "f_###.bmp"), 2);
  EXPECT_TRUE(workFiles().empty());
}

TEST_F(OiioLoading, BadPathErrorsDoNotLoadOpenImageIo) {
  writeFile(root_ / "bad.yaml", "fps: 24\nduration: 2\ncurve: {type: bezier, points: [[0, 0]]}\n");
  expectNotLoaded({"check", (root_ / "bad.yaml").string()}, 2);
  expectNotLoaded({"sample", (root_ / "bad.yaml").string()}, 2);
  expectNotLoaded({"render", sceneFile().string(), (root_ / "bad.yaml").string(), "-o",
                   (work_ / "f_###.png").string(), "-q"},
                  2);
  expectNotLoaded({"check", (root_ / "missing.yaml").string()}, 2);
  EXPECT_TRUE(workFiles().empty());
}

TEST_F(OiioLoading, RenderLoadsOpenImageIoToWriteFrames) {
  expectLoaded(renderArgs(work_, {"--frames", "0"}));
  EXPECT_TRUE(fs::exists(work_ / "f_000.png"));
  // EXR frames, and their AOV channels, are written by OpenEXR itself (image/exr_encoder.h).
  expectNotLoaded(renderArgs(work_ / "exr", {"--frames", "1"}, "f_###.exr"), 0);
  EXPECT_TRUE(fs::exists(work_ / "exr" / "f_001.exr"));
  expectNotLoaded(
      renderArgs(work_ / "aov", {"--frames", "1", "--aovs", "depth,normal"}, "f_###.exr"), 0);
  EXPECT_TRUE(fs::exists(work_ / "aov" / "f_001.exr"));
  // A PNG frame's AOVs are EXR files beside it, but the frame itself is OpenImageIO's.
  expectLoaded(renderArgs(work_ / "png_aov", {"--frames", "1", "--aovs", "depth"}));
  EXPECT_TRUE(fs::exists(work_ / "png_aov" / "f_001.depth.exr"));
  // A folder of other settings is refused before OpenImageIO is loaded.
  expectNotLoaded(renderArgs(work_, {"--frames", "1"}, "f_###.exr"), 2);
  // --plan renders nothing.
  expectNotLoaded(renderArgs(work_, {"--plan", "1"}), 0);
  // A video's frames are tone-mapped by flypath and piped to ffmpeg: no image file.
  if (std::system("command -v ffmpeg >/dev/null 2>&1") == 0) {
    expectNotLoaded(renderArgs(work_ / "video", {"--frames", "0-1", "--size", "48x28"}, "fly.mp4"),
                    0);
    EXPECT_TRUE(fs::exists(work_ / "video" / "fly.mp4"));
  }
}

TEST_F(OiioLoading, PreviewLoadsOpenImageIoForTexturesOnly) {
  // The contact sheet is Cairo's; the untextured scene needs no image read.
  expectNotLoaded({"preview", sceneFile().string(), pathFile().string(), "-o",
                   (work_ / "sheet.png").string(), "--count", "2", "--size", "32x18", "-q"},
                  0);
  // The scene's texture is read through OpenImageIO's TextureSystem.
  writeFile(root_ / "tex.ppm", "P3\n2 2\n255\n255 0 0 0 255 0 0 0 255 255 255 255\n");
  writeFile(root_ / "textured.yaml", R"(render: {width: 32, height: 18, spp: 1, max_bounces: 1}
materials:
  checker: {color: {texture: tex.ppm}}
lights:
  - {type: sun, direction: [-1, -0.5, -2], intensity: 3}
objects:
  - {type: sphere, center: [0, 0, 1], radius: 1, material: checker}
)");
  expectLoaded({"preview", (root_ / "textured.yaml").string(), pathFile().string(), "-o",
                (work_ / "textured.png").string(), "--count", "2", "--size", "32x18", "-q"});
}

TEST_F(OiioLoading, MissingModuleIsAnEnvironmentError) {
  const std::string missing = (root_ / "nowhere" / "flypath_oiio.so").string();
  const RunResult run = runWith({"FLYPATH_OIIO_MODULE=" + missing}, renderArgs(work_, {}));
  EXPECT_EQ(run.status, 1) << describe(run);
  EXPECT_EQ(run.err, missing +
                         ": error: cannot load flypath's OpenImageIO module (it reads and writes "
                         "the images): the file does not exist; it is built with flypath (target "
                         "flypath_oiio) and installed beside the flypath program\n")
      << describe(run);
  EXPECT_TRUE(workFiles().empty()) << "no frame, no manifest";
  // EXR frames do not need it.
  const RunResult exr = runWith({"FLYPATH_OIIO_MODULE=" + missing},
                                renderArgs(work_ / "exr", {"--frames", "0"}, "f_###.exr"));
  EXPECT_EQ(exr.status, 0) << describe(exr);
  EXPECT_TRUE(fs::exists(work_ / "exr" / "f_000.exr"));
  // Commands that need no image do not miss it.
  const RunResult check =
      runWith({"FLYPATH_OIIO_MODULE=" + missing}, {"check", pathFile().string()});
  EXPECT_EQ(check.status, 0) << describe(check);
}

TEST_F(OiioLoading, BrokenModulesAreEnvironmentErrors) {
  // Not a shared library at all: dlopen's own reason.
  const std::string text = (root_ / "flypath_oiio.so").string();
  writeFile(text, "not a library\n");
  RunResult run = runWith({"FLYPATH_OIIO_MODULE=" + text}, renderArgs(work_, {}));
  EXPECT_EQ(run.status, 1) << describe(run);
  EXPECT_EQ(run.err.rfind(text +
                              ": error: cannot load flypath's OpenImageIO module (it reads and "
                              "writes the images): " +
                              text + ": ",
                          0),
            0u)
      << describe(run);
  EXPECT_EQ(lines(run.err).size(), 1u) << describe(run);
  // A shared library, but not flypath's module.
  const std::string other = "/lib/x86_64-linux-gnu/libz.so.1";
  if (fs::exists(other)) {
    run = runWith({"FLYPATH_OIIO_MODULE=" + other}, renderArgs(work_, {}));
    EXPECT_EQ(run.status, 1) << describe(run);
    EXPECT_EQ(run.err, other +
                           ": error: cannot load flypath's OpenImageIO module (it reads and "
                           "writes the images): the file has no flypath_oiio_module function, so "
                           "it is not flypath's module\n")
        << describe(run);
  }
  EXPECT_TRUE(workFiles().empty());
}

TEST_F(OiioLoading, ModuleOfAnotherAbiVersionIsRefusedNamingBothVersions) {
  // A newer flypath's module (tests/image/other_abi_module.cpp), which says its version.
  const std::string ours = std::to_string(FLYPATH_OIIO_ABI_VERSION);
  const std::string newer = FLYPATH_NEWER_OIIO_MODULE;
  RunResult run = runWith({"FLYPATH_OIIO_MODULE=" + newer}, renderArgs(work_, {}));
  EXPECT_EQ(run.status, 1) << describe(run);
  EXPECT_EQ(run.err, newer +
                         ": error: cannot load flypath's OpenImageIO module (it reads and writes "
                         "the images): the module is of another flypath: its table is version " +
                         std::to_string(FLYPATH_OIIO_ABI_VERSION + 1) +
                         ", this flypath's is version " + ours +
                         "; install the flypath_oiio.so built with this flypath\n")
      << describe(run);
  EXPECT_TRUE(workFiles().empty()) << "no frame, no manifest";
  // An older one, from before modules said their version: ours is named, and what is missing.
  const std::string older = FLYPATH_UNVERSIONED_OIIO_MODULE;
  run = runWith({"FLYPATH_OIIO_MODULE=" + older}, renderArgs(work_, {"--frames", "1"}));
  EXPECT_EQ(run.status, 1) << describe(run);
  EXPECT_EQ(run.err, older +
                         ": error: cannot load flypath's OpenImageIO module (it reads and writes "
                         "the images): the module is of another, older flypath: it has no table "
                         "of version " +
                         ours +
                         " and does not say which it has; install the flypath_oiio.so built "
                         "with this flypath\n")
      << describe(run);
  EXPECT_TRUE(workFiles().empty()) << "no frame, no manifest";
  // This flypath's own module says this flypath's version (and so is loaded: the render works).
  run = runWith({"FLYPATH_OIIO_MODULE=" + modulePath()}, renderArgs(work_, {"--frames", "0"}));
  EXPECT_EQ(run.status, 0) << describe(run);
  EXPECT_TRUE(fs::exists(work_ / "f_000.png"));
}

TEST_F(OiioLoading, ModuleBesideTheProgramComesFirst) {
  // A copy of flypath in another folder: with nothing beside it, the build tree's module.
  const fs::path installed = root_ / "bin";
  fs::create_directories(installed);
  fs::copy_file(FLYPATH_BINARY, installed / "flypath");
  Loaded loaded = loadedBy(renderArgs(work_, {"--frames", "0"}), (installed / "flypath").string());
  EXPECT_EQ(loaded.run.status, 0) << describe(loaded.run);
  EXPECT_TRUE(loaded.has(modulePath())) << describe(loaded.run);
  // The module beside it is the one loaded ...
  fs::copy_file(modulePath(), installed / "flypath_oiio.so");
  loaded = loadedBy(renderArgs(work_, {"--frames", "1"}), (installed / "flypath").string());
  EXPECT_EQ(loaded.run.status, 0) << describe(loaded.run);
  EXPECT_TRUE(loaded.has((installed / "flypath_oiio.so").string())) << describe(loaded.run);
  EXPECT_FALSE(loaded.has(modulePath())) << describe(loaded.run);
  // ... and a broken one there is an error naming it, not a silent fall-back.
  fs::remove(installed / "flypath_oiio.so");
  writeFile(installed / "flypath_oiio.so", "");
  const RunResult run =
      runWith({}, renderArgs(work_, {"--frames", "2"}), (installed / "flypath").string());
  EXPECT_EQ(run.status, 1) << describe(run);
  EXPECT_EQ(run.err.rfind((installed / "flypath_oiio.so").string() + ": error: cannot load", 0), 0u)
      << describe(run);
  EXPECT_FALSE(fs::exists(work_ / "f_002.png"));
}

}  // namespace
}  // namespace flypath::testing
