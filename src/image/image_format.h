#pragma once

// Which file format a frame is written in: it follows the file name's extension.

#include <string>

namespace flypath::image {

enum class ImageFormat {
  Exr,   // .exr: linear, half or float, alpha optional; the camera in the header
  Png,   // .png: tone-mapped, sRGB-encoded 8-bit, alpha optional
  Jpeg,  // .jpg, .jpeg: tone-mapped, sRGB-encoded 8-bit, never alpha
  Tiff,  // .tif, .tiff: tone-mapped, sRGB-encoded 8-bit, alpha optional
};

// The format of `path` from its extension, case-insensitively (.EXR is .exr). Throws Error
// located at `path` for any other extension, or none: "unknown image extension '.bmpx'; use
// .exr, .png, .jpg or .tif".
ImageFormat imageFormatFromPath(const std::string& path);

// Whether the format stores display values (tone-mapped, sRGB, 8-bit) rather than linear
// radiance.
bool isDisplayFormat(ImageFormat format);

// The name OpenImageIO knows the format's plugin by (also the short name for messages):
// "openexr", "png", "jpeg", "tiff".
const char* imageFormatName(ImageFormat format);

}  // namespace flypath::image
