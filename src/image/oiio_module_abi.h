#pragma once

// The boundary between flypath's image library and its OpenImageIO module (flypath_oiio.so),
// the only code that links OpenImageIO. The module is loaded with dlopen when a process first
// reads or writes an image through OpenImageIO (image/oiio_module.h), because loading
// Debian's libOpenImageIO and its ~260 shared libraries costs about 0.3 s of CPU and 130 MB
// of memory, which commands that never touch an image (check, sample, --help) should not pay.
//
// The boundary is plain C: one versioned table of function pointers, plain structs, no C++
// objects and no exceptions across it. Every function of the table catches everything inside
// the module and reports failure as a status and a message; flypath's side turns them back
// into its own exceptions (Error for bad input, IoError for the environment).
//
// The module exports two symbols. FLYPATH_OIIO_MODULE_ENTRY:
//   const FlypathOiioModule* flypath_oiio_module(uint32_t abiVersion);
// returns its table for abiVersion == FLYPATH_OIIO_ABI_VERSION and NULL otherwise.
// FLYPATH_OIIO_MODULE_VERSION_ENTRY:
//   uint32_t flypath_oiio_module_abi_version(void);
// returns the FLYPATH_OIIO_ABI_VERSION it was built with, so that a flypath of another version
// can say which it found (modules of versions 1 and 2 built before it existed lack it).
// Change FLYPATH_OIIO_ABI_VERSION with any change to the table or the types it uses; these
// two functions stay as they are in every version.

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define FLYPATH_OIIO_ABI_VERSION 2u
#define FLYPATH_OIIO_MODULE_ENTRY "flypath_oiio_module"
#define FLYPATH_OIIO_MODULE_VERSION_ENTRY "flypath_oiio_module_abi_version"

// What a function of the table reports.
typedef enum {
  FLYPATH_OIIO_OK = 0,
  FLYPATH_OIIO_BAD_INPUT = 1,    // the file given is not what it must be (flypath's Error)
  FLYPATH_OIIO_ENVIRONMENT = 2,  // a failure of the system or the encoder (flypath's IoError)
} FlypathOiioStatus;

// Text handed back by the module: set() is called at most once per text, before the function
// returns, with bytes that need not end in a NUL. set() must not throw.
typedef struct {
  void* context;
  void (*set)(void* context, const char* text, size_t size);
} FlypathOiioText;

// Pixel and file data types (OIIO::TypeDesc::UINT8, HALF, FLOAT).
typedef enum {
  FLYPATH_OIIO_UINT8 = 1,
  FLYPATH_OIIO_HALF = 2,
  FLYPATH_OIIO_FLOAT = 3,
} FlypathOiioType;

// One attribute of an image's header (ImageSpec::attribute), by kind.
typedef enum {
  FLYPATH_OIIO_ATTRIBUTE_INT = 1,       // intValue
  FLYPATH_OIIO_ATTRIBUTE_DOUBLE = 2,    // doubleValue
  FLYPATH_OIIO_ATTRIBUTE_STRING = 3,    // stringValue
  FLYPATH_OIIO_ATTRIBUTE_MATRIX44 = 4,  // matrix (OIIO::TypeMatrix44, 16 floats)
} FlypathOiioAttributeKind;

typedef struct {
  const char* name;
  int kind;  // FlypathOiioAttributeKind
  int intValue;
  double doubleValue;
  const char* stringValue;
  float matrix[16];
} FlypathOiioAttribute;

// An image to encode in memory: OIIO::ImageOutput::create(format) with an ImageSpec of
// width x height x channels of fileType, the channel names and types when given, then the
// attributes in their order, open(path) on an in-memory IOProxy, write_image(pixelType,
// pixels, xstride), close().
typedef struct {
  const char* format;  // OpenImageIO's plugin name: "openexr", "png", "jpeg", "tiff"
  const char* path;    // the name open() is given (nothing is written there)
  int width;
  int height;
  int channels;
  int fileType;  // FlypathOiioType
  // NULL: OpenImageIO's defaults (R, G, B, A). Otherwise `channels` names and types, and the
  // alpha and depth channels (-1: none).
  const char* const* channelNames;
  const int* channelTypes;  // FlypathOiioType per channel
  int alphaChannel;
  int zChannel;
  const FlypathOiioAttribute* attributes;
  size_t attributeCount;
  int pixelType;  // FlypathOiioType of `pixels`
  const void* pixels;
  ptrdiff_t xstride;       // bytes from one pixel to the next; 0: contiguous
  size_t initialCapacity;  // the memory buffer's first size, in bytes
} FlypathOiioEncodeRequest;

// An encoded file in the module's memory, until freed with bytesFree.
typedef struct FlypathOiioBytes FlypathOiioBytes;

// A float image read by the module into memory that the caller provides: allocate() gets the
// image's size and returns room for width * height * channels floats, or NULL to give up.
typedef struct {
  void* context;
  float* (*allocate)(void* context, int width, int height, int channels);
} FlypathOiioFloatSink;

// A TextureSystem of the module's, one texture in it, and one thread's lookup state in it.
typedef struct FlypathOiioTextures FlypathOiioTextures;
typedef struct FlypathOiioTexture FlypathOiioTexture;
typedef struct FlypathOiioTextureThread FlypathOiioTextureThread;

typedef struct {
  uint32_t abiVersion;             // FLYPATH_OIIO_ABI_VERSION
  uint32_t size;                   // sizeof(FlypathOiioModule)
  const char* openImageIoVersion;  // the library's, as OIIO::openimageio_version() says

  // Encodes `request` in memory. OK: *bytes holds the file. ENVIRONMENT: `message` says why
  // (the whole message, "cannot encode the image: ...").
  int (*encode)(const FlypathOiioEncodeRequest* request, FlypathOiioBytes** bytes,
                FlypathOiioText* message);
  const unsigned char* (*bytesData)(const FlypathOiioBytes* bytes);
  size_t (*bytesSize)(const FlypathOiioBytes* bytes);
  void (*bytesFree)(FlypathOiioBytes* bytes);

  // Whether the reader of `path`'s extension (ImageInput::create(path): no fallback to other
  // readers) opens the file as width x height with `channels` channels (0: any number, but at
  // least one) and decodes every pixel. Returns 1 or 0 and never fails otherwise; the
  // reader's format name goes to `format` when the file opens.
  int (*decodesWhole)(const char* path, int width, int height, int channels,
                      FlypathOiioText* format);

  // Reads the first subimage of `path` (ImageInput::open: any format) as floats into `sink`.
  // BAD_INPUT: `message` is what follows "'<path>' " in flypath's message ("cannot be read as
  // an image: ...", "has no pixels", "cannot be decoded: ...").
  int (*readFloats)(const char* path, FlypathOiioFloatSink* sink, FlypathOiioText* message);

  // Writes width x height RGB floats to `path` with the writer of `format` (an extension
  // without its dot: "exr", "hdr", "pfm"); `compression` may be NULL. ENVIRONMENT: `message`
  // is the whole message ("no writer for .exr", "cannot write the file: ...").
  int (*writeFloatRgb)(const char* format, const char* path, int width, int height,
                       const float* rgb, const char* compression, FlypathOiioText* message);

  // A private TextureSystem (TextureSystem::create(false)) with automip, autotile 64,
  // accept_untiled, unassociatedalpha and max_memory_MB. NULL if it cannot be made.
  FlypathOiioTextures* (*texturesCreate)(float maxMemoryMB);
  void (*texturesDestroy)(FlypathOiioTextures* textures);
  // The handle of `path` and what its spec says. BAD_INPUT: the file cannot be read as an
  // image; `message` is OpenImageIO's reason (possibly empty).
  int (*textureOpen)(FlypathOiioTextures* textures, const char* path, FlypathOiioTexture** texture,
                     int* channels, int* isFloat, FlypathOiioText* message);
  // A Perthread of the TextureSystem's own (TextureSystem::create_thread_info), for the
  // lookups of one thread at a time; NULL if it cannot be made. Destroyed before `textures`.
  FlypathOiioTextureThread* (*textureThreadCreate)(FlypathOiioTextures* textures);
  void (*textureThreadDestroy)(FlypathOiioTextures* textures, FlypathOiioTextureThread* thread);
  // TextureSystem::texture() with periodic wrap, bilinear within a MIP level and trilinear
  // between levels: `channels` (1, 3 or 4) values at (s, t) over the footprint ds x dt into
  // `value`, which holds defaults for what the file lacks. `thread`: the calling thread's
  // Perthread, or NULL (OIIO then finds the thread's own in thread-local storage, a little
  // slower; the same values). Thread-safe; never fails.
  void (*textureLookup)(FlypathOiioTextures* textures, FlypathOiioTexture* texture,
                        FlypathOiioTextureThread* thread, int channels, float s, float t, float ds,
                        float dt, float* value);
  // stat:find_tile_calls, stat:tiles_created, stat:cache_memory_used.
  void (*textureStats)(FlypathOiioTextures* textures, uint64_t* lookups, uint64_t* tilesCreated,
                       uint64_t* memoryBytes);
} FlypathOiioModule;

typedef const FlypathOiioModule* (*FlypathOiioModuleEntry)(uint32_t abiVersion);
typedef uint32_t (*FlypathOiioModuleVersionEntry)(void);

#ifdef __cplusplus
}  // extern "C"
#endif
