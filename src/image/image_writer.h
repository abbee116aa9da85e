#pragma once

// Writing one frame through OpenImageIO, whole or not at all.

#include <string>
#include <string_view>

#include <glm/mat4x4.hpp>

#include "core/source_loc.h"
#include "image/float_image.h"
#include "image/tone_map.h"

namespace flypath::image {

enum class ExrPixelType { Half, Float };

struct ImageWriteOptions {
  // Write the alpha channel (.exr, .png, .tif; .jpg has none). Without it the frame is
  // composited over black.
  bool alpha = true;
  // .exr only. Half is plenty for rendered radiance (11 significant bits, up to 65504) at a
  // third of the size and of the encoding time of float (image_benchmark).
  ExrPixelType exrPixelType = ExrPixelType::Half;
  // .exr only: none, rle, zip, zips, piz, pxr24, b44, b44a, dwaa or dwab, optionally with a
  // level: zip:1 ... zip:9 (zip, zips), dwaa:45 (dwaa, dwab; higher is smaller and lossier).
  // piz (lossless: a Haar wavelet and Huffman coding, in OpenEXR since 1.0) encodes a
  // 1280x720 frame in about 40% (noisy) to 60% (clean) of zip's CPU time (zip's cost is
  // zlib's deflate, which Debian's OpenEXR 3.1 uses), and its files are 8% smaller than zip's
  // for noisy frames, up to 2.6x larger for noise-free ones (image_benchmark); zip (level 4)
  // is the smallest lossless choice for clean frames.
  std::string exrCompression = "piz";
  // .exr only: OpenEXR's threads compressing the file's blocks of lines beside the calling
  // thread (0 or 1: the calling thread alone). The bytes are the same on any number.
  int exrThreads = 0;
  // .png only: the zlib level, 0 (store) ... 9 (smallest), lossless at every level. 3 writes a
  // 1280x720 frame about twice as fast as libpng's default 6, for a file 3% (noisy frames) to
  // 35% (clean frames) larger (image_benchmark).
  int pngCompressionLevel = 3;
  // .jpg only: 1 ... 100. Chroma is subsampled 4:2:0 (libjpeg's default).
  int jpegQuality = 95;
  // .png, .jpg, .tif: see tone_map.h.
  ToneMapSettings toneMap;
};

// What the frame header records (EXR; the other formats keep what they can).
struct FrameMetadata {
  glm::dmat4 worldFromCamera{1.0};  // path/camera_frame.h: x right, y up, looking down -z
  double fovYDegrees = 50.0;        // vertical field of view, edge to edge of the image
  int frame = 0;                    // the frame number, as in `flypath sample`
  double timeSeconds = 0.0;
  int samplesPerPixel = 0;
  unsigned long long seed = 0;
  std::string version;  // flypath's version
  // The exposure of the tone-mapped formats, in stops, and whether it was metered (auto) or
  // fixed; EXR pixels are linear radiance and carry it for compositing.
  double exposureStops = 0.0;
  bool exposureMetered = false;
};

// Writes `film` to `path` in the format of its extension (image_format.h).
//
// .exr: linear radiance, half or float, RGB or RGBA (associated alpha, as OpenEXR defines),
// the chosen compression, and in the header
//   worldToCamera  (OIIO "worldtocamera") exrCameraFromWorld() below, M44f
//   worldToScreen  (OIIO "worldtoscreen") screenFromWorld() below, M44f
//   worldToNDC     (OIIO "worldtoNDC")    ndcFromWorld() below, M44f
//   flypath:frame (int), flypath:time (double, seconds), flypath:spp (int), flypath:seed
//   (string: the decimal seed, since OpenEXR has no 64-bit integer attribute),
//   flypath:version (string), flypath:exposure (double, stops), flypath:exposure_mode
//   ("auto" or "fixed"), and Software ("flypath <version>").
// PNG keeps only text: flypath:exposure there is the stops as text ("%.17g"), beside
// flypath:exposure_mode, flypath:seed, flypath:version and Software.
// Imath matrices act on row vectors (p' = p M); a glm matrix acts on column vectors, and its
// column-major storage is exactly the row-major storage of the transposed Imath matrix, so
// the 16 numbers are written in glm's memory order.
// Extra channels (FloatImage::extraNames, the AOVs) follow R G B (A) in 32-bit float, with
// `Z` as the depth channel; an image of extra channels alone has no R G B (A).
// .png, .jpg, .tif: 8-bit, tone-mapped and sRGB-encoded by tone_map.h, straight alpha (PNG,
// TIFF) or none (JPEG), tagged as sRGB; PNG with the chosen zlib level, TIFF zip
// (lossless) compressed, JPEG at the chosen quality.
//
// The image is encoded in memory, then written to a temporary file in the target's folder
// (core/atomic_file.h), flushed to the disk (fsync) and renamed over `path` when complete, so
// `path` is either the previous file or the complete new one, never a part; every write is
// checked by flypath itself, since OpenImageIO 2.4's PNG writer misses failed writes and
// libjpeg exits the process on one.
// Throws Error located at `path` for an unknown extension or invalid options, and IoError
// located at `path` for a failure of the environment (missing or unwritable folder, full
// disk: "cannot write the file: No space left on device") or of the encoder (with
// OpenImageIO's message); the temporary file is removed.
void writeImage(const std::string& path, const FloatImage& film, const ImageWriteOptions& options,
                const FrameMetadata& metadata);

// Throws Error located at `loc` if an option is outside its range or the EXR compression is
// unknown (OpenImageIO would silently fall back to zip).
void validateWriteOptions(const ImageWriteOptions& options, const SourceLoc& loc);

// Checks an EXR compression as typed on the command line (see ImageWriteOptions) and returns
// it lower-cased. Throws Error located at `loc`.
std::string parseExrCompression(std::string_view text,
                                const SourceLoc& loc = SourceLoc{"--exr-compression", 0, 0});

// The camera matrices of the EXR header, as column-vector glm matrices.
//
// OpenEXR's camera space (ImfStandardAttributes.h, the same as RenderMan's) is left-handed:
// x right, y up and +z the viewing direction, so objects in front have positive z. flypath's
// camera space looks down -z; the two differ by the sign of z:
//   exrCameraFromWorld = diag(1, 1, -1, 1) * inverse(worldFromCamera).
glm::dmat4 exrCameraFromWorld(const glm::dmat4& worldFromCamera);

// Screen space, following OIIO's "worldtoscreen" (stdmetadata: the projection of the view
// onto [-1, 1] x [-1, 1]): after the homogeneous divide, x = -1 ... 1 is the left to the right
// edge of the image and y = -1 ... 1 the bottom to the top edge; with tanY = tan(fovY / 2)
// and aspect = width / height (square pixels),
//   x_s = x_c / (z_c aspect tanY),  y_s = y_c / (z_c tanY),  z_s = 1 / z_c,
// for a point (x_c, y_c, z_c) in OpenEXR camera space (z_c > 0 in front). The depth 1 / z_c
// (an infinite far plane, no near plane) keeps the matrix invertible without inventing clip
// planes the renderer does not have:
//   screenFromWorld = P * exrCameraFromWorld,
//   P = [1/(aspect tanY) 0 0 0; 0 1/tanY 0 0; 0 0 0 1; 0 0 1 0]   (rows).
glm::dmat4 screenFromWorld(const glm::dmat4& worldFromCamera, double fovYDegrees, double aspect);

// OpenEXR's standard worldToNDC: NDC (0, 0) is the top-left and (1, 1) the bottom-right
// corner of the display window, y down: x_n = (x_s + 1) / 2, y_n = (1 - y_s) / 2, z_n = z_s.
glm::dmat4 ndcFromWorld(const glm::dmat4& worldFromCamera, double fovYDegrees, double aspect);

}  // namespace flypath::image
