#include "image/image_writer.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <deque>
#include <fcntl.h>
#include <filesystem>
#include <memory>
#include <numbers>
#include <unistd.h>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"
#include "image/exr_encoder.h"
#include "image/half_pixels.h"
#include "image/image_format.h"
#include "image/oiio_module.h"

namespace flypath::image {

namespace {

namespace fs = std::filesystem;

[[noreturn]] void throwWriteError(const std::string& path, const std::string& reason) {
  throw IoError(SourceLoc{path, 0, 0}, "cannot write the file: " + reason);
}

// A clearer message for the common mistake than open()'s "No such file or directory".
void checkFolder(const std::string& path) {
  const fs::path folder = fs::path(path).parent_path();
  if (folder.empty()) return;
  std::error_code code;
  const fs::file_status status = fs::status(folder, code);
  if (!fs::exists(status))
    throwWriteError(path, "the folder " + folder.string() + " does not exist");
  if (!fs::is_directory(status)) throwWriteError(path, folder.string() + " is not a folder");
}

// Writes `bytes` to `path` whole or not at all: a temporary file beside it (O_EXCL: never
// someone else's), every write() checked (a full disk fails here, as ENOSPC), fsync()ed
// (some file systems, NFS among them, report a full disk only then; and a crash after the
// rename must not leave an empty frame under its final name), closed, and renamed over
// `path`. On any failure the temporary file is removed and IoError names `path` and errno.
void writeFileAtomically(const std::string& path, const unsigned char* bytes, size_t size) {
  const std::string temporaryPath = temporaryPathFor(path);
  const int fd = ::open(temporaryPath.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) throwWriteError(path, std::strerror(errno));
  int failure = 0;
  for (size_t done = 0; done < size && failure == 0;) {
    const ssize_t n = ::write(fd, bytes + done, size - done);
    if (n > 0)
      done += static_cast<size_t>(n);
    else if (n < 0 && errno != EINTR)
      failure = errno;
  }
  if (failure == 0 && ::fsync(fd) != 0) failure = errno;
  if (::close(fd) != 0 && failure == 0) failure = errno;
  if (failure != 0) {
    std::remove(temporaryPath.c_str());
    throwWriteError(path, std::strerror(failure));
  }
  try {
    renameReplacing(temporaryPath, path);
  } catch (...) {
    std::remove(temporaryPath.c_str());
    throw;
  }
}

// The header's attributes, in the order they are set (OpenImageIO's ImageSpec::attribute;
// a name set again keeps its first place), with the strings they point to.
class Attributes {
 public:
  void attribute(const char* name, int value) {
    add(name, FLYPATH_OIIO_ATTRIBUTE_INT).intValue = value;
  }
  void attribute(const char* name, double value) {
    add(name, FLYPATH_OIIO_ATTRIBUTE_DOUBLE).doubleValue = value;
  }
  void attribute(const char* name, std::string value) {
    strings_.push_back(std::move(value));
    add(name, FLYPATH_OIIO_ATTRIBUTE_STRING).stringValue = strings_.back().c_str();
  }
  void attribute(const char* name, const char* value) { attribute(name, std::string(value)); }
  void matrix(const char* name, const glm::dmat4& m) {
    // glm's column-major storage is the row-major storage of Imath's row-vector matrix.
    FlypathOiioAttribute& added = add(name, FLYPATH_OIIO_ATTRIBUTE_MATRIX44);
    for (int column = 0; column < 4; ++column)
      for (int row = 0; row < 4; ++row)
        added.matrix[4 * column + row] = static_cast<float>(m[column][row]);
  }
  const std::vector<FlypathOiioAttribute>& list() const { return list_; }

 private:
  FlypathOiioAttribute& add(const char* name, int kind) {
    FlypathOiioAttribute attribute{};
    attribute.name = name;
    attribute.kind = kind;
    return list_.emplace_back(attribute);
  }
  std::vector<FlypathOiioAttribute> list_;
  std::deque<std::string> strings_;  // stable addresses
};

void setMetadata(Attributes& spec, const FloatImage& film, const FrameMetadata& metadata,
                 ImageFormat format) {
  const double aspect = static_cast<double>(film.width) / static_cast<double>(film.height);
  spec.matrix("worldtocamera", exrCameraFromWorld(metadata.worldFromCamera));
  spec.matrix("worldtoscreen",
              screenFromWorld(metadata.worldFromCamera, metadata.fovYDegrees, aspect));
  spec.matrix("worldtoNDC", ndcFromWorld(metadata.worldFromCamera, metadata.fovYDegrees, aspect));
  spec.attribute("flypath:frame", metadata.frame);
  spec.attribute("flypath:time", metadata.timeSeconds);
  spec.attribute("flypath:spp", metadata.samplesPerPixel);
  spec.attribute("flypath:seed", std::to_string(metadata.seed));
  spec.attribute("flypath:version", metadata.version);
  spec.attribute("flypath:exposure_mode", metadata.exposureMetered ? "auto" : "fixed");
  // PNG keeps only text attributes: the stops as text there (read back exactly, %.17g).
  if (format == ImageFormat::Png) {
    char stops[32];
    std::snprintf(stops, sizeof stops, "%.17g", metadata.exposureStops);
    spec.attribute("flypath:exposure", std::string(stops));
  } else {
    spec.attribute("flypath:exposure", metadata.exposureStops);
  }
  spec.attribute("Software", "flypath " + metadata.version);
  // OpenEXR stamps a capture date (capDate) on every file unless one is given, which would
  // make two renders of the same frame differ. A frame depends on its inputs only, so it
  // carries the epoch instead: frames are byte-identical wherever and whenever rendered.
  spec.attribute("DateTime", "1970:01:01 00:00:00");
}

// The EXR file of `film` with the header `attributes` (OpenImageIO's names, mapped as its EXR
// writer maps them), encoded by OpenEXR: colour in half (from `halves`, RGBA like the film,
// or converted here) or float, extra channels in float.
std::vector<unsigned char> encodeExrFile(const FloatImage& film,
                                         const std::vector<FlypathOiioAttribute>& attributes,
                                         bool half, int colourChannels, size_t initialCapacity,
                                         int threads, const SourceLoc& loc) {
  ExrEncodeRequest request;
  request.threads = threads > 1 ? threads : 0;
  request.width = film.width;
  request.height = film.height;
  request.initialCapacity = initialCapacity;
  for (const FlypathOiioAttribute& attribute : attributes) {
    const std::string name = attribute.name;
    if (name == "compression") {
      request.compression = attribute.stringValue;
      continue;
    }
    if (name.rfind("oiio:", 0) == 0) continue;  // OpenImageIO's own, not written
    // OpenImageIO's names of OpenEXR's standard attributes.
    const std::string exrName = name == "worldtocamera"   ? "worldToCamera"
                                : name == "worldtoscreen" ? "worldToScreen"
                                : name == "worldtoNDC"    ? "worldToNDC"
                                : name == "DateTime"      ? "capDate"
                                                          : name;
    switch (attribute.kind) {
      case FLYPATH_OIIO_ATTRIBUTE_INT:
        request.attributes.push_back({exrName, attribute.intValue});
        break;
      case FLYPATH_OIIO_ATTRIBUTE_DOUBLE:
        request.attributes.push_back({exrName, attribute.doubleValue});
        break;
      case FLYPATH_OIIO_ATTRIBUTE_STRING:
        request.attributes.push_back({exrName, std::string(attribute.stringValue)});
        break;
      case FLYPATH_OIIO_ATTRIBUTE_MATRIX44: {
        std::array<float, 16> m;
        std::copy(attribute.matrix, attribute.matrix + 16, m.begin());
        request.attributes.push_back({exrName, m});
        break;
      }
    }
  }
  std::vector<std::uint16_t> halves;  // RGBA, 4 per pixel like the film
  if (colourChannels > 0 && half) {
    halves.resize(film.pixels.size());
    floatsToHalves(film.pixels.data(), halves.data(), film.pixels.size());
  }
  static const char* const kColourNames[] = {"R", "G", "B", "A"};
  for (int c = 0; c < colourChannels; ++c) {
    if (half)
      request.channels.push_back({kColourNames[c], true, halves.data() + c,
                                  FloatImage::kChannels * sizeof(std::uint16_t)});
    else
      request.channels.push_back(
          {kColourNames[c], false, film.pixels.data() + c, FloatImage::kChannels * sizeof(float)});
  }
  const size_t extras = film.extraNames.size();
  for (size_t c = 0; c < extras; ++c)
    request.channels.push_back(
        {film.extraNames[c], false, film.extraValues.data() + c, extras * sizeof(float)});
  try {
    return encodeExr(request);
  } catch (const std::exception& e) {
    throw IoError(loc, std::string("cannot encode the image: ") + e.what());
  }
}

bool isValidExrCompression(const std::string& text) {
  const size_t colon = text.find(':');
  const std::string name = text.substr(0, colon);
  static const char* const kNames[] = {"none",  "rle", "zip",  "zips", "piz",
                                       "pxr24", "b44", "b44a", "dwaa", "dwab"};
  if (std::find_if(std::begin(kNames), std::end(kNames),
                   [&](const char* known) { return name == known; }) == std::end(kNames))
    return false;
  if (colon == std::string::npos) return true;
  const std::string level = text.substr(colon + 1);
  if (level.empty() || level.size() > 9 ||
      !std::all_of(level.begin(), level.end(), [](unsigned char c) { return std::isdigit(c); }))
    return false;
  const int value = std::stoi(level);
  if (name == "zip" || name == "zips") return value >= 1 && value <= 9;
  if (name == "dwaa" || name == "dwab") return value >= 1;
  return false;  // the other methods take no level
}

}  // namespace

std::string parseExrCompression(std::string_view text, const SourceLoc& loc) {
  std::string lower(text);
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (!isValidExrCompression(lower))
    throw Error(loc, "unknown EXR compression '" + std::string(text) +
                         "'; use none, rle, zip, zips, piz, pxr24, b44, b44a, dwaa or dwab "
                         "(zip:1 to zip:9 and dwaa:45 set a level)");
  return lower;
}

void validateWriteOptions(const ImageWriteOptions& options, const SourceLoc& loc) {
  parseExrCompression(options.exrCompression, loc);
  if (options.pngCompressionLevel < 0 || options.pngCompressionLevel > 9)
    throw Error(loc, "the PNG compression level " + std::to_string(options.pngCompressionLevel) +
                         " is outside 0-9");
  if (options.jpegQuality < 1 || options.jpegQuality > 100)
    throw Error(loc,
                "the JPEG quality " + std::to_string(options.jpegQuality) + " is outside 1-100");
  if (!std::isfinite(options.toneMap.exposureStops))
    throw Error(loc, "the exposure must be a finite number of stops");
}

glm::dmat4 exrCameraFromWorld(const glm::dmat4& worldFromCamera) {
  glm::dmat4 flipZ(1.0);
  flipZ[2][2] = -1.0;
  return flipZ * glm::inverse(worldFromCamera);
}

glm::dmat4 screenFromWorld(const glm::dmat4& worldFromCamera, double fovYDegrees, double aspect) {
  const double tanY = std::tan(0.5 * fovYDegrees * std::numbers::pi / 180.0);
  glm::dmat4 projection(0.0);  // glm: projection[column][row]
  projection[0][0] = 1.0 / (aspect * tanY);
  projection[1][1] = 1.0 / tanY;
  projection[3][2] = 1.0;  // z' = w = 1, so z_s = 1 / z_c after the divide
  projection[2][3] = 1.0;  // w' = z_c
  return projection * exrCameraFromWorld(worldFromCamera);
}

glm::dmat4 ndcFromWorld(const glm::dmat4& worldFromCamera, double fovYDegrees, double aspect) {
  // x_n = (x_s + 1) / 2 and y_n = (1 - y_s) / 2 are affine, so they fold into the
  // homogeneous matrix: X_n = (X_s + W) / 2, Y_n = (W - Y_s) / 2.
  glm::dmat4 ndcFromScreen(1.0);
  ndcFromScreen[0][0] = 0.5;
  ndcFromScreen[3][0] = 0.5;
  ndcFromScreen[1][1] = -0.5;
  ndcFromScreen[3][1] = 0.5;
  return ndcFromScreen * screenFromWorld(worldFromCamera, fovYDegrees, aspect);
}

void writeImage(const std::string& path, const FloatImage& film, const ImageWriteOptions& options,
                const FrameMetadata& metadata) {
  // Check the request first: no file is touched for a bad extension, option or film.
  const ImageFormat format = imageFormatFromPath(path);
  const SourceLoc loc{path, 0, 0};
  validateWriteOptions(options, loc);
  const size_t pixelCount =
      static_cast<size_t>(std::max(film.width, 0)) * static_cast<size_t>(std::max(film.height, 0));
  const bool colour = !film.pixels.empty() || film.extraNames.empty();
  if (film.width <= 0 || film.height <= 0 ||
      (colour && film.pixels.size() != pixelCount * FloatImage::kChannels))
    throw Error(loc, "cannot write an image of " + std::to_string(film.width) + " x " +
                         std::to_string(film.height) + " pixels from " +
                         std::to_string(film.pixels.size()) + " values");
  if (film.extraValues.size() != pixelCount * film.extraNames.size())
    throw Error(loc, "cannot write " + std::to_string(film.extraNames.size()) +
                         " extra channels of " + std::to_string(pixelCount) + " pixels from " +
                         std::to_string(film.extraValues.size()) + " values");
  if (!film.extraNames.empty() && format != ImageFormat::Exr)
    throw Error(loc, "only EXR files hold extra channels (AOVs); write them to an .exr file");
  checkFolder(path);

  const bool alpha = options.alpha && format != ImageFormat::Jpeg;
  const int colourChannels = colour ? (alpha ? 4 : 3) : 0;
  Attributes spec;
  setMetadata(spec, film, metadata, format);
  if (format == ImageFormat::Exr) {
    // Through OpenEXR itself, the bytes OpenImageIO's writer gave (image/exr_encoder.h), with
    // the halves converted here (half_pixels.h: F16C, the bits OpenImageIO's conversion gave,
    // at a tenth of its cost). In memory first, then written and checked by flypath (below).
    spec.attribute("compression", parseExrCompression(options.exrCompression, loc));
    const bool half = options.exrPixelType == ExrPixelType::Half;
    const size_t channels = static_cast<size_t>(colourChannels) + film.extraNames.size();
    const std::vector<unsigned char> bytes = encodeExrFile(
        film, spec.list(), half, colourChannels,
        pixelCount * channels * (half ? sizeof(std::uint16_t) : sizeof(float)) + (64u << 10),
        options.exrThreads, loc);
    writeFileAtomically(path, bytes.data(), bytes.size());
    return;
  }

  // The display values of the other formats, through OpenImageIO.
  const DisplayImage display = toneMapImage(film, options.toneMap, alpha);
  FlypathOiioEncodeRequest request{};
  request.format = imageFormatName(format);
  request.path = path.c_str();
  request.width = film.width;
  request.height = film.height;
  request.channels = colourChannels;
  request.fileType = FLYPATH_OIIO_UINT8;
  switch (format) {
    case ImageFormat::Exr:
      break;
    case ImageFormat::Png:
      spec.attribute("png:compressionLevel", options.pngCompressionLevel);
      break;
    case ImageFormat::Jpeg:
      spec.attribute("Compression", "jpeg:" + std::to_string(options.jpegQuality));
      spec.attribute("jpeg:subsampling", "4:2:0");
      break;
    case ImageFormat::Tiff:
      spec.attribute("compression", "zip");
      // OpenImageIO 2.4 cannot write TIFF's Exif directory through an IOProxy (it reports
      // "failed TIFFWriteCustomDirectory()"); flypath writes no Exif data anyway.
      spec.attribute("tiff:write_exif", 0);
      break;
  }
  spec.attribute("oiio:ColorSpace", "sRGB");
  // The display values already have straight alpha; without this PNG and TIFF output would
  // divide the color by alpha a second time.
  if (alpha) spec.attribute("oiio:UnassociatedAlpha", 1);

  // Encode into memory, then write the bytes ourselves. OpenImageIO 2.4 does not check every
  // write: its PNG writer reports success for a file cut short by a full disk, and libjpeg's
  // default error handler exit()s the process on a failed write. In memory nothing can fail
  // half way, and the file I/O below checks every call. The buffer starts with room for the
  // file uncompressed (and its header), so that it is not copied as it grows; only the pages
  // written are ever touched.
  request.initialCapacity = pixelCount * static_cast<size_t>(colourChannels) + (64u << 10);
  request.attributes = spec.list().data();
  request.attributeCount = spec.list().size();
  request.pixelType = FLYPATH_OIIO_UINT8;
  request.pixels = display.pixels.data();
  const FlypathOiioModule& oiio = oiioModule();
  FlypathOiioBytes* encoded = nullptr;
  OiioText message;
  if (oiio.encode(&request, &encoded, message.sink()) != FLYPATH_OIIO_OK)
    throw IoError(loc, message.text());
  const std::unique_ptr<FlypathOiioBytes, void (*)(FlypathOiioBytes*)> bytes(encoded,
                                                                             oiio.bytesFree);
  writeFileAtomically(path, oiio.bytesData(encoded), oiio.bytesSize(encoded));
}

}  // namespace flypath::image
