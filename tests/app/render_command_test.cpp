// End-to-end tests of `flypath render` on a tiny scene: file names follow the frame numbers,
// frames are byte-identical whatever the thread count or shard split, existing frames are
// protected, and --resume completes a sequence exactly as an uninterrupted run would.

#include <chrono>
#include <thread>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include "cli_test_support.h"
#include "support/gltf_quad.h"
#include "tiny_render_scene.h"

namespace {

using namespace flypath::testing;

const std::string kScene = tinySceneYaml({});

class RenderCommand : public TinyRenderCli {
 protected:
  // The folder's files but its .flypath-manifest.json (render_faults_test.cpp tests that).
  std::map<std::string, std::string> contents(const fs::path& folder) const {
    std::map<std::string, std::string> files;
    for (const auto& entry : fs::directory_iterator(folder))
      if (entry.path().filename() != ".flypath-manifest.json")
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

// Embree's SSE4.2 and AVX2 kernels differ in the last bits of t, u, v and Ng; flypath
// recomputes each triangle hit (render/triangle_hit.h), so frames of tessellated surfaces
// differ only where the kernels pick different triangles of a shared edge. On the demo scene
// at 160x90 (7 frames of the waypoint path) Embree's own hits made 49 of 100,800 pixels
// differ (0.05 %; 752 of 748,800 at 320x180); recomputed, none here (18 of 748,800 at
// 320x180), so the bound below is 0.01 %.
TEST_F(RenderCommand, EmbreeKernelsAgreeOnTrianglesButForSharedEdges) {
  std::vector<std::vector<float>> frames[2];
  const char* isas[2] = {"sse4.2", "avx2"};
  for (int k = 0; k < 2; ++k) {
    const fs::path folder = work_ / isas[k];
    const RunResult r = run({"render", std::string(FLYPATH_SOURCE_DIR) + "/scenes/demo.yaml",
                             std::string(FLYPATH_SOURCE_DIR) + "/paths/waypoints.yaml", "-o",
                             (folder / "f_###.exr").string(), "-q", "--frames", "0-228x38",
                             "--size", "160x90", "--spp", "2", "--isa", isas[k]});
    if (r.status != 0 && r.err.find("cannot use the") != std::string::npos)
      GTEST_SKIP() << "this CPU has no " << isas[k] << " kernels: " << r.err;
    ASSERT_EQ(r.status, 0) << describe(r);
    for (const auto& entry : fs::directory_iterator(folder)) {
      if (entry.path().extension() != ".exr") continue;
      auto in = OIIO::ImageInput::open(entry.path().string());
      ASSERT_TRUE(in) << entry.path();
      std::vector<float> pixels(size_t(in->spec().image_pixels()) * in->spec().nchannels);
      in->read_image(0, 0, 0, in->spec().nchannels, OIIO::TypeDesc::FLOAT, pixels.data());
      frames[k].push_back(std::move(pixels));
    }
  }
  ASSERT_EQ(frames[0].size(), 7u);
  ASSERT_EQ(frames[1].size(), 7u);
  size_t differing = 0, pixels = 0;
  for (size_t f = 0; f < frames[0].size(); ++f)
    for (size_t p = 0; p < frames[0][f].size(); p += 4, ++pixels)
      for (size_t c = 0; c < 4; ++c)
        if (frames[0][f][p + c] != frames[1][f][p + c]) {
          ++differing;
          break;
        }
  std::printf("sse4.2 vs avx2: %zu of %zu pixels differ\n", differing, pixels);
  EXPECT_LE(double(differing), 1e-4 * double(pixels));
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

// --- Textured glTF scenes ---------------------------------------------------------------

// A 64 x 64 sRGB PNG in four quadrants: red top-left, green top-right, blue bottom-left,
// 8-bit grey `grey` bottom-right.
void writeQuadrants(const fs::path& file, unsigned char grey) {
  std::vector<unsigned char> rgb;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      const bool right = x >= 32, bottom = y >= 32;
      unsigned char c[3] = {0, 0, 0};
      if (!right && !bottom) c[0] = 255;
      if (right && !bottom) c[1] = 255;
      if (!right && bottom) c[2] = 255;
      if (right && bottom) c[0] = c[1] = c[2] = grey;
      rgb.insert(rgb.end(), c, c + 3);
    }
  auto out = OIIO::ImageOutput::create(file.string());
  ASSERT_TRUE(out);
  ASSERT_TRUE(out->open(file.string(), OIIO::ImageSpec(64, 64, 3, OIIO::TypeDesc::UINT8)));
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, rgb.data()));
  ASSERT_TRUE(out->close());
}

std::vector<float> readExr(const fs::path& file, int& width, int& channels) {
  auto in = OIIO::ImageInput::open(file.string());
  if (!in) return {};
  width = in->spec().width;
  channels = in->spec().nchannels;
  std::vector<float> pixels(size_t(width) * in->spec().height * channels);
  in->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, pixels.data());
  return pixels;
}

// The glTF quad, turned z-up (y_up_to_z_up), faces the camera on -y: the picture appears
// upright, each quadrant where the pinhole puts it, in the texture's colours decoded from
// sRGB (albedo x the uniform sky's radiance 1, with max_bounces 0: exactly the albedo on
// average).
TEST_F(RenderCommand, TexturedGltfQuadShowsItsTextureWhereThePinholePutsIt) {
  writeQuadrants(root_ / "quadrants.png", 128);
  const float factor[4] = {1, 1, 1, 1};
  writeGltfQuad(root_ / "quad.gltf", "quadrants.png", factor);
  writeFile(root_ / "scene.yaml",
            "render: {width: 32, height: 32, spp: 64, max_bounces: 0}\n"
            "environment: {color: [1, 1, 1]}\n"
            "objects:\n  - {type: mesh, file: quad.gltf, y_up_to_z_up: true}\n");
  writeFile(root_ / "path.yaml",
            "fps: 10\nframes: 2\ncurve: {type: bezier, points: [[-0.001, -3, 0], [0.001, -3, "
            "0]]}\ncamera: {look: {at: [0, 0, 0]}, fov: 50}\n");
  const RunResult r = render(work_, {"--frames", "0"}, "f_###.exr");
  ASSERT_EQ(r.status, 0) << describe(r);
  int width = 0, channels = 0;
  const std::vector<float> pixels = readExr(work_ / "f_000.exr", width, channels);
  ASSERT_EQ(width, 32);
  // The quad spans +-1 at distance 3 with a 50-degree field: pixels 16 +- 16 / (3 tan 25).
  const double halfQuad = 16.0 / (3.0 * std::tan(25.0 * 3.14159265358979 / 180.0));
  const auto mean = [&](int quadrantX, int quadrantY, int c) {
    double sum = 0.0;
    int n = 0;
    for (int y = 0; y < 32; ++y)
      for (int x = 0; x < 32; ++x) {
        const double fx = (x + 0.5 - 16.0) / halfQuad, fy = (y + 0.5 - 16.0) / halfQuad;
        // Well inside the quadrant (a texel and a pixel from its edges).
        const bool inX = quadrantX == 0 ? (fx > -0.85 && fx < -0.15) : (fx > 0.15 && fx < 0.85);
        const bool inY = quadrantY == 0 ? (fy > -0.85 && fy < -0.15) : (fy > 0.15 && fy < 0.85);
        if (!inX || !inY) continue;
        sum += pixels[(size_t(y) * 32 + x) * channels + c];
        ++n;
      }
    return n > 0 ? sum / n : -1.0;
  };
  // Red top-left, green top-right, blue bottom-left: the other channels exactly 0.
  const int expectedChannel[2][2] = {{0, 1}, {2, -1}};
  for (int qy = 0; qy < 2; ++qy)
    for (int qx = 0; qx < 2; ++qx) {
      const int lit = expectedChannel[qy][qx];
      for (int c = 0; c < 3; ++c) {
        const double m = mean(qx, qy, c);
        if (lit < 0) {
          // sRGB 128 decodes to 0.2158605.
          EXPECT_NEAR(m, 0.2158605, 0.04 * 0.2158605) << "grey quadrant c=" << c;
        } else if (c == lit) {
          EXPECT_NEAR(m, 1.0, 0.1) << "qx=" << qx << " qy=" << qy << " c=" << c;
        } else {
          EXPECT_EQ(m, 0.0) << "qx=" << qx << " qy=" << qy << " c=" << c;
        }
      }
    }
}

TEST_F(RenderCommand, MissingGltfTextureExitsWith2AndWritesNothing) {
  const float factor[4] = {1, 1, 1, 1};
  writeGltfQuad(root_ / "quad.gltf", "nowhere.png", factor);
  writeFile(root_ / "scene.yaml", "objects:\n  - {type: mesh, file: quad.gltf}\n");
  const RunResult r = render(work_, {});
  EXPECT_EQ(r.status, 2) << describe(r);
  EXPECT_NE(r.err.find("scene.yaml:2:5: error: the mesh file '"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("names the texture 'nowhere.png', which does not exist"), std::string::npos)
      << r.err;
  EXPECT_TRUE(contents(work_).empty());
}

// Every feature of issue 11 that has landed at once (an environment map with a bright sun
// texel, a textured glTF mesh): threads 1 and 2, and two shards, give byte-identical frames.
TEST_F(RenderCommand, EnvironmentAndTexturesAreByteIdenticalAcrossThreadsAndShards) {
  writeQuadrants(root_ / "quadrants.png", 200);
  const float factor[4] = {0.9f, 0.8f, 0.7f, 1.0f};
  writeGltfQuad(root_ / "quad.gltf", "quadrants.png", factor, 0.0, 0.4);
  writeSky(root_ / "sky.exr", 32, 16, 0.3f, 500.0f, 9);
  writeFile(root_ / "scene.yaml",
            "render: {width: 40, height: 24, spp: 4, max_bounces: 3}\n"
            "environment: {file: sky.exr, rotation: 30}\n"
            "objects:\n  - {type: mesh, file: quad.gltf, y_up_to_z_up: true}\n"
            "  - {type: sphere, center: [0.5, -0.6, 0], radius: 0.3}\n");
  ASSERT_EQ(render(work_ / "one", {"--threads", "1"}, "f_###.exr").status, 0);
  ASSERT_EQ(render(work_ / "two", {"--threads", "2"}, "f_###.exr").status, 0);
  ASSERT_EQ(render(work_ / "shards", {"--shard", "1/2"}, "f_###.exr").status, 0);
  ASSERT_EQ(render(work_ / "shards", {"--shard", "2/2"}, "f_###.exr").status, 0);
  const auto one = contents(work_ / "one");
  EXPECT_EQ(one.size(), 6u);
  EXPECT_EQ(one, contents(work_ / "two"));
  EXPECT_EQ(one, contents(work_ / "shards"));
}

}  // namespace
