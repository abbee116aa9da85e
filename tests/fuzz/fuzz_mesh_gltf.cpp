// libFuzzer target: any bytes as a glTF 2.0 file, through importGltfScene (the JSON checked by
// geometry/gltf_facts, then parsed by Assimp, node transforms applied, turned to z-up). Bytes
// that begin with the binary container's magic "glTF" are written as a .glb, others as a
// .gltf. importGltfScene must answer with flypath::Error or parts whose meshes pass
// meshProblem (finite, indices in range, no degenerate triangle).
//
// The file goes in a scratch folder of this process (memory-backed /dev/shm when present),
// and TMPDIR points at a folder inside it: a .glb's embedded images are written under the
// temporary folder (mesh_import.cpp), so the folder is emptied after every input.

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>
#include <unistd.h>

#include "core/error.h"
#include "geometry/mesh_import.h"

namespace {

namespace fs = std::filesystem;

struct Scratch {
  fs::path folder, temporary;
  Scratch() {
    const fs::path base = fs::is_directory("/dev/shm") ? fs::path("/dev/shm") : fs::temp_directory_path();
    folder = base / ("flypath-fuzz-gltf-" + std::to_string(::getpid()));
    temporary = folder / "tmp";
    fs::create_directories(temporary);
    ::setenv("TMPDIR", temporary.c_str(), 1);
  }
  ~Scratch() {
    std::error_code ignored;
    fs::remove_all(folder, ignored);
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace flypath;
  static const Scratch scratch;
  const bool binary = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
  const fs::path file = scratch.folder / (binary ? "input.glb" : "input.gltf");
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    const geometry::ImportedModel model = geometry::importGltfScene(file, {}, true);
    for (const geometry::MeshPart& part : model.parts)
      if (auto problem = geometry::meshProblem(part.mesh)) {
        std::fprintf(stderr, "importGltfScene returned a bad mesh: %s\n", problem->c_str());
        std::abort();
      }
  } catch (const Error&) {
    // A located error is the expected answer to a malformed file.
  }
  std::error_code ignored;
  fs::remove(file, ignored);
  for (const fs::directory_entry& entry : fs::directory_iterator(scratch.temporary, ignored))
    fs::remove_all(entry.path(), ignored);
  return 0;
}
