#pragma once

// Encoding an EXR file in memory with OpenEXR's own library (Imf::OutputFile), without
// OpenImageIO: frames written as EXR then never load OpenImageIO's module and the ~260
// libraries behind it (about 0.3 s of CPU and 120 MB of memory in every render's start-up,
// image/oiio_module.h). The file is byte for byte the one OpenImageIO 2.4's EXR writer gives
// for the same pixels and header (tests/image/exr_encoder_test.cpp compares the two): a
// single-part scanline file, lines in increasing y, and OpenEXR's default window, aspect and
// screen attributes.

#include <array>
#include <cstddef>
#include <string>
#include <variant>
#include <vector>

namespace flypath::image {

// One channel of the file: its name, whether it is stored as half (else 32-bit float), and
// where its values are: pixel (x, y) at base + (y * width + x) * xStride bytes, of the type
// it is stored as (uint16_t halves or floats).
struct ExrChannel {
  std::string name;
  bool half = true;
  const void* base = nullptr;
  std::size_t xStride = 0;
};

// A header attribute: an int, a double, a string, or a 4x4 float matrix (M44f, row-major
// Imath order).
struct ExrAttribute {
  std::string name;
  std::variant<int, double, std::string, std::array<float, 16>> value;
};

struct ExrEncodeRequest {
  int width = 0;
  int height = 0;
  std::vector<ExrChannel> channels;
  // none, rle, zip, zips, piz, pxr24, b44, b44a, dwaa, dwab, optionally with a level as
  // image_writer.h's parseExrCompression() returns it (zip:1 ... zip:9, dwaa:45).
  std::string compression = "piz";
  std::vector<ExrAttribute> attributes;
  // OpenEXR's worker threads for the line blocks' compression (0: the calling thread only);
  // its global pool grows to this many (Imf::setGlobalThreadCount) and stays so.
  int threads = 0;
  // A first guess at the file's size, so that the buffer is rarely copied as it grows.
  std::size_t initialCapacity = 0;
};

// The bytes of the EXR file. Throws std::runtime_error with OpenEXR's message when OpenEXR
// refuses the request (its exceptions are std::exception's).
std::vector<unsigned char> encodeExr(const ExrEncodeRequest& request);

}  // namespace flypath::image
