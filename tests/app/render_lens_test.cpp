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
                       ":7:88: error: camera.aperture -0.5 is negative; the aperture is the lens "
                       "radius in scene units, >= 0 (0: a pinhole camera, everything sharp)\n")
      << describe(r);
  EXPECT_FALSE(fs::exists(work_ / "out"));

  writeVariant(", shutter: 2", "");
  r = render(root_ / "scene.yaml", root_ / "path.yaml", work_ / "out");
  EXPECT_EQ(r.status, 2) << describe(r);
  EXPECT_EQ(r.err, (root_ / "scene.yaml").string() +
                       ":3:103: error: render.shutter 2 is out of range; the shutter is open a "
                       "fraction of the frame interval, from 0 (no motion blur) to 1\n")
      << describe(r);
  EXPECT_FALSE(fs::exists(work_ / "out"));
}

}  // namespace
