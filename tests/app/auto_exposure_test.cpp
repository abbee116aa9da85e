// End-to-end tests of `render.exposure: auto` and `--exposure auto|STOPS` on the real binary:
// a scene lit eight times as brightly gives the same PNG frames under auto exposure and frames
// three stops apart under a fixed one; the metered stops are the same for every shard and
// thread count, printed, stored in the frames' metadata, and put the median at middle grey.

#include <algorithm>
#include <cmath>
#include <regex>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include "cli_test_support.h"

namespace {

using namespace flypath::testing;

// A grey world under one sun and no sky (the background is black, so all the light scales
// with the sun's intensity), seen from above so that lit surfaces fill the frames.
std::string scene(double intensity, const std::string& exposure) {
  return "render: {width: 64, height: 36, spp: 4, max_bounces: 2, background: [0, 0, 0], "
         "exposure: " +
         exposure +
         "}\n"
         "materials:\n"
         "  grey: {color: [0.5, 0.5, 0.5], roughness: 1}\n"
         "  light: {color: [0.8, 0.8, 0.8], roughness: 1}\n"
         "lights:\n"
         "  - {type: sun, direction: [-0.3, -0.2, -1], intensity: " +
         std::to_string(intensity) +
         "}\n"
         "objects:\n"
         "  - {type: sphere, center: [0, 0, 1], radius: 1, material: light}\n"
         "  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], size: 60, material: grey}\n";
}

const char* const kPath = R"(fps: 10
frames: 12
curve:
  type: bezier
  points: [[-6, -6, 6], [0, -8, 7], [6, -6, 6]]
camera: {look: {at: [0, 0, 0.5]}}
)";

// The inverse of IEC 61966-2-1's sRGB encoding (an independent copy: the test does not use
// flypath's code).
double srgbDecode(double v) {
  return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}

// The inverse of Narkowicz's ACES fit y = x (2.51 x + 0.03) / (x (2.43 x + 0.59) + 0.14):
// the positive root of (2.51 - 2.43 y) x^2 + (0.03 - 0.59 y) x - 0.14 y = 0.
double inverseFilmic(double y) {
  const double a = 2.51 - 2.43 * y, b = 0.03 - 0.59 * y, c = -0.14 * y;
  return (-b + std::sqrt(b * b - 4 * a * c)) / (2 * a);
}

struct Picture {
  int width = 0, height = 0, channels = 0;
  std::vector<unsigned char> pixels;
  OIIO::ImageSpec spec;
};

Picture readPicture(const fs::path& file) {
  Picture picture;
  auto in = OIIO::ImageInput::open(file.string());
  if (!in) {
    ADD_FAILURE() << "cannot read " << file << ": " << OIIO::geterror();
    return picture;
  }
  picture.spec = in->spec();
  picture.width = picture.spec.width;
  picture.height = picture.spec.height;
  picture.channels = picture.spec.nchannels;
  picture.pixels.resize(size_t(picture.width) * picture.height * picture.channels);
  in->read_image(0, 0, 0, picture.channels, OIIO::TypeDesc::UINT8, picture.pixels.data());
  return picture;
}

// The median over the pixels of BT.709 luminance, of the decoded display values (`display`)
// or of the scene values they came from, undoing the tone curve and the exposure (`scene`).
double medianLuminance(const std::vector<fs::path>& files, bool undoToneCurve,
                       double exposureStops = 0.0) {
  std::vector<double> values;
  for (const fs::path& file : files) {
    const Picture p = readPicture(file);
    for (size_t i = 0; i + 2 < p.pixels.size(); i += size_t(p.channels)) {
      double rgb[3];
      for (int c = 0; c < 3; ++c) {
        const double linear = srgbDecode(p.pixels[i + c] / 255.0);
        rgb[c] = undoToneCurve ? inverseFilmic(linear) / std::exp2(exposureStops) : linear;
      }
      values.push_back(0.2126 * rgb[0] + 0.7152 * rgb[1] + 0.0722 * rgb[2]);
    }
  }
  std::sort(values.begin(), values.end());
  return values.empty() ? 0.0 : values[(values.size() - 1) / 2];
}

// The stops in "exposure: auto, +1.37 stops (...)"; NaN if the line is missing.
double printedStops(const std::string& err) {
  std::smatch match;
  if (!std::regex_search(err, match, std::regex(R"(exposure: auto, ([-+][0-9.]+) stops)")))
    return NAN;
  return std::stod(match[1]);
}

class AutoExposure : public FlypathCli {
 protected:
  void SetUp() override {
    FlypathCli::SetUp();
    writeFile(root_ / "path.yaml", kPath);
  }
  fs::path writeScene(const std::string& name, double intensity, const std::string& exposure) {
    writeFile(root_ / name, scene(intensity, exposure));
    return root_ / name;
  }
  RunResult render(const fs::path& sceneFile, const fs::path& folder,
                   std::vector<std::string> extra = {}) const {
    std::vector<std::string> args = {"render", sceneFile.string(), (root_ / "path.yaml").string(),
                                     "-o", (folder / "f_##.png").string()};
    args.insert(args.end(), extra.begin(), extra.end());
    return run(args);
  }
  static std::vector<fs::path> frames(const fs::path& folder) {
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(folder))
      if (entry.path().extension() == ".png") files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    return files;
  }
};

TEST_F(AutoExposure, EightTimesTheLightGivesTheSameFramesAndAFixedExposureThreeStops) {
  const fs::path dim = writeScene("dim.yaml", 1, "auto");
  const fs::path bright = writeScene("bright.yaml", 8, "auto");
  const RunResult a = render(dim, work_ / "dim");
  const RunResult b = render(bright, work_ / "bright");
  ASSERT_EQ(a.status, 0) << describe(a);
  ASSERT_EQ(b.status, 0) << describe(b);
  const double dimStops = printedStops(a.err), brightStops = printedStops(b.err);
  EXPECT_NEAR(dimStops - brightStops, 3.0, 0.011) << a.err << b.err;  // hundredths printed

  const double dimMedian = medianLuminance(frames(work_ / "dim"), false);
  const double brightMedian = medianLuminance(frames(work_ / "bright"), false);
  EXPECT_NEAR(dimMedian / brightMedian, 1.0, 0.02) << dimMedian << " " << brightMedian;
  // The median is middle grey before the tone curve: undoing the curve (not the exposure)
  // gives the exposed median, about 0.18 (the metering pass is smaller and noisier than the
  // frames, hence the margin).
  const double exposedMedian = medianLuminance(frames(work_ / "dim"), true);
  EXPECT_NEAR(exposedMedian, 0.18, 0.02);

  // With one fixed exposure the two differ by three stops.
  const RunResult fixedDim = render(dim, work_ / "fixed-dim", {"--exposure", "0"});
  const RunResult fixedBright = render(bright, work_ / "fixed-bright", {"--exposure", "0"});
  ASSERT_EQ(fixedDim.status, 0) << describe(fixedDim);
  ASSERT_EQ(fixedBright.status, 0) << describe(fixedBright);
  EXPECT_TRUE(std::isnan(printedStops(fixedDim.err))) << fixedDim.err;
  const double ratio = medianLuminance(frames(work_ / "fixed-bright"), true) /
                       medianLuminance(frames(work_ / "fixed-dim"), true);
  EXPECT_NEAR(std::log2(ratio), 3.0, 0.1) << ratio;
}

TEST_F(AutoExposure, EveryShardMetersTheSameStopsAndTogetherTheyEqualOneRun) {
  const fs::path sceneFile = writeScene("scene.yaml", 3, "auto");
  const RunResult whole = render(sceneFile, work_ / "whole");
  ASSERT_EQ(whole.status, 0) << describe(whole);
  const double stops = printedStops(whole.err);
  ASSERT_FALSE(std::isnan(stops)) << whole.err;
  for (const char* shard : {"1/3", "2/3", "3/3"}) {
    const RunResult r = render(sceneFile, work_ / "shards", {"--shard", shard});
    ASSERT_EQ(r.status, 0) << describe(r);
    EXPECT_EQ(printedStops(r.err), stops) << shard << ": " << r.err;
  }
  // A subset of frames meters the whole path too.
  const RunResult subset = render(sceneFile, work_ / "subset", {"--frames", "3-4"});
  ASSERT_EQ(subset.status, 0) << describe(subset);
  EXPECT_EQ(printedStops(subset.err), stops) << subset.err;
  for (const fs::path& file : frames(work_ / "whole")) {
    EXPECT_EQ(readFile(file), readFile(work_ / "shards" / file.filename())) << file;
    const Picture p = readPicture(file);
    // PNG keeps text only: the stops as text, read back exactly.
    EXPECT_NEAR(std::stod(p.spec.get_string_attribute("flypath:exposure", "nan")), stops, 1e-9)
        << file;
    EXPECT_EQ(p.spec.get_string_attribute("flypath:exposure_mode"), "auto") << file;
  }
}

TEST_F(AutoExposure, FramesAreByteIdenticalAcrossThreadCounts) {
  const fs::path sceneFile = writeScene("scene.yaml", 3, "auto");
  const RunResult one = render(sceneFile, work_ / "one", {"--threads", "1"});
  const RunResult two = render(sceneFile, work_ / "two", {"--threads", "2"});
  ASSERT_EQ(one.status, 0) << describe(one);
  ASSERT_EQ(two.status, 0) << describe(two);
  EXPECT_EQ(printedStops(one.err), printedStops(two.err));
  const std::vector<fs::path> files = frames(work_ / "one");
  ASSERT_EQ(files.size(), 12u);
  for (const fs::path& file : files)
    EXPECT_EQ(readFile(file), readFile(work_ / "two" / file.filename())) << file;
}

TEST_F(AutoExposure, ThePrintedStopsAsAFixedExposureRenderTheSamePixels) {
  const fs::path sceneFile = writeScene("scene.yaml", 3, "0");
  const RunResult metered = render(sceneFile, work_ / "auto", {"--exposure", "auto"});
  ASSERT_EQ(metered.status, 0) << describe(metered);
  const double stops = printedStops(metered.err);
  ASSERT_FALSE(std::isnan(stops)) << metered.err;
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", stops);
  const RunResult fixed = render(sceneFile, work_ / "fixed", {"--exposure", text});
  ASSERT_EQ(fixed.status, 0) << describe(fixed);
  for (const fs::path& file : frames(work_ / "auto")) {
    const Picture a = readPicture(file), b = readPicture(work_ / "fixed" / file.filename());
    EXPECT_EQ(a.pixels, b.pixels) << file;
    EXPECT_EQ(b.spec.get_string_attribute("flypath:exposure_mode"), "fixed");
    EXPECT_NEAR(std::stod(b.spec.get_string_attribute("flypath:exposure", "nan")), stops, 1e-9);
  }
}

TEST_F(AutoExposure, ExrFramesStayLinearAndCarryTheStops) {
  const fs::path sceneFile = writeScene("scene.yaml", 3, "auto");
  const RunResult metered = run({"render", sceneFile.string(), (root_ / "path.yaml").string(), "-o",
                                 (work_ / "auto" / "f_##.exr").string(), "--frames", "5"});
  const RunResult fixed =
      run({"render", sceneFile.string(), (root_ / "path.yaml").string(), "-o",
           (work_ / "fixed" / "f_##.exr").string(), "--frames", "5", "--exposure", "0"});
  ASSERT_EQ(metered.status, 0) << describe(metered);
  ASSERT_EQ(fixed.status, 0) << describe(fixed);
  auto a = OIIO::ImageInput::open((work_ / "auto" / "f_05.exr").string());
  auto b = OIIO::ImageInput::open((work_ / "fixed" / "f_05.exr").string());
  ASSERT_TRUE(a && b) << OIIO::geterror();
  EXPECT_NEAR(a->spec().get_float_attribute("flypath:exposure", NAN), printedStops(metered.err),
              1e-6);
  EXPECT_EQ(b->spec().get_float_attribute("flypath:exposure", NAN), 0.0f);
  std::vector<float> pa(size_t(a->spec().image_pixels()) * a->spec().nchannels);
  std::vector<float> pb(pa.size());
  a->read_image(0, 0, 0, a->spec().nchannels, OIIO::TypeDesc::FLOAT, pa.data());
  b->read_image(0, 0, 0, b->spec().nchannels, OIIO::TypeDesc::FLOAT, pb.data());
  EXPECT_EQ(pa, pb);  // radiance, not exposed
}

TEST_F(AutoExposure, BadExposureOptionIsExit2BeforeAnyWork) {
  const fs::path sceneFile = writeScene("scene.yaml", 3, "auto");
  for (const char* bad : {"automatic", "1.5x", "65", "nan", ""}) {
    const RunResult r = render(sceneFile, work_ / "bad", {"--exposure", bad});
    EXPECT_EQ(r.status, 2) << bad << ": " << describe(r);
    EXPECT_EQ(r.err, std::string("--exposure: error: '") + bad +
                         "' is not an exposure; give auto (metered over the sequence) or a "
                         "number of stops from -64 to 64\n");
    EXPECT_FALSE(fs::exists(work_ / "bad")) << bad;
  }
}

TEST_F(AutoExposure, PreviewUsesTheSameMeteredExposure) {
  const fs::path sceneFile = writeScene("scene.yaml", 3, "auto");
  const RunResult rendered = render(sceneFile, work_ / "frames", {"--frames", "0"});
  const RunResult preview = run({"preview", sceneFile.string(), (root_ / "path.yaml").string(),
                                 "-o", (work_ / "sheet.png").string(), "--count", "2"});
  ASSERT_EQ(rendered.status, 0) << describe(rendered);
  ASSERT_EQ(preview.status, 0) << describe(preview);
  EXPECT_EQ(printedStops(preview.err), printedStops(rendered.err)) << preview.err;
  // --exposure overrides the scene's auto.
  const RunResult fixed = run({"preview", sceneFile.string(), (root_ / "path.yaml").string(), "-o",
                               (work_ / "fixed.png").string(), "--count", "2", "--exposure", "1"});
  ASSERT_EQ(fixed.status, 0) << describe(fixed);
  EXPECT_TRUE(std::isnan(printedStops(fixed.err))) << fixed.err;
}

}  // namespace
