#include "image/radiance_image.h"

#include <cstdio>
#include <filesystem>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"
#include "image/oiio_module.h"

namespace flypath::image {

RadianceImage readRadianceImage(const std::string& path, const SourceLoc& where,
                                const std::string& what) {
  struct Pixels {
    int width = 0, height = 0, channels = 0;
    std::vector<float> values;
  } pixels;
  FlypathOiioFloatSink sink{
      &pixels, [](void* context, int width, int height, int channels) -> float* {
        try {
          Pixels& to = *static_cast<Pixels*>(context);
          to.width = width;
          to.height = height;
          to.channels = channels;
          to.values.resize(std::size_t(width) * std::size_t(height) * std::size_t(channels));
          return to.values.data();
        } catch (...) {
          return nullptr;
        }
      }};
  OiioText message;
  const int status = oiioModule().readFloats(path.c_str(), &sink, message.sink());
  if (status == FLYPATH_OIIO_ENVIRONMENT)
    throw IoError(where, what + " '" + path + "' " + message.text());
  if (status != FLYPATH_OIIO_OK) throw Error(where, what + " '" + path + "' " + message.text());
  RadianceImage image;
  image.width = pixels.width;
  image.height = pixels.height;
  const int channels = pixels.channels;
  const std::size_t count = std::size_t(image.width) * std::size_t(image.height);
  image.rgb.resize(3 * count);
  for (std::size_t i = 0; i < count; ++i)
    for (int c = 0; c < 3; ++c)
      image.rgb[3 * i + c] = pixels.values[i * channels + (channels >= 3 ? c : 0)];
  return image;
}

void writeRadianceImage(const std::string& path, const RadianceImage& image) {
  const std::string extension = std::filesystem::path(path).extension().string();
  if (extension != ".exr" && extension != ".hdr" && extension != ".pfm")
    throw Error(SourceLoc{path, 0, 0},
                "an environment map is written as .exr, .hdr or .pfm (formats that hold "
                "radiance above 1), not '" +
                    extension + "'");
  const std::string temporary = temporaryPathFor(path);
  struct Remove {
    std::string path;
    bool keep = false;
    ~Remove() {
      if (!keep) std::remove(path.c_str());
    }
  } cleanup{temporary};
  // The temporary name ends in .tmp-...: the writer is chosen by the target's extension.
  OiioText message;
  if (oiioModule().writeFloatRgb(extension.substr(1).c_str(), temporary.c_str(), image.width,
                                 image.height, image.rgb.data(),
                                 extension == ".exr" ? "zip" : nullptr,
                                 message.sink()) != FLYPATH_OIIO_OK)
    throw IoError(SourceLoc{path, 0, 0}, message.text());
  renameReplacing(temporary, path);
  cleanup.keep = true;
}

}  // namespace flypath::image
