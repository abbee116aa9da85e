// End-to-end tests of depth of field (camera.aperture, camera.focus) and camera motion blur
// (render.shutter) through the real `flypath render`: a closed shutter and a pinhole give
// exactly the frames flypath rendered before either existed, the lens and the shutter are
// byte-identical whatever the threads or shards, and bad values are located errors (exit 2)
// that write nothing.

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include "cli_test_support.h"

namespace {

using namespace flypath::testing;

const fs::path kData = fs::path(FLYPATH_SOURCE_DIR) / "tests/app/data/pre_lens";

// The pixels of an EXR frame exactly as stored (half floats, as raw bits), and its channels.
std::vector<std::uint16_t> exrPixels(const fs::path& file, int* channels = nullptr) {
  auto in = OIIO::ImageInput::open(file.string());
  if (!in) return {};
  const OIIO::ImageSpec& spec = in->spec();
  if (channels) *channels = spec.nchannels;
  std::vector<std::uint16_t> pixels(size_t(spec.width) * spec.height * spec.nchannels);
  in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::HALF, pixels.data());
  return pixels;
}

class RenderLens : public FlypathCli {
 protected:
  RunResult render(const fs::path& scene, const fs::path& path, const fs::path& folder,
                   std::vector<std::string> extra = {}) const {
    std::vector<std::string> args = {
        "render", scene.string(), path.string(), "-o", (folder / "f_###.exr").string(), "-q"};
    args.insert(args.end(), extra.begin(), extra.end());
    return run(args);
  }
  std::map<std::string, std::string> contents(const fs::path& folder) const {
    std::map<std::string, std::string> files;
    for (const auto& entry : fs::directory_iterator(folder))
      if (entry.path().filename() != ".flypath-manifest.json")
        files[entry.path().filename().string()] = readFile(entry.path());
    return files;
  }
  // The reference scene and path with lines added to their render: and camera: sections.
  void writeVariant(const std::string& renderLine, const std::string& cameraLine) const {
    std::string scene = readFile(kData / "scene.yaml");
    std::string path = readFile(kData / "path.yaml");
    scene.replace(scene.find("seed: 3}"), 8, "seed: 3" + renderLine + "}");
    path.replace(path.find("look: {at: [0, 0, 1]}}"), 22,
                 "look: {at: [0, 0, 1]}" + cameraLine + "}");
    writeFile(root_ / "scene.yaml", scene);
    writeFile(root_ / "path.yaml", path);
  }
};

TEST_F(RenderLens, ShutterZeroAndPinholeFramesAreTodaysByteForByte) {
  // As the files are, and with shutter 0 and aperture 0 written out.
  ASSERT_EQ(render(kData / "scene.yaml", kData / "path.yaml", work_ / "plain").status, 0);
  writeVariant(", shutter: 0", ", aperture: 0, focus: 4");
  ASSERT_EQ(render(root_ / "scene.yaml", root_ / "path.yaml", work_ / "explicit").status, 0);
  for (int f = 0; f < 6; ++f) {
    const std::string name = "f_00" + std::to_string(f) + ".exr";
    const std::vector<std::uint16_t> reference = exrPixels(kData / name);
    ASSERT_FALSE(reference.empty()) << name;
    EXPECT_TRUE(exrPixels(work_ / "plain" / name) == reference) << name;
    EXPECT_TRUE(exrPixels(work_ / "explicit" / name) == reference) << name;
  }
}

TEST_F(RenderLens, LensAndShutterChangeTheFramesAndAreByteIdenticalAcrossThreadsAndShards) {
  writeVariant(", shutter: 0.5", ", aperture: 0.15");
  ASSERT_EQ(
      render(root_ / "scene.yaml", root_ / "path.yaml", work_ / "one", {"--threads", "1"}).status,
      0);
  ASSERT_EQ(
      render(root_ / "scene.yaml", root_ / "path.yaml", work_ / "two", {"--threads", "2"}).status,
      0);
  for (const char* shard : {"2/2", "1/2"})
    ASSERT_EQ(
        render(root_ / "scene.yaml", root_ / "path.yaml", work_ / "shards", {"--shard", shard})
            .status,
        0);
  const auto one = contents(work_ / "one");
  EXPECT_EQ(one.size(), 6u);
  EXPECT_EQ(one, contents(work_ / "two"));
  EXPECT_EQ(one, contents(work_ / "shards"));
  EXPECT_NE(exrPixels(work_ / "one" / "f_003.exr"), exrPixels(kData / "f_003.exr"));
  // The manifest records the shutter (the lens is in the path file's fingerprint).
  EXPECT_NE(readFile(work_ / "one" / ".flypath-manifest.json").find("\"shutter\": \"0.5\""),
            std::string::npos)
      << readFile(work_ / "one" / ".flypath-manifest.json");
}

TEST_F(RenderLens, BadApertureAndShutterExitWith2AndWriteNothing) {
  writeVariant("", ", aperture: -0.5");
  RunResult r = render(root_ / "scene.yaml", root_ / "path.yaml", work_ / "out");
  EXPECT_EQ(r.status, 2) << describe(r);
  EXPECT_EQ(r.err, (root_ / "path.yaml").string() +
                       ":7:96: error: camera.aperture -0.5 is negative; the aperture is the lens "
                       "radius in scene units, >= 0 (0: a pinhole camera, everything sharp)\n")
      << describe(r);
  EXPECT_FALSE(fs::exists(work_ / "out"));

  writeVariant(", shutter: 2", "");
  r = render(root_ / "scene.yaml", root_ / "path.yaml", work_ / "out");
  EXPECT_EQ(r.status, 2) << describe(r);
  EXPECT_EQ(r.err, (root_ / "scene.yaml").string() +
                       ":3:104: error: render.shutter 2 is out of range; the shutter is open a "
                       "fraction of the frame interval, from 0 (no motion blur) to 1\n")
      << describe(r);
  EXPECT_FALSE(fs::exists(work_ / "out"));
}

// The channels of an EXR file by name, as floats.
std::map<std::string, std::vector<float>> exrChannels(const fs::path& file) {
  std::map<std::string, std::vector<float>> channels;
  auto in = OIIO::ImageInput::open(file.string());
  if (!in) return channels;
  const OIIO::ImageSpec& spec = in->spec();
  std::vector<float> pixels(size_t(spec.width) * spec.height * spec.nchannels);
  in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, pixels.data());
  for (int c = 0; c < spec.nchannels; ++c) {
    std::vector<float>& values = channels[spec.channelnames[size_t(c)]];
    for (size_t p = 0; p < size_t(spec.width) * spec.height; ++p)
      values.push_back(pixels[p * spec.nchannels + c]);
  }
  return channels;
}

// A wall across x = 10 facing a camera that flies toward it along +x, 1 unit a frame.
const char* const kWallScene =
    R"(render: {width: 32, height: 18, spp: 4, max_bounces: 1, background: [0.5, 0.6, 0.8]}
materials:
  paint: {color: [0.25, 0.5, 0.75], roughness: 0.8}
lights:
  - {type: sun, direction: [1, 0.2, -0.5], intensity: 3}
objects:
  - {type: plane, point: [10, 0, 1], normal: [-1, 0, 0], size: 100, material: paint}
)";
const char* const kWallPath = R"(fps: 1
frames: 3
curve: {type: bezier, points: [[0, 0, 1], [2, 0, 1]]}
camera: {fov: 40}
)";

TEST_F(RenderLens, AovsInExrChannelsHoldDepthNormalAndAlbedoOfTheFirstHit) {
  writeFile(root_ / "scene.yaml", kWallScene);
  writeFile(root_ / "path.yaml", kWallPath);
  const RunResult r =
      render(root_ / "scene.yaml", root_ / "path.yaml", work_, {"--aovs", "depth,normal,albedo"});
  ASSERT_EQ(r.status, 0) << describe(r);
  for (int f = 0; f < 3; ++f) {
    const fs::path file = work_ / ("f_00" + std::to_string(f) + ".exr");
    const auto channels = exrChannels(file);
    for (const char* name :
         {"R", "G", "B", "A", "Z", "N.X", "N.Y", "N.Z", "albedo.R", "albedo.G", "albedo.B"})
      ASSERT_EQ(channels.count(name), 1u) << name << " in " << file;
    const float depth = 10.0f - float(f);
    for (size_t p = 0; p < channels.at("Z").size(); ++p) {
      ASSERT_NEAR(channels.at("Z")[p], depth, 4e-6f * depth) << "frame " << f << " pixel " << p;
      ASSERT_EQ(channels.at("N.X")[p], -1.0f) << p;
      ASSERT_EQ(channels.at("N.Y")[p], 0.0f) << p;
      ASSERT_EQ(channels.at("N.Z")[p], 0.0f) << p;
      ASSERT_EQ(channels.at("albedo.R")[p], 0.25f) << p;
      ASSERT_EQ(channels.at("albedo.G")[p], 0.5f) << p;
      ASSERT_EQ(channels.at("albedo.B")[p], 0.75f) << p;
    }
  }
}

TEST_F(RenderLens, AovsOfPngFramesGoToExrFilesBesideThem) {
  writeFile(root_ / "scene.yaml", kWallScene);
  writeFile(root_ / "path.yaml", kWallPath);
  std::vector<std::string> args = {"render",
                                   (root_ / "scene.yaml").string(),
                                   (root_ / "path.yaml").string(),
                                   "-o",
                                   (work_ / "f_###.png").string(),
                                   "-q",
                                   "--aovs",
                                   "albedo,depth"};
  RunResult r = run(args);
  ASSERT_EQ(r.status, 0) << describe(r);
  std::set<std::string> expected = {".flypath-manifest.json"};
  for (int f = 0; f < 3; ++f)
    for (const char* suffix : {".png", ".depth.exr", ".albedo.exr"})
      expected.insert("f_00" + std::to_string(f) + suffix);
  EXPECT_EQ(workFiles(), expected);
  const auto depth = exrChannels(work_ / "f_001.depth.exr");
  ASSERT_EQ(depth.size(), 1u);
  EXPECT_NEAR(depth.at("Z")[17], 9.0f, 4e-5f);
  const auto albedo = exrChannels(work_ / "f_001.albedo.exr");
  ASSERT_EQ(albedo.size(), 3u);
  EXPECT_EQ(albedo.at("albedo.B")[5], 0.75f);
  // --resume re-renders a frame whose AOV file is missing, and only that one.
  fs::remove(work_ / "f_002.depth.exr");
  const std::string before = readFile(work_ / "f_000.png");
  args.push_back("--resume");
  r = run(args);
  ASSERT_EQ(r.status, 0) << describe(r);
  EXPECT_EQ(workFiles(), expected);
  EXPECT_EQ(readFile(work_ / "f_000.png"), before);
}

TEST_F(RenderLens, LensShutterAndAovsAreByteIdenticalAcrossThreadsAndShards) {
  writeVariant(", shutter: 0.75", ", aperture: 0.2");
  const std::vector<std::string> aovs = {"--aovs", "depth,normal,albedo"};
  const auto with = [&](std::vector<std::string> extra) {
    extra.insert(extra.end(), aovs.begin(), aovs.end());
    return extra;
  };
  ASSERT_EQ(
      render(root_ / "scene.yaml", root_ / "path.yaml", work_ / "one", with({"--threads", "1"}))
          .status,
      0);
  ASSERT_EQ(
      render(root_ / "scene.yaml", root_ / "path.yaml", work_ / "two", with({"--threads", "2"}))
          .status,
      0);
  for (const char* shard : {"1/3", "3/3", "2/3"})
    ASSERT_EQ(render(root_ / "scene.yaml", root_ / "path.yaml", work_ / "shards",
                     with({"--shard", shard}))
                  .status,
              0);
  const auto one = contents(work_ / "one");
  EXPECT_EQ(one.size(), 6u);
  EXPECT_EQ(one, contents(work_ / "two"));
  EXPECT_EQ(one, contents(work_ / "shards"));
  EXPECT_EQ(exrChannels(work_ / "one" / "f_002.exr").count("Z"), 1u);
}

TEST_F(RenderLens, UnknownAovExitsWith2AndWritesNothing) {
  const RunResult r =
      render(kData / "scene.yaml", kData / "path.yaml", work_ / "out", {"--aovs", "depth,speed"});
  EXPECT_EQ(r.status, 2) << describe(r);
  EXPECT_EQ(r.err,
            "--aovs: error: unknown AOV 'speed'; the AOVs are depth, normal and albedo, "
            "separated by commas (--aovs depth,normal,albedo)\n");
  EXPECT_FALSE(fs::exists(work_ / "out"));
  const RunResult empty =
      render(kData / "scene.yaml", kData / "path.yaml", work_ / "out", {"--aovs", "depth,"});
  EXPECT_EQ(empty.status, 2) << describe(empty);
  EXPECT_EQ(empty.err,
            "--aovs: error: an empty AOV name in 'depth,'; the AOVs are depth, normal and "
            "albedo, separated by commas (--aovs depth,normal,albedo)\n");
  EXPECT_FALSE(fs::exists(work_ / "out"));
}

}  // namespace
