#include "image/texture_cache.h"

#include <cmath>
#include <filesystem>
#include <mutex>
#include <vector>

#include <OpenImageIO/texture.h>

#include "core/error.h"

namespace flypath::image {

float srgbToLinear(float encoded) {
  if (encoded <= 0.04045f) return encoded / 12.92f;
  return std::pow((encoded + 0.055f) / 1.055f, 2.4f);
}

struct TextureCache::Impl {
  struct Texture {
    std::string path;
    OIIO::TextureSystem::TextureHandle* handle = nullptr;
    int channels = 3;
    bool srgb = false;
    bool linear = false;  // as asked for by open()
  };
  OIIO::TextureSystem* system = nullptr;
  std::vector<Texture> textures;
  std::mutex mutex;  // open() only; lookups are OIIO's business
};

TextureCache::TextureCache(int maxMemoryMB) : impl_(std::make_unique<Impl>()) {
  impl_->system = OIIO::TextureSystem::create(/*shared=*/false);
  impl_->system->attribute("automip", 1);  // MIP-map untiled, unmipped files in memory
  impl_->system->attribute("autotile", 64);
  impl_->system->attribute("accept_untiled", 1);
  impl_->system->attribute("max_memory_MB", float(maxMemoryMB));
  // Colour as the file stores it, not multiplied by alpha: glTF's base colour and alpha are
  // separate (a cut-out's colour is its colour), and OIIO would premultiply PNG and TIFF.
  impl_->system->attribute("unassociatedalpha", 1);
}

TextureCache::~TextureCache() {
  OIIO::TextureSystem::destroy(impl_->system);
}

int TextureCache::open(const std::string& path, const SourceLoc& where, const std::string& what,
                       bool linear) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  for (std::size_t i = 0; i < impl_->textures.size(); ++i)
    if (impl_->textures[i].path == path && impl_->textures[i].linear == linear) return int(i);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw Error(where, what + " '" + path + "' does not exist");
  Impl::Texture texture;
  texture.path = path;
  const OIIO::ustring name(path);
  texture.handle = impl_->system->get_texture_handle(name);
  const OIIO::ImageSpec* spec =
      texture.handle ? impl_->system->imagespec(texture.handle, nullptr) : nullptr;
  if (!spec) {
    const std::string message = impl_->system->geterror();
    throw Error(where, what + " '" + path + "' cannot be read as an image" +
                           (message.empty() ? std::string() : ": " + message));
  }
  texture.channels = spec->nchannels;
  texture.linear = linear;
  texture.srgb = !linear && !spec->format.is_floating_point();
  impl_->textures.push_back(texture);
  return int(impl_->textures.size() - 1);
}

void TextureCache::lookup(int index, float s, float t, float ds, float dt, float rgb[3],
                          float* alpha) const {
  const Impl::Texture& texture = impl_->textures[std::size_t(index)];
  OIIO::TextureOpt options;
  options.swrap = OIIO::TextureOpt::WrapPeriodic;
  options.twrap = OIIO::TextureOpt::WrapPeriodic;
  // Bilinear within a MIP level (OIIO's default bicubic is not exact at texel centres), and
  // trilinear between levels.
  options.interpmode = OIIO::TextureOpt::InterpBilinear;
  options.mipmode = OIIO::TextureOpt::MipModeTrilinear;
  float value[4] = {0.0f, 0.0f, 0.0f, 1.0f};
  const int channels = texture.channels >= 4 ? 4 : (texture.channels >= 3 ? 3 : 1);
  impl_->system->texture(texture.handle, nullptr, options, s, t, ds, 0.0f, 0.0f, dt, channels,
                         value);
  if (channels == 1) value[1] = value[2] = value[0];
  for (int c = 0; c < 3; ++c) rgb[c] = texture.srgb ? srgbToLinear(value[c]) : value[c];
  if (alpha) *alpha = channels == 4 ? value[3] : 1.0f;
}

TextureCache::Stats TextureCache::stats() const {
  Stats stats;
  long long calls = 0, memory = 0;
  int created = 0;
  impl_->system->getattribute("stat:find_tile_calls", OIIO::TypeDesc::INT64, &calls);
  impl_->system->getattribute("stat:tiles_created", created);
  impl_->system->getattribute("stat:cache_memory_used", OIIO::TypeDesc::INT64, &memory);
  stats.lookups = std::uint64_t(calls);
  stats.tilesCreated = std::uint64_t(created);
  stats.memoryBytes = std::size_t(memory);
  return stats;
}

int TextureCache::textureCount() const {
  return int(impl_->textures.size());
}

}  // namespace flypath::image
