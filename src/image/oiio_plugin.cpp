// The entry point of flypath's OpenImageIO module (flypath_oiio.so): the table of
// image/oiio_module_abi.h, filled with the functions of oiio_plugin_files.cpp and
// oiio_plugin_textures.cpp.

#include "image/oiio_plugin.h"

#include <string>

#include <OpenImageIO/imageio.h>

namespace flypath::image::oiio_plugin {

void setText(FlypathOiioText* sink, const std::string& text) {
  if (sink && sink->set) sink->set(sink->context, text.data(), text.size());
}

namespace {

const FlypathOiioModule* table() {
  // The library loaded, not the headers built against: 20407 is 2.4.7.
  static const std::string version = [] {
    const int v = OIIO::openimageio_version();
    return std::to_string(v / 10000) + "." + std::to_string(v / 100 % 100) + "." +
           std::to_string(v % 100);
  }();
  static const FlypathOiioModule module = {
      FLYPATH_OIIO_ABI_VERSION,
      static_cast<uint32_t>(sizeof(FlypathOiioModule)),
      version.c_str(),
      &encode,
      &bytesData,
      &bytesSize,
      &bytesFree,
      &decodesWhole,
      &readFloats,
      &writeFloatRgb,
      &texturesCreate,
      &texturesDestroy,
      &textureOpen,
      &textureThreadCreate,
      &textureThreadDestroy,
      &textureLookup,
      &textureStats,
  };
  return &module;
}

}  // namespace

}  // namespace flypath::image::oiio_plugin

extern "C" __attribute__((visibility("default"))) const FlypathOiioModule* flypath_oiio_module(
    uint32_t abiVersion) {
  if (abiVersion != FLYPATH_OIIO_ABI_VERSION) return nullptr;
  return flypath::image::oiio_plugin::table();
}

extern "C" __attribute__((visibility("default"))) uint32_t flypath_oiio_module_abi_version() {
  return FLYPATH_OIIO_ABI_VERSION;
}
