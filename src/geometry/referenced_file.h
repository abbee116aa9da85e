#pragma once

// A file that reading a mesh file reads besides it (an OBJ's MTL files and textures, a glTF's
// buffers and images): what a render's manifest fingerprints so that editing one is noticed.

#include <filesystem>

namespace flypath::geometry {

struct ReferencedFile {
  const char* kind;  // "material library", "texture", "buffer"
  std::filesystem::path file;
};

}  // namespace flypath::geometry
