#include "image/image_writer.h"

#include <cmath>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <functional>
#include <numbers>
#include <random>
#include <string>
#include <sys/resource.h>
#include <unistd.h>
#include <vector>

#include <OpenImageIO/half.h>
#include <OpenImageIO/imageio.h>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <gtest/gtest.h>

#include "core/error.h"
#include "image/tone_map.h"
#include "image_test_support.h"

namespace flypath::image {
namespace {

using testing::fileContents;
using testing::readBack;
using testing::smoothFilm;
using testing::TemporaryFolder;
using testing::testFilm;

constexpr int kWidth = 37;  // odd sizes: no accidental alignment
constexpr int kHeight = 23;

// The camera of the metadata tests: at (1, 2, 3), looking along +y, up +z, so right is +x.
const glm::dvec3 kPosition{1.0, 2.0, 3.0};
const glm::dvec3 kGaze{0.0, 1.0, 0.0};
const glm::dvec3 kUp{0.0, 0.0, 1.0};
const glm::dvec3 kRight{1.0, 0.0, 0.0};

glm::dmat4 testWorldFromCamera() {
  glm::dmat4 m(1.0);
  m[0] = glm::dvec4(kRight, 0.0);
  m[1] = glm::dvec4(kUp, 0.0);
  m[2] = glm::dvec4(-kGaze, 0.0);
  m[3] = glm::dvec4(kPosition, 1.0);
  return m;
}

FrameMetadata testMetadata() {
  FrameMetadata metadata;
  metadata.worldFromCamera = testWorldFromCamera();
  metadata.fovYDegrees = 60.0;
  metadata.frame = 17;
  metadata.timeSeconds = 17.0 / 24.0;
  metadata.samplesPerPixel = 64;
  metadata.seed = 18446744073709551615ull;  // the largest: no 32-bit attribute could hold it
  metadata.version = "0.1.0";
  return metadata;
}

// The text of what `run` throws, with its kind.
std::string errorText(const std::function<void()>& run) {
  try {
    run();
  } catch (const IoError& e) {
    return std::string("IoError: ") + e.what();
  } catch (const Error& e) {
    return std::string("Error: ") + e.what();
  }
  return "";
}

// A point through a matrix as stored in the file: Imath row-vector order, then the divide.
glm::dvec3 transformStored(const float* m, const glm::dvec3& p) {
  double out[4];
  for (int c = 0; c < 4; ++c)
    out[c] = p.x * m[0 * 4 + c] + p.y * m[1 * 4 + c] + p.z * m[2 * 4 + c] + m[3 * 4 + c];
  return glm::dvec3(out[0], out[1], out[2]) / out[3];
}

std::vector<float> storedMatrix(const OIIO::ImageSpec& spec, const char* name) {
  const OIIO::ParamValue* value = spec.find_attribute(name);
  if (!value) {
    ADD_FAILURE() << "no attribute " << name;
    return std::vector<float>(16, 0.0f);
  }
  EXPECT_EQ(value->type(), OIIO::TypeMatrix44) << name;
  std::vector<float> m(16);
  std::memcpy(m.data(), value->data(), 16 * sizeof(float));
  return m;
}

void expectNear(const glm::dvec3& actual, const glm::dvec3& expected, double tolerance,
                const std::string& what) {
  EXPECT_NEAR(actual.x, expected.x, tolerance) << what;
  EXPECT_NEAR(actual.y, expected.y, tolerance) << what;
  EXPECT_NEAR(actual.z, expected.z, tolerance) << what;
}

TEST(WriteImage, ExrHalfRoundTripsWithinHalfPrecision) {
  TemporaryFolder folder;
  const FloatImage film = testFilm(kWidth, kHeight);
  writeImage(folder.file("frame.exr"), film, ImageWriteOptions{}, testMetadata());
  EXPECT_EQ(folder.entries(), std::vector<std::string>{"frame.exr"});  // no temporary left

  const testing::ReadBack back = readBack(folder.file("frame.exr"), OIIO::TypeDesc::FLOAT);
  EXPECT_EQ(back.spec.width, kWidth);
  EXPECT_EQ(back.spec.height, kHeight);
  ASSERT_EQ(back.spec.nchannels, 4);
  EXPECT_EQ(back.spec.channelnames, (std::vector<std::string>{"R", "G", "B", "A"}));
  EXPECT_EQ(back.spec.format, OIIO::TypeDesc::HALF);
  EXPECT_EQ(back.spec.get_string_attribute("compression"), "piz");  // the default
  ASSERT_EQ(back.floats.size(), film.pixels.size());
  for (size_t i = 0; i < film.pixels.size(); ++i) {
    // Exactly the float rounded to the nearest half, so within half's 2^-11 relative step.
    const float expected = static_cast<float>(half(film.pixels[i]));
    ASSERT_EQ(back.floats[i], expected) << "i=" << i << " value=" << film.pixels[i];
    // (Below half's smallest normal, 2^-14, the step is fixed: 2^-24, so half of it.)
    ASSERT_LE(std::abs(back.floats[i] - film.pixels[i]),
              std::max(std::abs(film.pixels[i]) / 2048.0f, 0x1p-25f))
        << "i=" << i;
  }
}

TEST(WriteImage, ExrFloatWithoutAlphaIsExact) {
  TemporaryFolder folder;
  const FloatImage film = testFilm(kWidth, kHeight);
  ImageWriteOptions options;
  options.exrPixelType = ExrPixelType::Float;
  options.alpha = false;
  writeImage(folder.file("frame.exr"), film, options, testMetadata());
  const testing::ReadBack back = readBack(folder.file("frame.exr"), OIIO::TypeDesc::FLOAT);
  ASSERT_EQ(back.spec.nchannels, 3);
  EXPECT_EQ(back.spec.channelnames, (std::vector<std::string>{"R", "G", "B"}));
  EXPECT_EQ(back.spec.format, OIIO::TypeDesc::FLOAT);
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x)
      for (int c = 0; c < 3; ++c)
        ASSERT_EQ(back.floats[3 * (static_cast<size_t>(y) * kWidth + x) + c], film.pixel(x, y)[c])
            << "x=" << x << " y=" << y << " c=" << c;
}

// Every compression OpenEXR has, recorded in the header; the lossless ones exactly.
TEST(WriteImage, ExrCompressions) {
  TemporaryFolder folder;
  const FloatImage film = testFilm(kWidth, kHeight);
  struct Case {
    std::string option, stored;
    bool lossless;
  };
  for (const Case& c :
       {Case{"none", "none", true}, Case{"rle", "rle", true}, Case{"zip", "zip", true},
        Case{"zip:9", "zip", true}, Case{"zips", "zips", true}, Case{"piz", "piz", true},
        Case{"pxr24", "pxr24", true},  // lossless for half
        Case{"b44", "b44", false}, Case{"dwaa:45", "dwaa", false}, Case{"DWAB", "dwab", false}}) {
    ImageWriteOptions options;
    options.exrCompression = c.option;
    const std::string path = folder.file("frame_" + c.stored + ".exr");
    writeImage(path, film, options, testMetadata());
    const testing::ReadBack back = readBack(path, OIIO::TypeDesc::FLOAT);
    EXPECT_EQ(back.spec.get_string_attribute("compression"), c.stored) << c.option;
    double differences = 0.0, sum = 0.0;
    for (size_t i = 0; i < film.pixels.size(); ++i) {
      const double expected = static_cast<float>(half(film.pixels[i]));
      differences += std::abs(back.floats[i] - expected);
      sum += std::abs(expected);
    }
    // Lossy ones (b44 and dwa quantize 4x4 and 8x8 blocks) on average within 10% on this
    // film, whose alpha changes every pixel (b44's worst case, 6%).
    if (c.lossless)
      EXPECT_EQ(differences, 0.0) << c.option;
    else
      EXPECT_LT(differences / sum, 0.1) << c.option;
  }
}

TEST(WriteImage, ExrCarriesTheCameraAndTheFrame) {
  TemporaryFolder folder;
  const int width = 40, height = 20;  // aspect 2
  writeImage(folder.file("frame.exr"), testFilm(width, height), ImageWriteOptions{},
             testMetadata());
  const OIIO::ImageSpec spec = readBack(folder.file("frame.exr"), OIIO::TypeDesc::FLOAT).spec;

  // worldToCamera: the numbers exrCameraFromWorld() computes ...
  const std::vector<float> cameraFromWorld = storedMatrix(spec, "worldtocamera");
  const glm::dmat4 expected = exrCameraFromWorld(testWorldFromCamera());
  for (int i = 0; i < 16; ++i)
    EXPECT_EQ(cameraFromWorld[static_cast<size_t>(i)], static_cast<float>(expected[i / 4][i % 4]))
        << "i=" << i;
  // ... which mean OpenEXR's camera space: x right, y up, +z ahead.
  const double distance = 5.0;
  expectNear(transformStored(cameraFromWorld.data(), kPosition), {0, 0, 0}, 1e-6, "camera");
  expectNear(transformStored(cameraFromWorld.data(), kPosition + distance * kGaze),
             {0, 0, distance}, 1e-6, "ahead");
  expectNear(transformStored(cameraFromWorld.data(), kPosition + kRight), {1, 0, 0}, 1e-6, "right");
  expectNear(transformStored(cameraFromWorld.data(), kPosition + kUp), {0, 1, 0}, 1e-6, "up");

  // worldToScreen: the top-right corner of the view at any distance is (1, 1), depth 1/z.
  const double tanY = std::tan(std::numbers::pi / 6.0), aspect = 2.0;
  const glm::dvec3 topRight = kPosition + distance * (kGaze + aspect * tanY * kRight + tanY * kUp);
  const glm::dvec3 bottomLeft =
      kPosition + distance * (kGaze - aspect * tanY * kRight - tanY * kUp);
  const std::vector<float> screen = storedMatrix(spec, "worldtoscreen");
  expectNear(transformStored(screen.data(), topRight), {1, 1, 1 / distance}, 1e-5, "screen");
  expectNear(transformStored(screen.data(), bottomLeft), {-1, -1, 1 / distance}, 1e-5, "screen");
  expectNear(transformStored(screen.data(), kPosition + distance * kGaze), {0, 0, 1 / distance},
             1e-5, "screen centre");
  // worldToNDC: top-left (0, 0), bottom-right (1, 1), y down.
  const std::vector<float> ndc = storedMatrix(spec, "worldtoNDC");
  expectNear(transformStored(ndc.data(), topRight), {1, 0, 1 / distance}, 1e-5, "ndc");
  expectNear(transformStored(ndc.data(), bottomLeft), {0, 1, 1 / distance}, 1e-5, "ndc");

  EXPECT_EQ(spec.get_int_attribute("flypath:frame", -1), 17);
  const OIIO::ParamValue* time = spec.find_attribute("flypath:time");
  ASSERT_NE(time, nullptr);
  EXPECT_EQ(time->type(), OIIO::TypeDesc::DOUBLE);
  EXPECT_EQ(*static_cast<const double*>(time->data()), 17.0 / 24.0);
  EXPECT_EQ(spec.get_int_attribute("flypath:spp", -1), 64);
  EXPECT_EQ(spec.get_string_attribute("flypath:seed"), "18446744073709551615");
  EXPECT_EQ(spec.get_string_attribute("flypath:version"), "0.1.0");
  EXPECT_EQ(spec.get_string_attribute("Software"), "flypath 0.1.0");
}

// The 8-bit formats store exactly what the tone map computes, for every curve and exposure
// tried; JPEG within a tolerance.
TEST(WriteImage, PngAndTiffStoreTheToneMapExactly) {
  TemporaryFolder folder;
  const FloatImage film = testFilm(kWidth, kHeight);
  for (const char* extension : {"png", "tif"}) {
    for (bool alpha : {true, false}) {
      for (const ToneMapSettings& toneMap :
           {ToneMapSettings{}, ToneMapSettings{1.0, ToneCurve::Clamp},
            ToneMapSettings{-0.5, ToneCurve::Reinhard}}) {
        ImageWriteOptions options;
        options.alpha = alpha;
        options.toneMap = toneMap;
        const std::string path = folder.file(std::string("frame.") + extension);
        writeImage(path, film, options, testMetadata());
        const std::string what = std::string(extension) + " alpha=" + (alpha ? "1" : "0") +
                                 " curve=" + std::string(toneCurveName(toneMap.curve)) +
                                 " exposure=" + std::to_string(toneMap.exposureStops);
        const testing::ReadBack back = readBack(path, OIIO::TypeDesc::UINT8);
        EXPECT_EQ(back.spec.width, kWidth) << what;
        EXPECT_EQ(back.spec.height, kHeight) << what;
        EXPECT_EQ(back.spec.nchannels, alpha ? 4 : 3) << what;
        EXPECT_EQ(back.spec.format, OIIO::TypeDesc::UINT8) << what;
        EXPECT_TRUE(back.bytes == toneMapImage(film, toneMap, alpha).pixels) << what;
      }
    }
  }
  EXPECT_EQ(folder.entries(), (std::vector<std::string>{"frame.png", "frame.tif"}));
}

TEST(WriteImage, JpegIsTheToneMapWithinATolerance) {
  TemporaryFolder folder;
  const FloatImage film = smoothFilm(64, 48);
  ImageWriteOptions options;  // alpha requested, but JPEG has none
  writeImage(folder.file("frame.jpg"), film, options, testMetadata());
  const testing::ReadBack back = readBack(folder.file("frame.jpg"), OIIO::TypeDesc::UINT8);
  EXPECT_EQ(back.spec.width, 64);
  EXPECT_EQ(back.spec.height, 48);
  ASSERT_EQ(back.spec.nchannels, 3);
  const std::vector<std::uint8_t> expected = toneMapImage(film, options.toneMap, false).pixels;
  ASSERT_EQ(back.bytes.size(), expected.size());
  int worst = 0;
  double sum = 0.0;
  for (size_t i = 0; i < expected.size(); ++i) {
    const int difference = std::abs(int(back.bytes[i]) - int(expected[i]));
    worst = std::max(worst, difference);
    sum += difference;
  }
  EXPECT_LE(worst, 8);
  EXPECT_LE(sum / static_cast<double>(expected.size()), 1.0) << "worst=" << worst;
  // .jpeg is the same format.
  writeImage(folder.file("frame.jpeg"), film, options, testMetadata());
  EXPECT_EQ(readBack(folder.file("frame.jpeg"), OIIO::TypeDesc::UINT8).spec.nchannels, 3);
}

// The level changes the size, never the pixels.
TEST(WriteImage, PngCompressionLevelIsHonoured) {
  TemporaryFolder folder;
  const FloatImage film = testFilm(128, 96);
  ImageWriteOptions store, smallest;
  store.pngCompressionLevel = 0;
  smallest.pngCompressionLevel = 9;
  writeImage(folder.file("store.png"), film, store, testMetadata());
  writeImage(folder.file("smallest.png"), film, smallest, testMetadata());
  EXPECT_GT(std::filesystem::file_size(folder.file("store.png")),
            2 * std::filesystem::file_size(folder.file("smallest.png")));
  EXPECT_EQ(readBack(folder.file("store.png"), OIIO::TypeDesc::UINT8).bytes,
            readBack(folder.file("smallest.png"), OIIO::TypeDesc::UINT8).bytes);
}

TEST(WriteImage, ReplacesAnExistingFile) {
  TemporaryFolder folder;
  const std::string path = folder.file("frame.exr");
  testing::writeFileContents(path, "an old frame");
  writeImage(path, testFilm(kWidth, kHeight), ImageWriteOptions{}, testMetadata());
  EXPECT_EQ(readBack(path, OIIO::TypeDesc::FLOAT).spec.width, kWidth);
  EXPECT_EQ(folder.entries(), std::vector<std::string>{"frame.exr"});
}

TEST(WriteImage, UnknownExtensionIsAnInputErrorAndWritesNothing) {
  TemporaryFolder folder;
  const std::string path = folder.file("frame.bmpx");
  EXPECT_EQ(
      errorText([&] { writeImage(path, testFilm(4, 4), ImageWriteOptions{}, testMetadata()); }),
      "Error: " + path +
          ": error: unknown image extension '.bmpx'; use .exr, .png, .jpg "
          "or .tif");
  EXPECT_TRUE(folder.entries().empty());
}

TEST(WriteImage, InvalidOptionsAreInputErrors) {
  TemporaryFolder folder;
  const std::string path = folder.file("frame.exr");
  auto write = [&](const ImageWriteOptions& options) {
    return errorText([&] { writeImage(path, testFilm(4, 4), options, testMetadata()); });
  };
  ImageWriteOptions options;
  options.exrCompression = "lzma";
  EXPECT_EQ(write(options),
            "Error: " + path +
                ": error: unknown EXR compression 'lzma'; use none, rle, zip, zips, piz, pxr24, "
                "b44, b44a, dwaa or dwab (zip:1 to zip:9 and dwaa:45 set a level)");
  options = {};
  options.pngCompressionLevel = 10;
  EXPECT_EQ(write(options),
            "Error: " + path + ": error: the PNG compression level 10 is outside 0-9");
  options = {};
  options.jpegQuality = 0;
  EXPECT_EQ(write(options), "Error: " + path + ": error: the JPEG quality 0 is outside 1-100");
  options = {};
  options.toneMap.exposureStops = std::nan("");
  EXPECT_EQ(write(options),
            "Error: " + path + ": error: the exposure must be a finite number of stops");
  FloatImage wrongSize = testFilm(4, 4);
  wrongSize.pixels.pop_back();
  EXPECT_EQ(errorText([&] { writeImage(path, wrongSize, ImageWriteOptions{}, testMetadata()); }),
            "Error: " + path + ": error: cannot write an image of 4 x 4 pixels from 63 values");
  EXPECT_TRUE(folder.entries().empty());
}

TEST(ParseExrCompression, AcceptsTheMethodsAndLevels) {
  EXPECT_EQ(parseExrCompression("ZIP"), "zip");
  EXPECT_EQ(parseExrCompression("dwaa:45"), "dwaa:45");
  EXPECT_EQ(parseExrCompression("zips:1"), "zips:1");
  for (const char* bad : {"", "zip:0", "zip:10", "piz:3", "dwaa:", "dwaa:x", ":4", "zip4"}) {
    EXPECT_EQ(errorText([&] { parseExrCompression(bad); }),
              std::string("Error: --exr-compression: error: unknown EXR compression '") + bad +
                  "'; use none, rle, zip, zips, piz, pxr24, b44, b44a, dwaa or dwab (zip:1 to "
                  "zip:9 and dwaa:45 set a level)")
        << bad;
  }
}

TEST(WriteImage, MissingFolderIsAnIoErrorAndLeavesNothing) {
  TemporaryFolder folder;
  const std::string path = folder.file("missing/frame.png");
  EXPECT_EQ(
      errorText([&] { writeImage(path, testFilm(4, 4), ImageWriteOptions{}, testMetadata()); }),
      "IoError: " + path + ": error: cannot write the file: the folder " + folder.file("missing") +
          " does not exist");
  EXPECT_TRUE(folder.entries().empty());
}

TEST(WriteImage, FolderThatIsAFileIsAnIoError) {
  TemporaryFolder folder;
  testing::writeFileContents(folder.file("plain"), "not a folder");
  const std::string path = folder.file("plain/frame.exr");
  EXPECT_EQ(
      errorText([&] { writeImage(path, testFilm(4, 4), ImageWriteOptions{}, testMetadata()); }),
      "IoError: " + path + ": error: cannot write the file: " + folder.file("plain") +
          " is not a folder");
  EXPECT_EQ(folder.entries(), std::vector<std::string>{"plain"});
}

TEST(WriteImage, UnwritableFolderIsAnIoErrorWithTheSystemsReason) {
  if (::geteuid() == 0) GTEST_SKIP() << "root writes into read-only folders";
  TemporaryFolder folder;
  std::filesystem::create_directory(folder.file("locked"));
  std::filesystem::permissions(folder.file("locked"), std::filesystem::perms::owner_read |
                                                          std::filesystem::perms::owner_exec);
  for (const char* name : {"frame.exr", "frame.png", "frame.jpg", "frame.tif"}) {
    const std::string path = folder.file(std::string("locked/") + name);
    EXPECT_EQ(
        errorText([&] { writeImage(path, testFilm(4, 4), ImageWriteOptions{}, testMetadata()); }),
        "IoError: " + path + ": error: cannot write the file: Permission denied");
  }
  std::filesystem::permissions(folder.file("locked"), std::filesystem::perms::owner_all);
  EXPECT_TRUE(std::filesystem::is_empty(folder.file("locked")));
}

// A write that fails half way, as on a full disk: a file size limit makes the kernel refuse
// writes past 16 KiB (EFBIG, the signal ignored) in this process while it is in force.
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    getrlimit(RLIMIT_FSIZE, &previous_);
    previousHandler_ = std::signal(SIGXFSZ, SIG_IGN);
    rlimit limit = previous_;
    limit.rlim_cur = bytes;
    setrlimit(RLIMIT_FSIZE, &limit);
  }
  ~FileSizeLimit() {
    setrlimit(RLIMIT_FSIZE, &previous_);
    std::signal(SIGXFSZ, previousHandler_);
  }

 private:
  rlimit previous_{};
  void (*previousHandler_)(int) = nullptr;
};

// Noise does not compress: every format's file is far larger than the limit.
FloatImage noiseFilm(int width, int height) {
  FloatImage film(width, height);
  std::mt19937 random(99);
  std::uniform_real_distribution<float> value(0.0f, 1.0f);
  for (float& v : film.pixels) v = value(random);
  for (size_t i = 3; i < film.pixels.size(); i += 4) film.pixels[i] = 1.0f;
  return film;
}

TEST(WriteImage, FailureHalfWayLeavesThePreviousFileAndNoTemporary) {
  TemporaryFolder folder;
  const FloatImage previous = testFilm(8, 8);
  const FloatImage large = noiseFilm(256, 256);
  for (const char* name : {"frame.exr", "frame.png", "frame.jpg", "frame.tif"}) {
    const std::string path = folder.file(name);
    writeImage(path, previous, ImageWriteOptions{}, testMetadata());
    const std::string before = fileContents(path);
    std::string text;
    {
      FileSizeLimit limit(16 * 1024);
      text = errorText([&] { writeImage(path, large, ImageWriteOptions{}, testMetadata()); });
    }
    EXPECT_EQ(text, "IoError: " + path + ": error: cannot write the file: File too large") << name;
    EXPECT_EQ(fileContents(path), before) << name;
    EXPECT_EQ(folder.entries(), std::vector<std::string>{name}) << name;
    std::filesystem::remove(path);
  }
}

TEST(CameraMatrices, ExrCameraFromWorldFlipsZ) {
  const glm::dmat4 m = exrCameraFromWorld(testWorldFromCamera());
  const glm::dvec4 ahead = m * glm::dvec4(kPosition + 2.0 * kGaze, 1.0);
  EXPECT_NEAR(ahead.z, 2.0, 1e-12);
  const glm::dvec4 up = m * glm::dvec4(kPosition + kUp, 1.0);
  EXPECT_NEAR(up.y, 1.0, 1e-12);
  // flypath's own camera space has the point at z = -2: the two differ only by z's sign.
  const glm::dvec4 flypathCamera =
      glm::inverse(testWorldFromCamera()) * glm::dvec4(kPosition + 2.0 * kGaze, 1.0);
  EXPECT_NEAR(flypathCamera.z, -2.0, 1e-12);
}

}  // namespace
}  // namespace flypath::image
