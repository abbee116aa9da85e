// Inside flypath's OpenImageIO module: encoding images in memory, reading and checking files
// (image/oiio_module_abi.h). The calls are the ones image_writer.cpp, image_reader.cpp and
// radiance_image.cpp made before OpenImageIO moved into the module, so the files are the same
// byte for byte.

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <exception>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include "image/oiio_plugin.h"

// The encoded file, owned by the module until bytesFree().
struct FlypathOiioBytes {
  std::unique_ptr<OIIO::Filesystem::IOProxy> memory;
};

namespace flypath::image::oiio_plugin {

namespace {

OIIO::TypeDesc typeDesc(int type) {
  switch (type) {
    case FLYPATH_OIIO_HALF:
      return OIIO::TypeDesc::HALF;
    case FLYPATH_OIIO_FLOAT:
      return OIIO::TypeDesc::FLOAT;
    default:
      return OIIO::TypeDesc::UINT8;
  }
}

// OpenImageIO's message, or a generic one if it left none.
std::string oiioMessage(std::string message) {
  while (!message.empty() && (message.back() == '\n' || message.back() == ' ')) message.pop_back();
  return message.empty() ? std::string("OpenImageIO reported no reason") : message;
}

// The encoder's output in memory: OpenImageIO's IOVecOutput zero-fills its std::vector as it
// grows and copies it byte by byte (a tenth of a piz-compressed frame's encoding); this one
// copies each write once into a buffer that doubles, uninitialized, from a first guess.
class MemoryOutput final : public OIIO::Filesystem::IOProxy {
 public:
  explicit MemoryOutput(size_t initialCapacity)
      : IOProxy("", Write),
        capacity_(std::max<size_t>(initialCapacity, 4096)),
        bytes_(std::make_unique_for_overwrite<unsigned char[]>(capacity_)) {}
  const char* proxytype() const override { return "flypath-memory"; }
  size_t write(const void* buf, size_t size) override {
    const size_t written = pwrite(buf, size, m_pos);
    m_pos += static_cast<int64_t>(written);
    return written;
  }
  size_t pwrite(const void* buf, size_t size, int64_t offset) override {
    if (offset < 0) return 0;
    std::lock_guard<std::mutex> lock(mutex_);
    const size_t end = static_cast<size_t>(offset) + size;
    if (end > capacity_) {
      size_t capacity = capacity_;
      while (capacity < end) capacity *= 2;
      auto grown = std::make_unique_for_overwrite<unsigned char[]>(capacity);
      std::memcpy(grown.get(), bytes_.get(), size_);
      bytes_ = std::move(grown);
      capacity_ = capacity;
    }
    // A seek past the end (OpenEXR does not, but IOProxy allows it) leaves zeros between.
    if (static_cast<size_t>(offset) > size_)
      std::memset(bytes_.get() + size_, 0, static_cast<size_t>(offset) - size_);
    std::memcpy(bytes_.get() + offset, buf, size);
    size_ = std::max(size_, end);
    return size;
  }
  size_t size() const override { return size_; }
  const unsigned char* data() const { return bytes_.get(); }

 private:
  size_t capacity_;
  size_t size_ = 0;
  std::unique_ptr<unsigned char[]> bytes_;
  std::mutex mutex_;
};

void setAttribute(OIIO::ImageSpec& spec, const FlypathOiioAttribute& attribute) {
  switch (attribute.kind) {
    case FLYPATH_OIIO_ATTRIBUTE_INT:
      spec.attribute(attribute.name, attribute.intValue);
      break;
    case FLYPATH_OIIO_ATTRIBUTE_DOUBLE:
      spec.attribute(attribute.name, OIIO::TypeDesc::DOUBLE, &attribute.doubleValue);
      break;
    case FLYPATH_OIIO_ATTRIBUTE_STRING:
      spec.attribute(attribute.name, std::string(attribute.stringValue));
      break;
    case FLYPATH_OIIO_ATTRIBUTE_MATRIX44:
      spec.attribute(attribute.name, OIIO::TypeMatrix44, attribute.matrix);
      break;
  }
}

// Clears this thread's OpenImageIO error: its next message must not carry an old one.
void clearError() {
  OIIO::geterror();
}

}  // namespace

int encode(const FlypathOiioEncodeRequest* request, FlypathOiioBytes** bytes,
           FlypathOiioText* message) try {
  *bytes = nullptr;
  const OIIO::TypeDesc fileType = typeDesc(request->fileType);
  OIIO::ImageSpec spec(request->width, request->height, request->channels, fileType);
  if (request->channelNames) {
    spec.channelnames.assign(request->channelNames, request->channelNames + request->channels);
    spec.channelformats.clear();
    for (int c = 0; c < request->channels; ++c)
      spec.channelformats.push_back(typeDesc(request->channelTypes[c]));
    spec.alpha_channel = request->alphaChannel;
    spec.z_channel = request->zChannel;
  }
  for (size_t i = 0; i < request->attributeCount; ++i) setAttribute(spec, request->attributes[i]);

  auto memory = std::make_unique<MemoryOutput>(request->initialCapacity);
  {
    std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(request->format);
    if (!out) {
      setText(message, "cannot encode the image: OpenImageIO has no " +
                           std::string(request->format) +
                           " writer: " + oiioMessage(OIIO::geterror()));
      return FLYPATH_OIIO_ENVIRONMENT;
    }
    if (!out->set_ioproxy(memory.get())) {
      setText(message, "cannot encode the image: " + oiioMessage(out->geterror()));
      return FLYPATH_OIIO_ENVIRONMENT;
    }
    bool encodedWhole = out->open(request->path, spec);
    if (encodedWhole)
      encodedWhole = out->write_image(
          typeDesc(request->pixelType), request->pixels,
          request->xstride != 0 ? OIIO::stride_t(request->xstride) : OIIO::AutoStride);
    encodedWhole = out->close() && encodedWhole;
    const std::string reason = out->geterror();
    if (!encodedWhole) {
      setText(message, "cannot encode the image: " + oiioMessage(reason));
      return FLYPATH_OIIO_ENVIRONMENT;
    }
  }
  *bytes = new FlypathOiioBytes{std::move(memory)};
  return FLYPATH_OIIO_OK;
} catch (const std::exception& e) {
  setText(message, std::string("cannot encode the image: ") + e.what());
  return FLYPATH_OIIO_ENVIRONMENT;
} catch (...) {
  setText(message, "cannot encode the image: an unknown exception in the OpenImageIO module");
  return FLYPATH_OIIO_ENVIRONMENT;
}

const unsigned char* bytesData(const FlypathOiioBytes* bytes) {
  return static_cast<const MemoryOutput*>(bytes->memory.get())->data();
}

size_t bytesSize(const FlypathOiioBytes* bytes) {
  return bytes->memory->size();
}

void bytesFree(FlypathOiioBytes* bytes) {
  delete bytes;
}

int decodesWhole(const char* path, int width, int height, int channels,
                 FlypathOiioText* format) try {
  // The reader of the file's extension only: ImageInput::open() falls back to every other
  // reader on a file its own rejects, and would accept, say, a .png that is really a TIFF.
  std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::create(path);
  OIIO::ImageSpec opened;
  if (!in || !in->open(path, opened)) {
    if (in) in->geterror();
    clearError();
    return 0;
  }
  const OIIO::ImageSpec& spec = in->spec();
  bool complete = spec.width == width && spec.height == height &&
                  (channels == 0 || spec.nchannels == channels) && spec.nchannels > 0;
  if (complete) {
    // Every pixel decodes: a file cut in its pixel data fails here, in every format.
    std::vector<float> pixels(static_cast<std::size_t>(spec.width) *
                              static_cast<std::size_t>(spec.height) *
                              static_cast<std::size_t>(spec.nchannels));
    complete = in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, pixels.data());
    if (!complete) in->geterror();  // clear it (only then: asking creates an entry)
  }
  setText(format, in->format_name());
  in->close();
  return complete ? 1 : 0;
} catch (...) {
  return 0;
}

int readFloats(const char* path, FlypathOiioFloatSink* sink, FlypathOiioText* message) try {
  std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::open(path);
  if (!in) {
    const std::string reason = OIIO::geterror();
    setText(message,
            "cannot be read as an image" + (reason.empty() ? std::string() : ": " + reason));
    return FLYPATH_OIIO_BAD_INPUT;
  }
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.width < 1 || spec.height < 1 || spec.nchannels < 1) {
    setText(message, "has no pixels");
    return FLYPATH_OIIO_BAD_INPUT;
  }
  float* pixels = sink->allocate(sink->context, spec.width, spec.height, spec.nchannels);
  if (!pixels) {
    setText(message, "cannot be decoded: no memory for its pixels");
    return FLYPATH_OIIO_ENVIRONMENT;
  }
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, pixels)) {
    setText(message, "cannot be decoded: " + in->geterror());
    return FLYPATH_OIIO_BAD_INPUT;
  }
  in->close();
  return FLYPATH_OIIO_OK;
} catch (const std::exception& e) {
  setText(message, std::string("cannot be decoded: ") + e.what());
  return FLYPATH_OIIO_ENVIRONMENT;
} catch (...) {
  setText(message, "cannot be decoded: an unknown exception in the OpenImageIO module");
  return FLYPATH_OIIO_ENVIRONMENT;
}

int writeFloatRgb(const char* format, const char* path, int width, int height, const float* rgb,
                  const char* compression, FlypathOiioText* message) try {
  std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(format);
  if (!out) {
    clearError();
    setText(message, "no writer for ." + std::string(format));
    return FLYPATH_OIIO_ENVIRONMENT;
  }
  OIIO::ImageSpec spec(width, height, 3, OIIO::TypeDesc::FLOAT);
  if (compression) spec.attribute("compression", compression);
  if (!out->open(path, spec) || !out->write_image(OIIO::TypeDesc::FLOAT, rgb) || !out->close()) {
    setText(message, "cannot write the file: " + out->geterror());
    return FLYPATH_OIIO_ENVIRONMENT;
  }
  return FLYPATH_OIIO_OK;
} catch (const std::exception& e) {
  setText(message, std::string("cannot write the file: ") + e.what());
  return FLYPATH_OIIO_ENVIRONMENT;
} catch (...) {
  setText(message, "cannot write the file: an unknown exception in the OpenImageIO module");
  return FLYPATH_OIIO_ENVIRONMENT;
}

}  // namespace flypath::image::oiio_plugin
