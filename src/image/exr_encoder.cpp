#include "image/exr_encoder.h"

#include <Imath/ImathMatrix.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfDoubleAttribute.h>
#include <OpenEXR/ImfFloatAttribute.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfIO.h>
#include <OpenEXR/ImfIntAttribute.h>
#include <OpenEXR/ImfMatrixAttribute.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <OpenEXR/ImfThreading.h>
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <stdexcept>

namespace flypath::image {

namespace {

// OpenEXR's output into memory. Imf::OutputFile writes its line offset table last, seeking
// back to the place it left for it.
class MemoryStream final : public Imf::OStream {
 public:
  explicit MemoryStream(std::size_t capacity) : Imf::OStream("memory") { bytes_.reserve(capacity); }
  void write(const char c[], int n) override {
    const std::size_t end = position_ + std::size_t(n);
    if (end > bytes_.size()) bytes_.resize(end);
    std::memcpy(bytes_.data() + position_, c, std::size_t(n));
    position_ = end;
  }
  std::uint64_t tellp() override { return position_; }
  void seekp(std::uint64_t position) override { position_ = std::size_t(position); }
  std::vector<unsigned char> take() { return std::move(bytes_); }

 private:
  std::vector<unsigned char> bytes_;
  std::size_t position_ = 0;
};

// The compression and its level from "name" or "name:level".
void setCompression(Imf::Header& header, const std::string& text) {
  const std::size_t colon = text.find(':');
  const std::string name = text.substr(0, colon);
  static const std::pair<const char*, Imf::Compression> kNames[] = {
      {"none", Imf::NO_COMPRESSION},   {"rle", Imf::RLE_COMPRESSION},
      {"zips", Imf::ZIPS_COMPRESSION}, {"zip", Imf::ZIP_COMPRESSION},
      {"piz", Imf::PIZ_COMPRESSION},   {"pxr24", Imf::PXR24_COMPRESSION},
      {"b44", Imf::B44_COMPRESSION},   {"b44a", Imf::B44A_COMPRESSION},
      {"dwaa", Imf::DWAA_COMPRESSION}, {"dwab", Imf::DWAB_COMPRESSION}};
  const auto known = std::find_if(std::begin(kNames), std::end(kNames),
                                  [&](const auto& entry) { return name == entry.first; });
  if (known == std::end(kNames)) throw std::runtime_error("unknown EXR compression '" + text + "'");
  header.compression() = known->second;
  const bool dwa = name == "dwaa" || name == "dwab";
  // OpenEXR's default DWA level; OpenImageIO records the level in the header as well.
  const int level = colon != std::string::npos ? std::stoi(text.substr(colon + 1)) : dwa ? 45 : 0;
  if (dwa) {
    header.dwaCompressionLevel() = float(level);
    header.insert("dwaCompressionLevel", Imf::FloatAttribute(float(level)));
  } else if (level > 0) {
    header.zipCompressionLevel() = level;
  }
}

void addAttribute(Imf::Header& header, const ExrAttribute& attribute) {
  const char* name = attribute.name.c_str();
  if (const int* i = std::get_if<int>(&attribute.value)) {
    header.insert(name, Imf::IntAttribute(*i));
  } else if (const double* d = std::get_if<double>(&attribute.value)) {
    header.insert(name, Imf::DoubleAttribute(*d));
  } else if (const std::string* s = std::get_if<std::string>(&attribute.value)) {
    header.insert(name, Imf::StringAttribute(*s));
  } else {
    const std::array<float, 16>& m = std::get<std::array<float, 16>>(attribute.value);
    header.insert(
        name, Imf::M44fAttribute(Imath::M44f(m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8],
                                             m[9], m[10], m[11], m[12], m[13], m[14], m[15])));
  }
}

}  // namespace

std::vector<unsigned char> encodeExr(const ExrEncodeRequest& request) {
  Imf::Header header(request.width, request.height);
  setCompression(header, request.compression);
  for (const ExrAttribute& attribute : request.attributes) addAttribute(header, attribute);
  Imf::FrameBuffer frameBuffer;
  for (const ExrChannel& channel : request.channels) {
    const Imf::PixelType type = channel.half ? Imf::HALF : Imf::FLOAT;
    header.channels().insert(channel.name, Imf::Channel(type));
    frameBuffer.insert(channel.name,
                       Imf::Slice(type, static_cast<char*>(const_cast<void*>(channel.base)),
                                  channel.xStride, channel.xStride * std::size_t(request.width)));
  }
  // OpenEXR's blocks go to its global pool of threads, which must have as many.
  if (request.threads > 0 && Imf::globalThreadCount() < request.threads)
    Imf::setGlobalThreadCount(request.threads);
  MemoryStream stream(request.initialCapacity);
  {
    Imf::OutputFile file(stream, header, request.threads);
    file.setFrameBuffer(frameBuffer);
    file.writePixels(request.height);
  }  // the destructor writes the line offset table
  return stream.take();
}

}  // namespace flypath::image
