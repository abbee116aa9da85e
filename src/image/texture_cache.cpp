#include "image/texture_cache.h"

#include <cmath>
#include <filesystem>
#include <mutex>
#include <vector>

#include "core/error.h"
#include "image/oiio_module.h"

namespace flypath::image {

float srgbToLinear(float encoded) {
  if (encoded <= 0.04045f) return encoded / 12.92f;
  return std::pow((encoded + 0.055f) / 1.055f, 2.4f);
}

struct TextureCache::Impl {
  struct Texture {
    std::string path;
    FlypathOiioTexture* handle = nullptr;
    int channels = 3;
    bool srgb = false;
    bool linear = false;  // as asked for by open()
  };
  float maxMemoryMB = 512.0f;
  // The module and its TextureSystem, made by the first open(): a renderer of a scene without
  // textures never loads OpenImageIO.
  const FlypathOiioModule* oiio = nullptr;
  FlypathOiioTextures* system = nullptr;
  std::vector<Texture> textures;
  mutable std::mutex mutex;  // open() and stats(); lookups are OIIO's business
};

TextureCache::TextureCache(int maxMemoryMB) : impl_(std::make_unique<Impl>()) {
  impl_->maxMemoryMB = float(maxMemoryMB);
}

TextureCache::~TextureCache() {
  if (impl_->system) impl_->oiio->texturesDestroy(impl_->system);
}

int TextureCache::open(const std::string& path, const SourceLoc& where, const std::string& what,
                       bool linear) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  for (std::size_t i = 0; i < impl_->textures.size(); ++i)
    if (impl_->textures[i].path == path && impl_->textures[i].linear == linear) return int(i);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw Error(where, what + " '" + path + "' does not exist");
  if (!impl_->system) {
    const FlypathOiioModule& oiio = oiioModule();
    impl_->system = oiio.texturesCreate(impl_->maxMemoryMB);
    if (!impl_->system)
      throw IoError(where,
                    "OpenImageIO cannot make a texture system for " + what + " '" + path + "'");
    impl_->oiio = &oiio;
  }
  Impl::Texture texture;
  texture.path = path;
  int isFloat = 0;
  OiioText message;
  const int status = impl_->oiio->textureOpen(impl_->system, path.c_str(), &texture.handle,
                                              &texture.channels, &isFloat, message.sink());
  if (status == FLYPATH_OIIO_ENVIRONMENT)
    throw IoError(where, what + " '" + path + "' cannot be read: " + message.text());
  if (status != FLYPATH_OIIO_OK)
    throw Error(where, what + " '" + path + "' cannot be read as an image" +
                           (message.text().empty() ? std::string() : ": " + message.text()));
  texture.linear = linear;
  texture.srgb = !linear && !isFloat;
  impl_->textures.push_back(texture);
  return int(impl_->textures.size() - 1);
}

TextureCache::ThreadContext::~ThreadContext() {
  if (info_)
    cache_.impl_->oiio->textureThreadDestroy(cache_.impl_->system,
                                             static_cast<FlypathOiioTextureThread*>(info_));
}

std::unique_ptr<TextureCache::ThreadContext> TextureCache::threadContext() const {
  // No texture open yet, so no TextureSystem: lookups without a context until there is one.
  void* info = nullptr;
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    if (impl_->system) info = impl_->oiio->textureThreadCreate(impl_->system);
  }
  return std::unique_ptr<ThreadContext>(new ThreadContext(*this, info));
}

void TextureCache::lookup(int index, float s, float t, float ds, float dt, float rgb[3],
                          float* alpha, ThreadContext* thread) const {
  const Impl::Texture& texture = impl_->textures[std::size_t(index)];
  float value[4] = {0.0f, 0.0f, 0.0f, 1.0f};
  const int channels = texture.channels >= 4 ? 4 : (texture.channels >= 3 ? 3 : 1);
  impl_->oiio->textureLookup(
      impl_->system, texture.handle,
      thread ? static_cast<FlypathOiioTextureThread*>(thread->info_) : nullptr, channels, s, t, ds,
      dt, value);
  if (channels == 1) value[1] = value[2] = value[0];
  for (int c = 0; c < 3; ++c) rgb[c] = texture.srgb ? srgbToLinear(value[c]) : value[c];
  if (alpha) *alpha = channels == 4 ? value[3] : 1.0f;
}

TextureCache::Stats TextureCache::stats() const {
  Stats stats;
  std::lock_guard<std::mutex> lock(impl_->mutex);
  if (!impl_->system) return stats;
  std::uint64_t lookups = 0, created = 0, memory = 0;
  impl_->oiio->textureStats(impl_->system, &lookups, &created, &memory);
  stats.lookups = lookups;
  stats.tilesCreated = created;
  stats.memoryBytes = std::size_t(memory);
  return stats;
}

bool TextureCache::hasAlpha(int texture) const {
  return impl_->textures[std::size_t(texture)].channels >= 4;
}

int TextureCache::textureCount() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return int(impl_->textures.size());
}

}  // namespace flypath::image
