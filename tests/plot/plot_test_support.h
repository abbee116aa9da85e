#pragma once

// Shared pieces of the plot tests: small known paths built in code, a temporary folder, and
// pictures read back through libpng (the reference PNG decoder, which OpenImageIO's PNG reader
// uses too, without loading OpenImageIO's ~260 libraries into every test process).

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <png.h>
#include <string>
#include <unistd.h>
#include <vector>

#include <glm/vec3.hpp>
#include <gtest/gtest.h>

#include "path/camera_path.h"
#include "path/frame_sampler.h"
#include "spline/bezier.h"
#include "spline/knots.h"

namespace flypath::plot::testing {

// A camera path along `curve` with `frames` frames at 24 fps.
inline path::CameraPath makePath(path::PathCurve curve, int frames = 49,
                                 path::Easing easing = path::Easing::None) {
  path::CameraPath p{.curve = std::move(curve), .camera = {}, .source = {}, .travel = {}};
  p.frameCount = frames;
  p.fps = 24.0;
  p.easing = easing;
  return p;
}

// The quadratic Bezier (0,0,0), (8,0,0), (8,8,0): a bend in the ground plane z = 0.
inline path::PathCurve bendCurve() {
  return path::PathCurve(spline::BezierCurve{{{0.0, 0.0, 0.0}, {8.0, 0.0, 0.0}, {8.0, 8.0, 0.0}}});
}

inline glm::dvec3 bendPoint(double t) {  // Bernstein form, independent of spline/
  const double s = 1.0 - t;
  return s * s * glm::dvec3(0.0) + 2.0 * s * t * glm::dvec3(8.0, 0.0, 0.0) +
         t * t * glm::dvec3(8.0, 8.0, 0.0);
}

// A fresh folder under the system's temporary folder, removed afterwards.
class TempFolder {
 public:
  TempFolder() {
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            ("flypath-plot-test-" + std::string(info->test_suite_name()) + "-" + info->name() +
             "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempFolder() { std::filesystem::remove_all(path_); }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  // Every entry's name, for "nothing else was left behind".
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(path_))
      names.push_back(e.path().filename().string());
    return names;
  }

 private:
  std::filesystem::path path_;
};

struct Picture {
  int width = 0;
  int height = 0;
  int channels = 0;
  std::vector<std::uint8_t> pixels;

  glm::dvec3 rgb(int x, int y) const {
    const std::uint8_t* p = pixels.data() + (static_cast<size_t>(y) * width + x) * channels;
    return {p[0], p[1], p[2]};
  }
};

// The PNG picture at `path` as its 8-bit values, with the file's channels (grey, grey + alpha,
// RGB or RGBA; a palette expanded), through libpng's simplified API; empty (width 0) if
// unreadable.
inline Picture readPicture(const std::string& path) {
  Picture picture;
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path.c_str())) {
    ADD_FAILURE() << "cannot open " << path << ": " << image.message;
    return picture;
  }
  // 8-bit values as stored (no linear conversion, no colour map), the file's channels.
  image.format &= PNG_FORMAT_FLAG_ALPHA | PNG_FORMAT_FLAG_COLOR;
  picture.width = static_cast<int>(image.width);
  picture.height = static_cast<int>(image.height);
  picture.channels = static_cast<int>(PNG_IMAGE_SAMPLE_CHANNELS(image.format));
  picture.pixels.resize(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, picture.pixels.data(), 0, nullptr)) {
    ADD_FAILURE() << "cannot read " << path << ": " << image.message;
    picture.width = 0;
  }
  png_image_free(&image);
  return picture;
}

inline std::string readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace flypath::plot::testing
