#pragma once

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <unistd.h>
#include <vector>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include "image/float_image.h"

namespace flypath::image::testing {

// A fresh folder under the system's temporary folder, removed with everything in it.
class TemporaryFolder {
 public:
  TemporaryFolder() {
    static std::atomic<int> counter{0};
    path_ = std::filesystem::temp_directory_path() /
            ("flypath_image_test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TemporaryFolder() {
    std::error_code ignored;
    std::filesystem::permissions(path_, std::filesystem::perms::owner_all,
                                 std::filesystem::perm_options::add, ignored);
    std::filesystem::remove_all(path_, ignored);
  }
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;

  std::string file(const std::string& name) const { return (path_ / name).string(); }
  const std::filesystem::path& path() const { return path_; }

  // Every entry's name, hidden temporary files included, sorted.
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(path_))
      names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }

 private:
  std::filesystem::path path_;
};

// A film with a bit of everything: smooth shading from 0 to about 4 (past the tone curves'
// shoulders), a few exact zeros, and alpha from 0 to 1 in steps, associated as a renderer
// would make it. Deterministic.
inline FloatImage testFilm(int width, int height) {
  FloatImage film(width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      float* p = film.pixel(x, y);
      const float u = (x + 0.5f) / static_cast<float>(width);
      const float v = (y + 0.5f) / static_cast<float>(height);
      const float alpha = ((x + 3 * y) % 5) / 4.0f;  // 0, 0.25, 0.5, 0.75, 1
      const float r = 4.0f * u * u, g = 2.0f * v, b = 0.5f + 0.5f * std::sin(7.0f * u + 3.0f * v);
      p[0] = alpha * r;
      p[1] = alpha * g;
      p[2] = alpha * b;
      p[3] = alpha;
    }
  }
  return film;
}

// A film without alpha < 1 and without sharp edges, for JPEG's smoothing.
inline FloatImage smoothFilm(int width, int height) {
  FloatImage film(width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      float* p = film.pixel(x, y);
      const float u = (x + 0.5f) / static_cast<float>(width);
      const float v = (y + 0.5f) / static_cast<float>(height);
      p[0] = 0.1f + 0.8f * u;
      p[1] = 0.1f + 0.8f * v;
      p[2] = 0.3f + 0.2f * (u + v);
      p[3] = 1.0f;
    }
  }
  return film;
}

// A file as OpenImageIO reads it, in its native type converted to `type`. Alpha stays as the
// file stores it (unassociated for PNG and TIFF).
struct ReadBack {
  OIIO::ImageSpec spec;
  std::vector<float> floats;        // type FLOAT
  std::vector<std::uint8_t> bytes;  // type UINT8
};

inline ReadBack readBack(const std::string& path, OIIO::TypeDesc type) {
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::open(path, &config);
  ReadBack result;
  if (!in) {
    ADD_FAILURE() << "cannot open " << path << ": " << OIIO::geterror();
    return result;
  }
  result.spec = in->spec();
  const size_t count = static_cast<size_t>(result.spec.width) *
                       static_cast<size_t>(result.spec.height) *
                       static_cast<size_t>(result.spec.nchannels);
  bool read = false;
  if (type == OIIO::TypeDesc::FLOAT) {
    result.floats.resize(count);
    read = in->read_image(0, 0, 0, result.spec.nchannels, type, result.floats.data());
  } else {
    result.bytes.resize(count);
    read = in->read_image(0, 0, 0, result.spec.nchannels, type, result.bytes.data());
  }
  if (!read) ADD_FAILURE() << "cannot read " << path << ": " << in->geterror();
  in->close();
  return result;
}

inline std::string fileContents(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

inline void writeFileContents(const std::string& path, const std::string& contents) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << contents;
}

}  // namespace flypath::image::testing
