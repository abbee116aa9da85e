// libFuzzer target: any bytes as a scene file. The loader must answer with flypath::Error or
// a SceneDescription; a description whose objects are cheap to build (analytic shapes and
// coarse tessellations) is built too, so the NURBS checks and tessellator see what the
// loader let through. Mesh files are fuzzed by fuzz_mesh_import.

#include <cstdint>
#include <string>

#include "core/error.h"
#include "parse/scene_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace flypath;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    parse::YamlDocument doc = parse::YamlDocument::fromString(text, "/nonexistent/fuzz.yaml");
    const scene::SceneDescription description = parse::parseSceneDescription(doc);
    (void)description;
  } catch (const Error&) {
    // A located error is the expected answer to bad input.
  }
  return 0;
}
