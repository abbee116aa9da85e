// EXR files are encoded by OpenEXR itself (image/exr_encoder.h), not through OpenImageIO. The
// file writeImage() writes must be byte for byte what OpenImageIO 2.4's EXR writer writes for
// the same pixels and header (what flypath wrote up to b6122d8): the reference here is
// written by OpenImageIO's own API, from the film's floats (OpenImageIO converting them to
// half itself), with the attributes flypath gives it, for every compression, with and without
// alpha, half and float, with AOV channels and with AOV channels alone.

#include "image/exr_encoder.h"

#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <OpenImageIO/imageio.h>
#include <glm/mat4x4.hpp>
#include <gtest/gtest.h>

#include "image/image_writer.h"
#include "image_test_support.h"

namespace flypath::image {
namespace {

using testing::fileContents;
using testing::TemporaryFolder;

constexpr int kFilmWidth = 41;  // odd sizes: a last block of lines cut short for every method
constexpr int kFilmHeight = 37;

// A film with the values that make conversions differ: smooth shading, zeros of both signs,
// values beyond half's range, half's denormals and values below them, and alpha in steps.
FloatImage edgeFilm() {
  FloatImage film = testing::testFilm(kFilmWidth, kFilmHeight);
  const float specials[] = {0.0f,     -0.0f,    65504.0f, 65520.0f, 1e6f,     -70000.0f,
                            6.0e-8f,  -3.0e-6f, 1e-9f,    0.5f,     1.0f / 3, 2049.0f,
                            65519.0f, 5.96e-8f, 2.98e-8f, -1.0f,    1e30f,    0.1f};
  for (size_t i = 0; i < film.pixels.size(); i += 7)
    film.pixels[i] = specials[(i / 7) % std::size(specials)];
  return film;
}

FrameMetadata metadata() {
  FrameMetadata m;
  m.worldFromCamera =
      glm::dmat4(0.6, 0.0, -0.8, 0.0, 0.0, 1.0, 0.0, 0.0, 0.8, 0.0, 0.6, 0.0, 3.0, -2.0, 7.5, 1.0);
  m.fovYDegrees = 47.5;
  m.frame = 1234;
  m.timeSeconds = 1234.0 / 24.0;
  m.samplesPerPixel = 16;
  m.seed = 18446744073709551615ull;
  m.version = "0.1.0";
  m.exposureStops = -1.25;
  m.exposureMetered = true;
  return m;
}

void setMatrix(OIIO::ImageSpec& spec, const char* name, const glm::dmat4& m) {
  float values[16];
  for (int column = 0; column < 4; ++column)
    for (int row = 0; row < 4; ++row) values[4 * column + row] = float(m[column][row]);
  spec.attribute(name, OIIO::TypeMatrix44, values);
}

// The file OpenImageIO writes for `film` with flypath's header (image_writer.h).
std::string oiioFile(const std::string& path, const FloatImage& film, bool alpha, bool half,
                     const std::string& compression) {
  const FrameMetadata md = metadata();
  const bool colour = !film.pixels.empty();
  const int colourChannels = colour ? (alpha ? 4 : 3) : 0;
  const int extras = int(film.extraNames.size());
  const int channels = colourChannels + extras;
  const OIIO::TypeDesc type = half ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::FLOAT;
  OIIO::ImageSpec spec(film.width, film.height, channels, type);
  spec.channelnames.clear();
  spec.channelformats.clear();
  const char* const names[] = {"R", "G", "B", "A"};
  for (int c = 0; c < colourChannels; ++c) {
    spec.channelnames.push_back(names[c]);
    spec.channelformats.push_back(type);
  }
  for (const std::string& name : film.extraNames) {
    spec.channelnames.push_back(name);
    spec.channelformats.push_back(OIIO::TypeDesc::FLOAT);
  }
  spec.alpha_channel = colourChannels == 4 ? 3 : -1;
  spec.z_channel = -1;
  for (int c = 0; c < extras; ++c)
    if (film.extraNames[size_t(c)] == "Z") spec.z_channel = colourChannels + c;
  const double aspect = double(film.width) / double(film.height);
  setMatrix(spec, "worldtocamera", exrCameraFromWorld(md.worldFromCamera));
  setMatrix(spec, "worldtoscreen", screenFromWorld(md.worldFromCamera, md.fovYDegrees, aspect));
  setMatrix(spec, "worldtoNDC", ndcFromWorld(md.worldFromCamera, md.fovYDegrees, aspect));
  spec.attribute("flypath:frame", md.frame);
  spec.attribute("flypath:time", OIIO::TypeDesc::DOUBLE, &md.timeSeconds);
  spec.attribute("flypath:spp", md.samplesPerPixel);
  spec.attribute("flypath:seed", std::to_string(md.seed));
  spec.attribute("flypath:version", md.version);
  spec.attribute("flypath:exposure_mode", "auto");
  spec.attribute("flypath:exposure", OIIO::TypeDesc::DOUBLE, &md.exposureStops);
  spec.attribute("Software", "flypath " + md.version);
  spec.attribute("DateTime", "1970:01:01 00:00:00");
  spec.attribute("compression", compression);
  spec.attribute("oiio:ColorSpace", "Linear");

  std::vector<float> interleaved(size_t(film.width) * size_t(film.height) * size_t(channels));
  for (size_t p = 0; p < size_t(film.width) * size_t(film.height); ++p) {
    float* out = interleaved.data() + p * size_t(channels);
    for (int c = 0; c < colourChannels; ++c) out[c] = film.pixels[p * 4 + size_t(c)];
    for (int c = 0; c < extras; ++c)
      out[colourChannels + c] = film.extraValues[p * size_t(extras) + size_t(c)];
  }
  std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(path);
  EXPECT_TRUE(out && out->open(path, spec)) << OIIO::geterror();
  EXPECT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, interleaved.data())) << out->geterror();
  EXPECT_TRUE(out->close()) << out->geterror();
  return fileContents(path);
}

std::string flypathFile(const std::string& path, const FloatImage& film, bool alpha, bool half,
                        const std::string& compression, int threads = 0) {
  ImageWriteOptions options;
  options.exrThreads = threads;
  options.alpha = alpha;
  options.exrPixelType = half ? ExrPixelType::Half : ExrPixelType::Float;
  options.exrCompression = compression;
  writeImage(path, film, options, metadata());
  return fileContents(path);
}

const char* const kCompressions[] = {"none",  "rle",   "zips",   "zip",     "piz",
                                     "pxr24", "b44",   "b44a",   "dwaa",    "dwab",
                                     "zip:1", "zip:9", "zips:2", "dwaa:45", "dwab:300"};

TEST(ExrEncoder, SameBytesAsOpenImageIoForEveryCompressionAndLayout) {
  TemporaryFolder folder;
  const FloatImage film = edgeFilm();
  int compared = 0;
  for (const char* compression : kCompressions)
    for (const bool alpha : {true, false})
      for (const bool half : {true, false}) {
        const std::string name =
            std::string(compression) + (alpha ? "_rgba" : "_rgb") + (half ? "_half" : "_float");
        const std::string ours =
            flypathFile(folder.file("flypath_" + name + ".exr"), film, alpha, half, compression,
                        compared % 3);  // OpenEXR's threads: 0, 1 or 2
        const std::string theirs =
            oiioFile(folder.file("oiio_" + name + ".exr"), film, alpha, half, compression);
        ASSERT_GT(ours.size(), 1000u) << name;
        EXPECT_TRUE(ours == theirs)
            << name << ": " << ours.size() << " bytes against " << theirs.size();
        ++compared;
      }
  EXPECT_EQ(compared, 60);
}

TEST(ExrEncoder, SameBytesAsOpenImageIoWithAovChannels) {
  TemporaryFolder folder;
  FloatImage film = edgeFilm();
  film.extraNames = {"Z", "N.X", "N.Y", "N.Z", "albedo.R", "albedo.G", "albedo.B"};
  const size_t pixels = size_t(kFilmWidth) * size_t(kFilmHeight);
  film.extraValues.resize(pixels * film.extraNames.size());
  for (size_t i = 0; i < film.extraValues.size(); ++i)
    film.extraValues[i] = i % 11 == 0 ? std::numeric_limits<float>::infinity()  // depth: a miss
                                      : std::sin(0.37f * float(i)) * float(i % 97);
  for (const char* compression : {"piz", "zip", "none", "dwaa"}) {
    const std::string name = compression;
    EXPECT_TRUE(flypathFile(folder.file("flypath_" + name + ".exr"), film, true, true, name) ==
                oiioFile(folder.file("oiio_" + name + ".exr"), film, true, true, name))
        << name;
  }
  // AOVs alone (a PNG frame's depth.exr file): no colour channels.
  FloatImage aovs;
  aovs.width = kFilmWidth;
  aovs.height = kFilmHeight;
  aovs.extraNames = {"Z"};
  aovs.extraValues.assign(film.extraValues.begin(), film.extraValues.begin() + long(pixels));
  EXPECT_TRUE(flypathFile(folder.file("flypath_z.exr"), aovs, true, true, "piz") ==
              oiioFile(folder.file("oiio_z.exr"), aovs, true, true, "piz"));
}

TEST(ExrEncoder, EncodesInMemoryTheSameOnAnyNumberOfThreads) {
  const FloatImage film = edgeFilm();
  ExrEncodeRequest request;
  request.width = kFilmWidth;
  request.height = kFilmHeight;
  for (int c = 0; c < 4; ++c)
    request.channels.push_back(
        {std::string(1, "RGBA"[c]), false, film.pixels.data() + c, 4 * sizeof(float)});
  request.attributes = {{"flypath:frame", 3}, {"flypath:time", 0.125}, {"note", std::string("x")}};
  const std::vector<unsigned char> one = encodeExr(request);
  ASSERT_GT(one.size(), size_t(kFilmWidth) * kFilmHeight);
  EXPECT_EQ(one[0], 0x76);  // OpenEXR's magic number
  EXPECT_EQ(one[1], 0x2f);
  for (const int threads : {1, 2, 4}) {
    request.threads = threads;
    EXPECT_TRUE(encodeExr(request) == one) << threads << " threads";
  }
  // What OpenEXR refuses is an error with its reason, not a crash or a partial file.
  request.compression = "lzw";
  EXPECT_THROW(encodeExr(request), std::runtime_error);
}

}  // namespace
}  // namespace flypath::image
