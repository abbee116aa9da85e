// End-to-end tests of `flypath render` on a tiny scene: file names follow the frame numbers,
// frames are byte-identical whatever the thread count or shard split, existing frames are
// protected, and --resume completes a sequence exactly as an uninterrupted run would.

#include <chrono>
#include <thread>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include "cli_test_support.h"

namespace {

using namespace flypath::testing;

const char* const kScene =
    R"(render: {width: 48, height: 27, spp: 2, max_bounces: 2, background: [0.5, 0.6, 0.8]}
materials:
  clay: {color: [0.8, 0.5, 0.3], roughness: 0.6}
lights:
  - {type: sun, direction: [-1, -0.5, -2], intensity: 3}
objects:
  - {type: sphere, center: [0, 0, 1], radius: 1, material: clay}
  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], size: 40}
)";

const char* const kPath = R"(fps: 10
frames: 6
curve:
  type: bezier
  points: [[-8, -6, 2], [-2, -8, 2], [4, -6, 2.5]]
camera: {look: {at: [0, 0, 1]}}
)";

class RenderCommand : public FlypathCli {
 protected:
  void SetUp() override {
    FlypathCli::SetUp();
    writeFile(root_ / "scene.yaml", kScene);
    writeFile(root_ / "path.yaml", kPath);
  }
  RunResult render(const fs::path& folder, std::vector<std::string> extra,
                   const std::string& pattern = "f_###.png") const {
    fs::create_directories(folder);
    std::vector<std::string> args = {
        "render", (root_ / "scene.yaml").string(), (root_ / "path.yaml").string(),
        "-o",     (folder / pattern).string(),     "-q"};
    args.insert(args.end(), extra.begin(), extra.end());
    return run(args);
  }
  std::map<std::string, std::string> contents(const fs::path& folder) const {
    std::map<std::string, std::string> files;
    for (const auto& entry : fs::directory_iterator(folder))
      files[entry.path().filename().string()] = readFile(entry.path());
    return files;
  }
};

TEST_F(RenderCommand, WritesOneFilePerFrameNamedByItsFrameNumber) {
  const RunResult r = render(work_, {"--frames", "1-5x2"});
  ASSERT_EQ(r.status, 0) << describe(r);
  const auto files = contents(work_);
  ASSERT_EQ(files.size(), 3u);
  for (const std::string name : {"f_001.png", "f_003.png", "f_005.png"}) {
    ASSERT_TRUE(files.count(name)) << name;
    EXPECT_EQ(files.at(name).substr(1, 3), "PNG") << name;
  }
}

TEST_F(RenderCommand, ThreadCountDoesNotChangeAByte) {
  ASSERT_EQ(render(work_ / "one", {"--threads", "1"}).status, 0);
  ASSERT_EQ(render(work_ / "two", {"--threads", "2"}).status, 0);
  EXPECT_EQ(contents(work_ / "one"), contents(work_ / "two"));
  EXPECT_EQ(contents(work_ / "one").size(), 6u);
}

// EXR headers hold no wall-clock time: the same frame rendered later, with other threads,
// is the same file.
TEST_F(RenderCommand, ExrFramesAreByteIdenticalAcrossRunsAndThreadCounts) {
  ASSERT_EQ(render(work_ / "one", {"--threads", "1", "--frames", "2-3"}, "f_###.exr").status, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));  // a later second on the clock
  ASSERT_EQ(render(work_ / "two", {"--threads", "2", "--frames", "2-3"}, "f_###.exr").status, 0);
  const auto one = contents(work_ / "one");
  EXPECT_EQ(one.size(), 2u);
  EXPECT_EQ(one, contents(work_ / "two"));
}

TEST_F(RenderCommand, ShardsTogetherEqualOneRun) {
  ASSERT_EQ(render(work_ / "all", {}).status, 0);
  for (const std::string shard : {"1/3", "2/3", "3/3"})
    ASSERT_EQ(render(work_ / "shards", {"--shard", shard}).status, 0) << shard;
  EXPECT_EQ(contents(work_ / "all"), contents(work_ / "shards"));
}

TEST_F(RenderCommand, ExistingFramesAreAnErrorWithoutResumeOrOverwrite) {
  fs::create_directories(work_);
  writeFile(work_ / "f_002.png", "mine");
  const RunResult r = render(work_, {});
  EXPECT_EQ(r.status, 2) << describe(r);
  EXPECT_NE(r.err.find("f_002.png: error: the frame file exists already"), std::string::npos)
      << r.err;
  EXPECT_EQ(readFile(work_ / "f_002.png"), "mine");
  EXPECT_EQ(contents(work_).size(), 1u);
}

TEST_F(RenderCommand, ResumeRendersTheMissingAndBrokenFramesOnly) {
  ASSERT_EQ(render(work_ / "all", {}).status, 0);
  // An interrupted run: frames 0-2 complete, frame 3 cut short, 4-5 missing.
  fs::create_directories(work_ / "resumed");
  for (const std::string name : {"f_000.png", "f_001.png", "f_002.png"})
    fs::copy_file(work_ / "all" / name, work_ / "resumed" / name);
  const std::string whole = readFile(work_ / "all" / "f_003.png");
  writeFile(work_ / "resumed" / "f_003.png", whole.substr(0, whole.size() / 2));
  const RunResult r = render(work_ / "resumed", {"--resume"});
  ASSERT_EQ(r.status, 0) << describe(r);
  EXPECT_EQ(contents(work_ / "all"), contents(work_ / "resumed"));
}

// Killed outright mid-sequence, a render leaves only complete frames under frame names; a
// --resume run then finishes the sequence exactly as an uninterrupted run would, and removes
// the killed run's temporary file.
TEST_F(RenderCommand, KilledRenderLeavesOnlyCompleteFramesAndResumeFinishesIt) {
  const std::vector<std::string> slow = {"--size", "256x144", "--spp", "24"};
  ASSERT_EQ(render(work_ / "all", slow).status, 0);
  const auto reference = contents(work_ / "all");
  ASSERT_EQ(reference.size(), 6u);

  const fs::path killed = work_ / "killed";
  fs::create_directories(killed);
  std::string command = shellQuote(FLYPATH_BINARY) + " render " +
                        shellQuote((root_ / "scene.yaml").string()) + " " +
                        shellQuote((root_ / "path.yaml").string()) + " -o " +
                        shellQuote((killed / "f_###.png").string()) + " -q";
  for (const std::string& arg : slow) command += " " + arg;
  // Kill it at about a third of the way, whatever it is doing.
  const std::string script = command + " & pid=$!; sleep 0.6; kill -9 $pid; wait $pid; true";
  ASSERT_EQ(std::system(("sh -c " + shellQuote(script)).c_str()), 0);
  size_t complete = 0;
  for (const auto& [name, bytes] : contents(killed)) {
    if (name[0] == '.') continue;  // the temporary file of the frame being written
    ASSERT_TRUE(reference.count(name)) << name;
    EXPECT_EQ(bytes, reference.at(name)) << name << " is not the complete frame";
    ++complete;
  }
  EXPECT_LT(complete, 6u) << "the render finished before it was killed; make it slower";

  const RunResult r = render(killed, [&] {
    std::vector<std::string> args = slow;
    args.push_back("--resume");
    return args;
  }());
  ASSERT_EQ(r.status, 0) << describe(r);
  EXPECT_EQ(contents(killed), reference);
}

TEST_F(RenderCommand, UnknownExtensionAndUnwritableFolderAreClearErrors) {
  const RunResult unknown = render(work_, {}, "f_###.bmpx");
  EXPECT_EQ(unknown.status, 2) << describe(unknown);
  EXPECT_NE(unknown.err.find("unknown image extension '.bmpx'; use .exr, .png, .jpg or .tif"),
            std::string::npos)
      << unknown.err;
  // A file where the folder should be: exit 1 before anything is rendered, nothing left.
  writeFile(work_ / "no", "");
  const RunResult blocked =
      run({"render", (root_ / "scene.yaml").string(), (root_ / "path.yaml").string(), "-o",
           (work_ / "no" / "f_###.png").string()});
  EXPECT_EQ(blocked.status, 1) << describe(blocked);
  EXPECT_EQ(blocked.err, (work_ / "no" / "f_000.png").string() +
                             ": error: cannot write the file: " + (work_ / "no").string() +
                             " is a file, not a folder\n");
  EXPECT_EQ(contents(work_).size(), 1u);
}

TEST_F(RenderCommand, BadOptionsExitWith2BeforeAnyWork) {
  EXPECT_EQ(render(work_, {"--frames", "0-99"}).status, 2);
  EXPECT_EQ(render(work_, {"--shard", "4/3"}).status, 2);
  EXPECT_EQ(render(work_, {"--size", "12by5"}).status, 2);
  const RunResult r = run({"render", (root_ / "scene.yaml").string(),
                           (root_ / "path.yaml").string(), "-o", (work_ / "f.png").string()});
  EXPECT_EQ(r.status, 2) << describe(r);
  EXPECT_TRUE(contents(work_).empty());
}

// The mean 8-bit value of a picture's colour channels, through OpenImageIO.
double meanValue(const fs::path& file) {
  auto in = OIIO::ImageInput::open(file.string());
  if (!in) return -1.0;
  const OIIO::ImageSpec& spec = in->spec();
  std::vector<unsigned char> pixels(size_t(spec.width) * spec.height * spec.nchannels);
  in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, pixels.data());
  double sum = 0.0;
  for (size_t k = 0; k < pixels.size(); ++k)
    if (int(k % size_t(spec.nchannels)) < 3) sum += pixels[k];
  return sum / (double(pixels.size()) * 3.0 / spec.nchannels);
}

TEST_F(RenderCommand, PngFramesAreExposedByTheScenesExposure) {
  std::string darker = kScene;
  darker.replace(darker.find("render: {"), 9, "render: {exposure: -2, ");
  writeFile(root_ / "darker.yaml", darker);
  ASSERT_EQ(render(work_ / "plain", {"--frames", "0"}).status, 0);
  fs::create_directories(work_ / "darker");
  const RunResult r =
      run({"render", (root_ / "darker.yaml").string(), (root_ / "path.yaml").string(), "-o",
           (work_ / "darker" / "f_###.png").string(), "-q", "--frames", "0"});
  ASSERT_EQ(r.status, 0) << describe(r);
  const double plain = meanValue(work_ / "plain" / "f_000.png");
  const double exposed = meanValue(work_ / "darker" / "f_000.png");
  ASSERT_GT(plain, 0.0);
  // -2 stops is a quarter of the radiance; through the filmic curve and sRGB, clearly darker
  // (before the fix the two frames were identical).
  EXPECT_LT(exposed, plain * 0.8) << "plain " << plain << ", exposed " << exposed;
}

}  // namespace

// A float EXR of `width` x `height` RGB texels `value`, with texel (badX, 0) set to `bad`.
void writeSky(const fs::path& file, int width, int height, float value, float bad = 0.0f,
              int badX = -1) {
  std::vector<float> rgb(size_t(width) * height * 3, value);
  if (badX >= 0) rgb[3 * size_t(badX)] = bad;
  auto out = OIIO::ImageOutput::create(file.string());
  ASSERT_TRUE(out);
  ASSERT_TRUE(out->open(file.string(), OIIO::ImageSpec(width, height, 3, OIIO::TypeDesc::FLOAT)));
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, rgb.data()));
  ASSERT_TRUE(out->close());
}

// With an environment map, camera rays that miss show it instead of render.background.
TEST_F(RenderCommand, EnvironmentMapIsTheBackgroundOfEveryFrame) {
  writeSky(root_ / "sky.exr", 16, 8, 0.25f);
  std::string scene = kScene;
  scene.insert(scene.find("lights:"), "environment: {file: sky.exr, intensity: 2}\n");
  writeFile(root_ / "scene.yaml", scene);
  ASSERT_EQ(render(work_, {"--frames", "0"}, "f_###.exr").status, 0);
  auto in = OIIO::ImageInput::open((work_ / "f_000.exr").string());
  ASSERT_TRUE(in);
  std::vector<float> pixels(size_t(in->spec().width) * in->spec().height * in->spec().nchannels);
  ASSERT_TRUE(in->read_image(0, 0, 0, in->spec().nchannels, OIIO::TypeDesc::FLOAT, pixels.data()));
  // The top-left pixel looks at the sky above the horizon: 0.25 x 2 (half floats: exact).
  for (int c = 0; c < 3; ++c) EXPECT_EQ(pixels[size_t(c)], 0.5f) << c;
}

TEST_F(RenderCommand, EnvironmentMapWithANanTexelExitsWith2AndWritesNothing) {
  writeSky(root_ / "sky.exr", 16, 8, 0.25f, std::nanf(""), 5);
  std::string scene = kScene;
  scene.insert(scene.find("lights:"), "environment: {file: sky.exr}\n");
  writeFile(root_ / "scene.yaml", scene);
  const RunResult r = render(work_, {});
  EXPECT_EQ(r.status, 2) << describe(r);
  EXPECT_NE(r.err.find("scene.yaml:4:21: error: environment.file '"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("has 1 value that is negative, infinite or NaN (the first in the texel "
                       "at x 5, y 0)"),
            std::string::npos)
      << r.err;
  EXPECT_TRUE(contents(work_).empty());
}
