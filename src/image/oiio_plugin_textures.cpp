// Inside flypath's OpenImageIO module: texture lookups through a private TextureSystem
// (image/oiio_module_abi.h; image/texture_cache.h says what flypath makes of them).

#include <cstdint>
#include <exception>
#include <string>

#include <OpenImageIO/texture.h>

#include "image/oiio_plugin.h"

struct FlypathOiioTextures {
  OIIO::TextureSystem* system = nullptr;
};

namespace flypath::image::oiio_plugin {

namespace {

OIIO::TextureSystem::TextureHandle* handleOf(FlypathOiioTexture* texture) {
  return reinterpret_cast<OIIO::TextureSystem::TextureHandle*>(texture);
}

OIIO::TextureSystem::Perthread* perthreadOf(FlypathOiioTextureThread* thread) {
  return reinterpret_cast<OIIO::TextureSystem::Perthread*>(thread);
}

}  // namespace

FlypathOiioTextures* texturesCreate(float maxMemoryMB) try {
  auto* textures = new FlypathOiioTextures;
  textures->system = OIIO::TextureSystem::create(/*shared=*/false);
  if (!textures->system) {
    delete textures;
    return nullptr;
  }
  textures->system->attribute("automip", 1);  // MIP-map untiled, unmipped files in memory
  textures->system->attribute("autotile", 64);
  textures->system->attribute("accept_untiled", 1);
  textures->system->attribute("max_memory_MB", maxMemoryMB);
  // Colour as the file stores it, not multiplied by alpha: glTF's base colour and alpha are
  // separate (a cut-out's colour is its colour), and OIIO would premultiply PNG and TIFF.
  textures->system->attribute("unassociatedalpha", 1);
  return textures;
} catch (...) {
  return nullptr;
}

void texturesDestroy(FlypathOiioTextures* textures) {
  if (!textures) return;
  try {
    OIIO::TextureSystem::destroy(textures->system);
  } catch (...) {
  }
  delete textures;
}

int textureOpen(FlypathOiioTextures* textures, const char* path, FlypathOiioTexture** texture,
                int* channels, int* isFloat, FlypathOiioText* message) try {
  const OIIO::ustring name(path);
  OIIO::TextureSystem::TextureHandle* handle = textures->system->get_texture_handle(name);
  const OIIO::ImageSpec* spec = handle ? textures->system->imagespec(handle, nullptr) : nullptr;
  if (!spec) {
    setText(message, textures->system->geterror());
    return FLYPATH_OIIO_BAD_INPUT;
  }
  *texture = reinterpret_cast<FlypathOiioTexture*>(handle);
  *channels = spec->nchannels;
  *isFloat = spec->format.is_floating_point() ? 1 : 0;
  return FLYPATH_OIIO_OK;
} catch (const std::exception& e) {
  setText(message, e.what());
  return FLYPATH_OIIO_ENVIRONMENT;
} catch (...) {
  setText(message, "an unknown exception in the OpenImageIO module");
  return FLYPATH_OIIO_ENVIRONMENT;
}

FlypathOiioTextureThread* textureThreadCreate(FlypathOiioTextures* textures) try {
  return reinterpret_cast<FlypathOiioTextureThread*>(textures->system->create_thread_info());
} catch (...) {
  return nullptr;
}

void textureThreadDestroy(FlypathOiioTextures* textures, FlypathOiioTextureThread* thread) {
  if (!thread) return;
  try {
    textures->system->destroy_thread_info(perthreadOf(thread));
  } catch (...) {
  }
}

void textureLookup(FlypathOiioTextures* textures, FlypathOiioTexture* texture,
                   FlypathOiioTextureThread* thread, int channels, float s, float t, float ds,
                   float dt, float* value) try {
  OIIO::TextureOpt options;
  options.swrap = OIIO::TextureOpt::WrapPeriodic;
  options.twrap = OIIO::TextureOpt::WrapPeriodic;
  // Bilinear within a MIP level (OIIO's default bicubic is not exact at texel centres), and
  // trilinear between levels.
  options.interpmode = OIIO::TextureOpt::InterpBilinear;
  options.mipmode = OIIO::TextureOpt::MipModeTrilinear;
  textures->system->texture(handleOf(texture), perthreadOf(thread), options, s, t, ds, 0.0f, 0.0f,
                            dt, channels, value);
} catch (...) {
}

void textureStats(FlypathOiioTextures* textures, uint64_t* lookups, uint64_t* tilesCreated,
                  uint64_t* memoryBytes) try {
  long long calls = 0, memory = 0;
  int created = 0;
  textures->system->getattribute("stat:find_tile_calls", OIIO::TypeDesc::INT64, &calls);
  textures->system->getattribute("stat:tiles_created", created);
  textures->system->getattribute("stat:cache_memory_used", OIIO::TypeDesc::INT64, &memory);
  *lookups = uint64_t(calls);
  *tilesCreated = uint64_t(created);
  *memoryBytes = uint64_t(memory);
} catch (...) {
  *lookups = *tilesCreated = *memoryBytes = 0;
}

}  // namespace flypath::image::oiio_plugin
