// libFuzzer target: any bytes as a mesh file, OBJ or PLY (FLYPATH_FUZZ_MESH_EXTENSION, set
// per target in CMake). importMesh must answer with flypath::Error or a mesh that passes
// meshProblem (finite, indices in range, no degenerate triangle).

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "core/error.h"
#include "geometry/mesh_import.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace flypath;
  // Assimp reads files; one scratch file per process in memory-backed /dev/shm when present.
  static const std::string file = [] {
    const std::filesystem::path folder = std::filesystem::is_directory("/dev/shm")
                                             ? "/dev/shm"
                                             : std::filesystem::temp_directory_path();
    return (folder / ("flypath-fuzz-" + std::to_string(::getpid()) + FLYPATH_FUZZ_MESH_EXTENSION))
        .string();
  }();
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    const geometry::ImportedMesh imported = geometry::importMesh(file);
    // What import returns must be renderable: finite, in range, no degenerate triangle.
    if (auto problem = geometry::meshProblem(imported.mesh)) {
      std::fprintf(stderr, "importMesh returned a bad mesh: %s\n", problem->c_str());
      std::abort();
    }
  } catch (const Error&) {
    // A located error is the expected answer to a malformed file.
  }
  std::remove(file.c_str());
  return 0;
}
