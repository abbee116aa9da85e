#pragma once

// Checking frames already on disk, for --resume.

#include <string>

namespace flypath::image {

// True if `path` is a whole image: OpenImageIO opens it and decodes every pixel, it is
// `width` x `height` with `channels` channels (0: any number), and its structure ends where
// the format says (PNG's IEND chunk, JPEG's end-of-image marker, every TIFF directory, tag
// value and strip inside the file; libpng, libjpeg and libtiff read files cut there without
// an error). False for a missing, truncated, corrupt or differently sized file, never an
// exception for the file (the caller renders the frame again); IoError only when OpenImageIO
// itself cannot be loaded (image/oiio_module.h).
bool isCompleteImage(const std::string& path, int width, int height, int channels = 0);

}  // namespace flypath::image
