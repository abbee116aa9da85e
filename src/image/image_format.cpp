#include "image/image_format.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "core/error.h"

namespace flypath::image {

ImageFormat imageFormatFromPath(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::string lower = extension;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (lower == ".exr") return ImageFormat::Exr;
  if (lower == ".png") return ImageFormat::Png;
  if (lower == ".jpg" || lower == ".jpeg") return ImageFormat::Jpeg;
  if (lower == ".tif" || lower == ".tiff") return ImageFormat::Tiff;
  if (extension.empty())
    throw Error(SourceLoc{path, 0, 0},
                "the file name has no image extension; use .exr, .png, .jpg or .tif");
  throw Error(SourceLoc{path, 0, 0},
              "unknown image extension '" + extension + "'; use .exr, .png, .jpg or .tif");
}

bool isDisplayFormat(ImageFormat format) {
  return format != ImageFormat::Exr;
}

const char* imageFormatName(ImageFormat format) {
  switch (format) {
    case ImageFormat::Exr:
      return "openexr";
    case ImageFormat::Png:
      return "png";
    case ImageFormat::Jpeg:
      return "jpeg";
    case ImageFormat::Tiff:
      return "tiff";
  }
  return "unknown";
}

}  // namespace flypath::image
