// image::TextureCache: lookups through OpenImageIO's TextureSystem at texel centres of files
// written here, sRGB decoding of 8-bit files against the IEC 61966-2-1 formula, float files
// returned linear, periodic wrap, and located errors for missing and unreadable files.

#include "image/texture_cache.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <thread>
#include <unistd.h>
#include <vector>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include "core/error.h"

namespace flypath::image {
namespace {

namespace fs = std::filesystem;

template <class T>
void writeImage(const fs::path& file, int width, int height, int channels,
                const std::vector<T>& pixels, OIIO::TypeDesc type) {
  auto out = OIIO::ImageOutput::create(file.string());
  ASSERT_TRUE(out);
  ASSERT_TRUE(out->open(file.string(), OIIO::ImageSpec(width, height, channels, type)));
  ASSERT_TRUE(out->write_image(type, pixels.data()));
  ASSERT_TRUE(out->close());
}

// The sRGB decoding written out: c / 12.92 up to 0.04045, ((c + 0.055) / 1.055)^2.4 above.
double srgbReference(double c) {
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

class TextureCacheTest : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = fs::temp_directory_path() / ("flypath_texture_cache_" + std::to_string(::getpid()));
    fs::create_directories(folder_);
  }
  void TearDown() override { fs::remove_all(folder_); }
  fs::path folder_;
};

TEST_F(TextureCacheTest, EightBitFilesAreDecodedFromSrgbExactly) {
  for (int value : {0, 10, 128, 200, 255})
    EXPECT_NEAR(srgbToLinear(value / 255.0f), srgbReference(value / 255.0), 1e-6) << value;
  // A 4 x 2 PNG: texel (x, y) holds grey 30 x + 100 y.
  std::vector<unsigned char> pixels;
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 4; ++x)
      for (int c = 0; c < 3; ++c) pixels.push_back((unsigned char)(30 * x + 100 * y + c));
  writeImage(folder_ / "grey.png", 4, 2, 3, pixels, OIIO::TypeDesc::UINT8);
  TextureCache cache;
  const int id = cache.open((folder_ / "grey.png").string(), SourceLoc{"s.yaml", 2, 3}, "t");
  EXPECT_EQ(cache.open((folder_ / "grey.png").string(), SourceLoc{}, "t"), id);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 4; ++x) {
      float rgb[3], alpha = 0.0f;
      // The texel centre, point-sampled (no footprint).
      cache.lookup(id, (x + 0.5f) / 4, (y + 0.5f) / 2, 0.0f, 0.0f, rgb, &alpha);
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(rgb[c], srgbReference((30 * x + 100 * y + c) / 255.0), 2e-6)
            << "x=" << x << " y=" << y << " c=" << c;
      EXPECT_EQ(alpha, 1.0f);
      // Periodic wrap: one period to the right and down is the same texel.
      float wrapped[3];
      cache.lookup(id, (x + 0.5f) / 4 + 1.0f, (y + 0.5f) / 2 + 1.0f, 0.0f, 0.0f, wrapped);
      EXPECT_NEAR(wrapped[0], rgb[0], 1e-6);
    }
  const TextureCache::Stats stats = cache.stats();
  EXPECT_GT(stats.lookups, 0u);
  EXPECT_GE(stats.hitRate(), 0.0);
  EXPECT_LE(stats.hitRate(), 1.0);
  EXPECT_GT(stats.memoryBytes, 0u);
}

// A renderer's worker passes its own per-thread context: the same values bit for bit as
// lookups without one, from several threads at once, each with its own context.
TEST_F(TextureCacheTest, ThreadContextsGiveTheSameValues) {
  // 64 x 32 RGBA PNG with a pattern that varies per texel and channel.
  std::vector<unsigned char> pixels;
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 64; ++x)
      for (int c = 0; c < 4; ++c)
        pixels.push_back((unsigned char)((37 * x + 11 * y + 71 * c) % 256));
  writeImage(folder_ / "pattern.png", 64, 32, 4, pixels, OIIO::TypeDesc::UINT8);
  TextureCache cache;
  const int id = cache.open((folder_ / "pattern.png").string(), SourceLoc{}, "t");
  // Points and footprints from the finest MIP level to the coarsest.
  struct Probe {
    float s, t, width;
  };
  std::vector<Probe> probes;
  for (int k = 0; k < 500; ++k)
    probes.push_back({0.013f * float(k), 0.0071f * float(k * k % 997),
                      k % 5 == 0 ? 0.0f : std::ldexp(1.0f, -(k % 9))});
  std::vector<float> expected;
  for (const Probe& p : probes) {
    float rgb[3], alpha;
    cache.lookup(id, p.s, p.t, p.width, p.width, rgb, &alpha);
    expected.insert(expected.end(), {rgb[0], rgb[1], rgb[2], alpha});
  }
  std::vector<std::vector<float>> got(3);
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < got.size(); ++i)
    threads.emplace_back([&, i] {
      const std::unique_ptr<TextureCache::ThreadContext> context = cache.threadContext();
      for (int round = 0; round < 2; ++round)  // the second round from its micro-cache
        for (const Probe& p : probes) {
          float rgb[3], alpha;
          cache.lookup(id, p.s, p.t, p.width, p.width, rgb, &alpha, context.get());
          if (round == 1) got[i].insert(got[i].end(), {rgb[0], rgb[1], rgb[2], alpha});
        }
    });
  for (std::thread& thread : threads) thread.join();
  for (std::size_t i = 0; i < got.size(); ++i) {
    ASSERT_EQ(got[i].size(), expected.size());
    for (std::size_t k = 0; k < expected.size(); ++k)
      ASSERT_EQ(got[i][k], expected[k])
          << "thread " << i << " probe " << k / 4 << " channel " << k % 4;
  }
}

TEST_F(TextureCacheTest, FloatFilesAreLinearAndAWideFootprintAverages) {
  // 8 x 8 EXR, alternating 0 and 4 in x: exact at texel centres, 2 (the mean) over a
  // footprint of the whole texture.
  std::vector<float> pixels;
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x)
      for (int c = 0; c < 3; ++c) pixels.push_back(x % 2 ? 4.0f : 0.0f);
  writeImage(folder_ / "stripes.exr", 8, 8, 3, pixels, OIIO::TypeDesc::FLOAT);
  TextureCache cache;
  const int id = cache.open((folder_ / "stripes.exr").string(), SourceLoc{}, "t");
  float rgb[3];
  cache.lookup(id, 1.5f / 8, 0.5f / 8, 0.0f, 0.0f, rgb);
  EXPECT_NEAR(rgb[0], 4.0f, 1e-5f);
  cache.lookup(id, 2.5f / 8, 0.5f / 8, 0.0f, 0.0f, rgb);
  EXPECT_NEAR(rgb[0], 0.0f, 1e-5f);
  cache.lookup(id, 0.5f, 0.5f, 1.0f, 1.0f, rgb);
  EXPECT_NEAR(rgb[0], 2.0f, 1e-3f);
}

TEST_F(TextureCacheTest, MissingAndUnreadableFilesAreLocatedErrors) {
  TextureCache cache;
  const std::string missing = (folder_ / "none.png").string();
  try {
    cache.open(missing, SourceLoc{"s.yaml", 2, 3}, "material 'wood': the texture");
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "s.yaml:2:3: error: material 'wood': the texture '" + missing + "' does not exist");
  }
  std::ofstream(folder_ / "junk.png") << "not a picture";
  const std::string junk = (folder_ / "junk.png").string();
  try {
    cache.open(junk, SourceLoc{"s.yaml", 2, 3}, "material 'wood': the texture");
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    const std::string text = e.what();
    EXPECT_EQ(text.rfind("s.yaml:2:3: error: material 'wood': the texture '" + junk +
                             "' cannot be read as an image",
                         0),
              0u)
        << text;
  }
}

}  // namespace
}  // namespace flypath::image
