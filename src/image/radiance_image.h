#pragma once

// Reading a high-dynamic-range image (an environment map) as linear float RGB.

#include <string>
#include <vector>

#include "core/source_loc.h"

namespace flypath::image {

// Linear RGB in float, 3 channels per pixel, row 0 at the top of the image.
struct RadianceImage {
  int width = 0;
  int height = 0;
  std::vector<float> rgb;  // width * height * 3
};

// Reads the first subimage of `path` (any format OpenImageIO reads: EXR, HDR, PFM, TIFF, PNG
// ...) as float RGB. One channel is taken as grey; a fourth and further channels (alpha) are
// dropped. 8- and 16-bit files are decoded as OpenImageIO decodes them (their values / max),
// without any colour-space conversion: an environment map should be a linear HDR file. Throws
// Error at `where`, naming `what` and the file, when it cannot be opened or decoded (with
// OpenImageIO's message).
RadianceImage readRadianceImage(const std::string& path, const SourceLoc& where,
                                const std::string& what);

// The image of `width` x `height` RGB floats `rgb` (row 0 at the top) as a float EXR, PFM or
// HDR file chosen by the extension, written whole or not at all (core/atomic_file.h). Throws
// Error for an extension that cannot hold HDR values and IoError for a failed write.
void writeRadianceImage(const std::string& path, const RadianceImage& image);

}  // namespace flypath::image
