#pragma once

// A file that reading a mesh file reads besides it (an OBJ's MTL files and textures, a glTF's
// buffers and images): what a render's manifest fingerprints so that editing one is noticed.

#include <algorithm>
#include <filesystem>
#include <system_error>
#include <vector>

namespace flypath::geometry {

struct ReferencedFile {
  const char* kind;  // "material library", "texture", "buffer"
  std::filesystem::path file;
};

// Adds `path` to `files` as `kind` if it is a regular file and not there yet (a reader that
// cannot find a file it names reports that itself).
inline void addReferencedFile(std::vector<ReferencedFile>& files, const char* kind,
                              const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return;
  if (std::any_of(files.begin(), files.end(),
                  [&](const ReferencedFile& seen) { return seen.file == path; }))
    return;
  files.push_back(ReferencedFile{kind, path});
}

}  // namespace flypath::geometry
