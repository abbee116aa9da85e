#include "image/radiance_image.h"

#include <cstdio>
#include <filesystem>
#include <memory>

#include <OpenImageIO/imageio.h>

#include "core/atomic_file.h"
#include "core/error.h"

namespace flypath::image {

RadianceImage readRadianceImage(const std::string& path, const SourceLoc& where,
                                const std::string& what) {
  std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::open(path);
  if (!in) {
    std::string message = OIIO::geterror();
    throw Error(where, what + " '" + path + "' cannot be read as an image" +
                           (message.empty() ? std::string() : ": " + message));
  }
  const OIIO::ImageSpec& spec = in->spec();
  RadianceImage image;
  image.width = spec.width;
  image.height = spec.height;
  const int channels = spec.nchannels;
  if (image.width < 1 || image.height < 1 || channels < 1)
    throw Error(where, what + " '" + path + "' has no pixels");
  std::vector<float> pixels(std::size_t(image.width) * std::size_t(image.height) *
                            std::size_t(channels));
  if (!in->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, pixels.data())) {
    const std::string message = in->geterror();
    throw Error(where, what + " '" + path + "' cannot be decoded: " + message);
  }
  in->close();
  const std::size_t count = std::size_t(image.width) * std::size_t(image.height);
  image.rgb.resize(3 * count);
  for (std::size_t i = 0; i < count; ++i)
    for (int c = 0; c < 3; ++c)
      image.rgb[3 * i + c] = pixels[i * channels + (channels >= 3 ? c : 0)];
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
  std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(extension.substr(1));
  if (!out) throw IoError(SourceLoc{path, 0, 0}, "no writer for " + extension);
  OIIO::ImageSpec spec(image.width, image.height, 3, OIIO::TypeDesc::FLOAT);
  if (extension == ".exr") spec.attribute("compression", "zip");
  if (!out->open(temporary, spec) || !out->write_image(OIIO::TypeDesc::FLOAT, image.rgb.data()) ||
      !out->close()) {
    const std::string message = out->geterror();
    throw IoError(SourceLoc{path, 0, 0}, "cannot write the file: " + message);
  }
  renameReplacing(temporary, path);
  cleanup.keep = true;
}

}  // namespace flypath::image
