#include "image/image_reader.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <system_error>
#include <vector>

#include "image/oiio_module.h"

namespace flypath::image {

namespace {

using Bytes = std::vector<unsigned char>;

Bytes readWholeFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return Bytes(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

bool endsWith(const Bytes& bytes, std::initializer_list<unsigned char> tail) {
  return bytes.size() >= tail.size() &&
         std::equal(tail.begin(), tail.end(), bytes.end() - static_cast<long>(tail.size()));
}

// A classic TIFF's structure lies inside the file: every image file directory, every tag
// value stored outside its entry, every strip and tile. libtiff reads a TIFF cut anywhere
// after its pixel data without complaint (the tag values at the end come back as garbage), so
// reading the pixels alone does not prove the file whole. BigTIFF (which OpenImageIO writes
// only for files over 4 GiB) is not checked.
bool tiffStructureIsInside(const Bytes& file) {
  if (file.size() < 8) return false;
  const bool little = file[0] == 'I' && file[1] == 'I';
  if (!little && !(file[0] == 'M' && file[1] == 'M')) return false;
  const std::uint64_t size = file.size();
  auto u16 = [&](std::uint64_t at) -> std::uint32_t {
    return little ? file[at] | (file[at + 1] << 8) : (file[at] << 8) | file[at + 1];
  };
  auto u32 = [&](std::uint64_t at) -> std::uint32_t {
    return little ? u16(at) | (u16(at + 2) << 16) : (u16(at) << 16) | u16(at + 2);
  };
  if (u16(2) == 43) return true;  // BigTIFF
  if (u16(2) != 42) return false;

  auto typeSize = [](std::uint32_t type) -> std::uint64_t {
    switch (type) {
      case 3:
      case 8:
        return 2;  // SHORT, SSHORT
      case 4:
      case 9:
      case 11:
      case 13:
        return 4;  // LONG, SLONG, FLOAT, IFD
      case 5:
      case 10:
      case 12:
        return 8;  // RATIONAL, SRATIONAL, DOUBLE
      default:
        return 1;  // BYTE, ASCII, UNDEFINED, ...
    }
  };
  std::uint64_t directory = u32(4);
  for (int directories = 0; directory != 0; ++directories) {
    if (directories == 64 || directory + 2 > size) return false;  // a loop, or cut
    const std::uint64_t count = u16(directory);
    if (directory + 2 + 12 * count + 4 > size) return false;
    // Where the strips or tiles are, and how long: offsets tag -> (entry, lengths entry).
    std::uint64_t offsetsEntry = 0, lengthsEntry = 0;
    for (std::uint64_t i = 0; i < count; ++i) {
      const std::uint64_t entry = directory + 2 + 12 * i;
      const std::uint32_t tag = u16(entry), type = u16(entry + 2);
      const std::uint64_t values = u32(entry + 4), bytes = values * typeSize(type);
      if (bytes > 4 && u32(entry + 8) + bytes > size) return false;
      if (tag == 273 || tag == 324) offsetsEntry = entry;  // StripOffsets, TileOffsets
      if (tag == 279 || tag == 325) lengthsEntry = entry;  // StripByteCounts, TileByteCounts
    }
    if (offsetsEntry != 0 && lengthsEntry != 0) {
      auto value = [&](std::uint64_t entry, std::uint64_t index) -> std::uint64_t {
        const std::uint64_t values = u32(entry + 4);
        const bool isShort = u16(entry + 2) == 3;
        const std::uint64_t base = values * (isShort ? 2 : 4) > 4 ? u32(entry + 8) : entry + 8;
        return isShort ? u16(base + 2 * index) : u32(base + 4 * index);
      };
      const std::uint64_t chunks = u32(offsetsEntry + 4);
      if (u32(lengthsEntry + 4) != chunks) return false;
      for (std::uint64_t i = 0; i < chunks; ++i)
        if (value(offsetsEntry, i) + value(lengthsEntry, i) > size) return false;
    }
    directory = u32(directory + 2 + 12 * count);
  }
  return true;
}

// What the pixels alone cannot show: the end of the file. libpng and libjpeg stop reading at
// the last pixel, so a file cut in its final chunk or marker reads "successfully".
bool structureIsComplete(const std::string& format, const Bytes& file) {
  if (format == "png")  // the IEND chunk: length 0, "IEND", its CRC
    return endsWith(file, {0, 0, 0, 0, 'I', 'E', 'N', 'D', 0xAE, 0x42, 0x60, 0x82});
  if (format == "jpeg") return endsWith(file, {0xFF, 0xD9});  // EOI
  if (format == "tiff") return tiffStructureIsInside(file);
  return true;  // OpenEXR's reader checks its offset table against the file
}

}  // namespace

bool isCompleteImage(const std::string& path, int width, int height, int channels) {
  std::error_code code;
  if (!std::filesystem::is_regular_file(path, code)) return false;

  // The pixels through OpenImageIO (the module's decodesWhole: the reader of the file's
  // extension only, every pixel decoded), then what they cannot show.
  OiioText format;
  const bool complete =
      oiioModule().decodesWhole(path.c_str(), width, height, channels, format.sink()) != 0;
  return complete && structureIsComplete(format.text(), readWholeFile(path));
}

}  // namespace flypath::image
