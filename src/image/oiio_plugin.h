#pragma once

// Inside the OpenImageIO module only (flypath_oiio.so; image/oiio_module_abi.h): the
// functions of its table, each catching everything (nothing leaves the module as an
// exception). Not part of flypath_image.

#include <string>

#include "image/oiio_module_abi.h"

namespace flypath::image::oiio_plugin {

// Hands `text` to the caller's sink, if there is one.
void setText(FlypathOiioText* sink, const std::string& text);

int encode(const FlypathOiioEncodeRequest* request, FlypathOiioBytes** bytes,
           FlypathOiioText* message);
const unsigned char* bytesData(const FlypathOiioBytes* bytes);
size_t bytesSize(const FlypathOiioBytes* bytes);
void bytesFree(FlypathOiioBytes* bytes);

int decodesWhole(const char* path, int width, int height, int channels, FlypathOiioText* format);
int readFloats(const char* path, FlypathOiioFloatSink* sink, FlypathOiioText* message);
int writeFloatRgb(const char* format, const char* path, int width, int height, const float* rgb,
                  const char* compression, FlypathOiioText* message);

FlypathOiioTextures* texturesCreate(float maxMemoryMB);
void texturesDestroy(FlypathOiioTextures* textures);
int textureOpen(FlypathOiioTextures* textures, const char* path, FlypathOiioTexture** texture,
                int* channels, int* isFloat, FlypathOiioText* message);
FlypathOiioTextureThread* textureThreadCreate(FlypathOiioTextures* textures);
void textureThreadDestroy(FlypathOiioTextures* textures, FlypathOiioTextureThread* thread);
void textureLookup(FlypathOiioTextures* textures, FlypathOiioTexture* texture,
                   FlypathOiioTextureThread* thread, int channels, float s, float t, float ds,
                   float dt, float* value);
void textureStats(FlypathOiioTextures* textures, uint64_t* lookups, uint64_t* tilesCreated,
                  uint64_t* memoryBytes);

}  // namespace flypath::image::oiio_plugin
