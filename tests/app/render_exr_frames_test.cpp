// End-to-end tests of the EXR frames `flypath render` writes by default: piz compressed
// (lossless: the same half pixels as zip and as uncompressed files), byte-identical whatever
// the thread count or shard, and read by a second, independent decoder (ffmpeg's own EXR
// reader, not OpenEXR) to the same floats OpenImageIO reads.

#include <cstdint>
#include <cstdio>
#include <cstring>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include "tiny_render_scene.h"

namespace {

using namespace flypath::testing;

struct ExrFrame {
  std::string compression;
  int width = 0, height = 0, channels = 0;
  std::vector<std::uint16_t> halves;  // as stored, channel-interleaved
  std::vector<float> floats;
};

ExrFrame readExr(const fs::path& file) {
  ExrFrame frame;
  auto in = OIIO::ImageInput::open(file.string());
  if (!in) return frame;
  const OIIO::ImageSpec& spec = in->spec();
  frame.compression = spec.get_string_attribute("compression");
  frame.width = spec.width;
  frame.height = spec.height;
  frame.channels = spec.nchannels;
  const size_t count = size_t(spec.width) * spec.height * spec.nchannels;
  frame.halves.resize(count);
  frame.floats.resize(count);
  in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::HALF, frame.halves.data());
  in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, frame.floats.data());
  return frame;
}

bool programOnPath(const std::string& program) {
  return std::system(("command -v " + program + " >/dev/null 2>&1").c_str()) == 0;
}

class RenderExrFrames : public TinyRenderCli {
 protected:
  RenderExrFrames() : TinyRenderCli(TinyScene{64, 36, 2, 2, 3}) {}
  void renderInto(const std::string& name, const std::vector<std::string>& extra) {
    const RunResult result = render(work_ / name, extra, "f_###.exr");
    ASSERT_EQ(result.status, 0) << describe(result);
  }
};

TEST_F(RenderExrFrames, DefaultIsPizWithTheHalvesOfZipAndOfUncompressedFrames) {
  renderInto("default", {});
  renderInto("zip", {"--exr-compression", "zip"});
  renderInto("none", {"--exr-compression", "none"});
  for (const char* name : {"f_000.exr", "f_001.exr", "f_002.exr"}) {
    const ExrFrame piz = readExr(work_ / "default" / name);
    const ExrFrame zip = readExr(work_ / "zip" / name);
    const ExrFrame none = readExr(work_ / "none" / name);
    EXPECT_EQ(piz.compression, "piz") << name;
    EXPECT_EQ(zip.compression, "zip") << name;
    EXPECT_EQ(none.compression, "none") << name;
    ASSERT_EQ(piz.channels, 4) << name;
    ASSERT_FALSE(piz.halves.empty()) << name;
    EXPECT_TRUE(piz.halves == zip.halves) << name;
    EXPECT_TRUE(piz.halves == none.halves) << name;
  }
  // The manifest records the compression (a --resume with another one is refused).
  EXPECT_NE(readFile(work_ / "default" / ".flypath-manifest.json").find("\"piz\""),
            std::string::npos);
}

TEST_F(RenderExrFrames, PizFramesAreByteIdenticalAcrossThreadsAndShards) {
  renderInto("one", {"--threads", "1"});
  renderInto("two", {"--threads", "2"});
  renderInto("shards", {"--shard", "2/2", "--threads", "2"});
  renderInto("shards", {"--shard", "1/2", "--threads", "1"});
  for (const char* name : {"f_000.exr", "f_001.exr", "f_002.exr"}) {
    const std::string one = readFile(work_ / "one" / name);
    ASSERT_FALSE(one.empty()) << name;
    EXPECT_TRUE(one == readFile(work_ / "two" / name)) << name;
    EXPECT_TRUE(one == readFile(work_ / "shards" / name)) << name;
  }
}

TEST_F(RenderExrFrames, FfmpegsOwnExrDecoderReadsThePizFrameAsOpenImageIoDoes) {
  if (!programOnPath("ffmpeg"))
    GTEST_SKIP() << "ffmpeg not installed (apt-get install ffmpeg): its EXR decoder not tried";
  renderInto("default", {"--frames", "1"});
  const fs::path frame = work_ / "default" / "f_001.exr";
  const ExrFrame oiio = readExr(frame);
  ASSERT_EQ(oiio.compression, "piz");
  ASSERT_EQ(oiio.channels, 4);
  // ffmpeg's decoder (libavcodec/exr.c) to planar float G, B, R, A.
  const fs::path raw = root_ / "frame.gbrapf32le";
  const std::string command = "ffmpeg -v error -y -i " + shellQuote(frame.string()) +
                              " -f rawvideo -pix_fmt gbrapf32le " + shellQuote(raw.string());
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  const std::string bytes = readFile(raw);
  const size_t pixels = size_t(oiio.width) * oiio.height;
  ASSERT_EQ(bytes.size(), pixels * 4 * sizeof(float));
  const int planeOfChannel[4] = {2, 0, 1, 3};  // R G B A -> planes G B R A
  size_t nonZero = 0;
  for (size_t p = 0; p < pixels; ++p)
    for (int c = 0; c < 4; ++c) {
      float decoded;
      std::memcpy(&decoded, bytes.data() + (planeOfChannel[c] * pixels + p) * sizeof(float),
                  sizeof decoded);
      const float expected = oiio.floats[p * 4 + c];
      ASSERT_EQ(decoded, expected) << "pixel " << p << " channel " << c;
      nonZero += expected != 0.0f;
    }
  EXPECT_GT(nonZero, pixels);  // a picture, not black
}

}  // namespace
