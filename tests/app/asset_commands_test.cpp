// `flypath sky` and `flypath texture`: the sky follows the environment map convention (the
// sun's glow where the README's mapping puts the sun), textures hold their pattern's exact
// values and tile, the demo's committed sky and textures are what the commands write, and
// bad requests are errors (exit 2) that write nothing.

#include <cmath>
#include <numbers>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include "cli_test_support.h"

namespace {

using namespace flypath::testing;

struct Picture {
  int width = 0, height = 0, channels = 0;
  std::vector<float> pixels;
  const float* at(int x, int y) const { return &pixels[(size_t(y) * width + x) * channels]; }
};

Picture readPicture(const fs::path& file) {
  Picture picture;
  auto in = OIIO::ImageInput::open(file.string());
  if (!in) return picture;
  const OIIO::ImageSpec& spec = in->spec();
  picture.width = spec.width;
  picture.height = spec.height;
  picture.channels = spec.nchannels;
  picture.pixels.resize(size_t(spec.width) * spec.height * spec.nchannels);
  in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, picture.pixels.data());
  return picture;
}

TEST_F(FlypathCli, SkyPutsTheSunsGlowWhereTheMappingPutsTheSun) {
  const fs::path sky = work_ / "sky.exr";
  const RunResult r = run(
      {"sky", "-o", sky.string(), "--width", "72", "--sun-elevation", "30", "--sun-azimuth", "90"});
  ASSERT_EQ(r.status, 0) << describe(r);
  EXPECT_NE(r.out.find("{type: sun, direction: [0, -0.866, -0.5]}"), std::string::npos) << r.out;
  const Picture p = readPicture(sky);
  ASSERT_EQ(p.width, 72);
  ASSERT_EQ(p.height, 36);
  int bestX = 0, bestY = 0;
  for (int y = 0; y < p.height; ++y)
    for (int x = 0; x < p.width; ++x)
      if (p.at(x, y)[0] > p.at(bestX, bestY)[0]) bestX = x, bestY = y;
  // Azimuth 90 (+y): u = 0.5 - 90/360 = 0.25, column 18 of 72 (texel 17 or 18); elevation 30:
  // v = 60/180, row 12 of 36 (texel 11 or 12).
  EXPECT_GE(bestX, 17);
  EXPECT_LE(bestX, 18);
  EXPECT_GE(bestY, 11);
  EXPECT_LE(bestY, 12);
}

TEST_F(FlypathCli, SkyWithoutGlowIsTheGradientOfTheReadme) {
  // --glow 0 leaves the gradient: above the horizon zenith + (horizon - zenith) (1 - sin h)^4,
  // below it ground + (horizon - ground) 0.6 exp(12 sin h), h the elevation of the texel's
  // centre (row y of H: polar angle pi (y + 0.5) / H).
  const fs::path sky = work_ / "sky.exr";
  const RunResult r =
      run({"sky", "-o", sky.string(), "--width", "64", "--glow", "0", "--zenith", "0.1,0.2,0.8",
           "--horizon", "0.6,0.7,0.9", "--ground", "0.2,0.15,0.1", "-q"});
  ASSERT_EQ(r.status, 0) << describe(r);
  const Picture p = readPicture(sky);
  ASSERT_EQ(p.height, 32);
  const double zenith[3] = {0.1, 0.2, 0.8}, horizon[3] = {0.6, 0.7, 0.9},
               ground[3] = {0.2, 0.15, 0.1};
  for (int y : {0, 5, 15, 16, 20, 31})
    for (int x : {0, 17, 63}) {
      const double sinH = std::cos(std::numbers::pi * (y + 0.5) / 32);
      for (int c = 0; c < 3; ++c) {
        const double expected =
            sinH >= 0 ? zenith[c] + (horizon[c] - zenith[c]) * std::pow(1 - sinH, 4.0)
                      : ground[c] + (horizon[c] - ground[c]) * 0.6 * std::exp(12 * sinH);
        EXPECT_NEAR(p.at(x, y)[c], expected, 2e-3 * expected) << x << "," << y << " channel " << c;
      }
    }
}

TEST_F(FlypathCli, CheckerTextureHoldsItsExactColoursAndTiles) {
  const fs::path file = work_ / "checker.png";
  const RunResult r = run({"texture", "checker", "-o", file.string(), "--size", "16", "--cells",
                           "2", "--color-a", "1,1,1", "--color-b", "0.5,0.25,0"});
  ASSERT_EQ(r.status, 0) << describe(r);
  const Picture p = readPicture(file);
  ASSERT_EQ(p.width, 16);
  ASSERT_EQ(p.channels, 3);
  EXPECT_EQ(p.at(0, 0)[0], 1.0f);
  EXPECT_EQ(p.at(7, 7)[2], 1.0f);
  // sRGB 8-bit of linear 0.5 and 0.25: round(255 * encode(v)).
  EXPECT_EQ(std::lround(p.at(8, 0)[0] * 255), 188);
  EXPECT_EQ(std::lround(p.at(8, 0)[1] * 255), 137);
  EXPECT_EQ(p.at(8, 0)[2], 0.0f);
  EXPECT_EQ(p.at(8, 8)[0], 1.0f);
}

TEST_F(FlypathCli, GrassTextureTiles) {
  const fs::path file = work_ / "grass.png";
  ASSERT_EQ(run({"texture", "grass", "-o", file.string(), "--size", "64", "--cells", "4"}).status,
            0);
  const Picture p = readPicture(file);
  // Across the seam the noise steps no more than across any other pixel boundary.
  double seam = 0.0, inside = 0.0;
  for (int y = 0; y < p.height; ++y) {
    seam = std::max(seam, double(std::abs(p.at(0, y)[1] - p.at(63, y)[1])));
    for (int x = 1; x < p.width; ++x)
      inside = std::max(inside, double(std::abs(p.at(x, y)[1] - p.at(x - 1, y)[1])));
  }
  EXPECT_LE(seam, inside);
}

TEST_F(FlypathCli, DemoSkyAndTexturesAreWhatFlypathWrites) {
  // tools/demo_assets.sh with this build's flypath, into a temporary folder: the committed
  // files are exactly what it writes.
  const fs::path source = FLYPATH_SOURCE_DIR;
  const std::string command = "FLYPATH=" + shellQuote(FLYPATH_BINARY) + " " +
                              shellQuote((source / "tools" / "demo_assets.sh").string()) + " " +
                              shellQuote(work_.string());
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  EXPECT_EQ(readFile(work_ / "sky.exr"), readFile(source / "scenes" / "sky.exr"));
  for (const char* name : {"grass.png", "checker.png", "stripes.png"})
    EXPECT_EQ(readFile(work_ / "textures" / name), readFile(source / "scenes" / "textures" / name))
        << name;
}

TEST_F(FlypathCli, BadSkyAndTextureRequestsExitWith2AndWriteNothing) {
  RunResult r = run({"sky", "-o", (work_ / "sky.png").string()});
  EXPECT_EQ(r.status, 2) << describe(r);
  EXPECT_EQ(r.err, (work_ / "sky.png").string() +
                       ": error: a sky is linear radiance: write it to an .exr file\n");
  r = run({"texture", "checker", "-o", (work_ / "t.png").string(), "--color-a", "1,2"});
  EXPECT_EQ(r.status, 2) << describe(r);
  EXPECT_EQ(r.err,
            "--color-a: error: '1,2' is not a colour; give three numbers from 0 to 1 separated "
            "by commas, e.g. 0.2,0.4,0.8\n");
  EXPECT_TRUE(workFiles().empty());
}

}  // namespace
