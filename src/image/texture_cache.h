#pragma once

// Texture lookups through OpenImageIO's TextureSystem: its tile cache, MIP-maps (built in
// memory for files that have none: "automip") and filtering, behind a small interface so
// that the renderer needs no OIIO header.
//
// Colour textures in 8- and 16-bit integer formats (PNG, JPEG, TIFF) are sRGB-encoded, as
// glTF's baseColorTexture and OBJ's map_Kd are by convention: the filtered value is decoded
// to linear with the sRGB transfer function (IEC 61966-2-1). Float files (EXR, HDR) are
// linear and returned as they are. (OIIO 2.4's TextureSystem has no colour conversion of its
// own; decoding after filtering is exact for texels seen at or above their resolution and a
// close approximation where a MIP level averages them.)

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "core/source_loc.h"

namespace flypath::image {

// The sRGB electro-optical transfer function: encoded value in [0, 1] to linear.
float srgbToLinear(float encoded);

class TextureCache {
 public:
  // A private TextureSystem (not OIIO's process-wide one), caching at most `maxMemoryMB`,
  // made by the first open(): until then OpenImageIO is not loaded (image/oiio_module.h).
  explicit TextureCache(int maxMemoryMB = 512);
  ~TextureCache();
  TextureCache(const TextureCache&) = delete;
  TextureCache& operator=(const TextureCache&) = delete;

  // Opens `path` (any format OpenImageIO reads) as texture number N (returned; the same file
  // twice gives the same number). Throws Error at `where`, naming `what`, when it does not
  // exist or cannot be read as an image, and IoError when OpenImageIO cannot be loaded. `linear`:
  // the file holds data, not colour (normal and metallic-roughness maps), so 8- and 16-bit values
  // are returned as they are, not decoded from sRGB.
  int open(const std::string& path, const SourceLoc& where, const std::string& what,
           bool linear = false);

  // What the lookups of one thread keep from call to call: OpenImageIO's per-thread info (its
  // micro-cache of the tiles used last). Without one, every lookup first finds the calling
  // thread's own in thread-local storage; a renderer's worker keeps one instead
  // (TextureSystem::create_thread_info). Used by one thread at a time; it must not outlive
  // its cache. The values looked up are the same with or without it.
  class ThreadContext {
   public:
    ~ThreadContext();
    ThreadContext(const ThreadContext&) = delete;
    ThreadContext& operator=(const ThreadContext&) = delete;

   private:
    friend class TextureCache;
    ThreadContext(const TextureCache& cache, void* info) : cache_(cache), info_(info) {}
    const TextureCache& cache_;
    void* info_;  // the module's FlypathOiioTextureThread (an OIIO Perthread), or null
  };
  std::unique_ptr<ThreadContext> threadContext() const;

  // The linear RGB of texture `texture` at (s, t) (s to the right, t down from the top row;
  // both wrap periodically), filtered over a footprint ds x dt in the same units (0: the
  // finest MIP level, bilinear). Also the texture's alpha (1 where it has none). Safe to call
  // from any number of threads at once, each with its own `thread` context or none.
  void lookup(int texture, float s, float t, float ds, float dt, float rgb[3],
              float* alpha = nullptr, ThreadContext* thread = nullptr) const;

  // Whether texture `texture` has an alpha channel (lookup() gives 1 for alpha where not).
  bool hasAlpha(int texture) const;

  struct Stats {
    std::uint64_t lookups = 0;       // tile requests (OIIO's stat:find_tile_calls)
    std::uint64_t tilesCreated = 0;  // misses: tiles read from a file or MIP-mapped
    std::size_t memoryBytes = 0;     // the tile cache's memory now
    double hitRate() const {
      return lookups > 0 ? 1.0 - double(tilesCreated) / double(lookups) : 0.0;
    }
  };
  Stats stats() const;
  int textureCount() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace flypath::image
