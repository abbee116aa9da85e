// libFuzzer target: any bytes as a path file. The loader must answer with flypath::Error (a
// located message) or a valid CameraPath, and a valid path must sample without crashing,
// hanging or producing a non-finite camera. Anything else (a crash, a sanitizer report, an
// escaped exception, a NaN) is a finding.

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "core/error.h"
#include "parse/path_loader.h"
#include "path/frame_sampler.h"

namespace {

bool finite(const glm::dvec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace flypath;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    parse::YamlDocument doc = parse::YamlDocument::fromString(text, "fuzz.yaml");
    const path::CameraPath cameraPath = parse::parseCameraPath(doc);
    // Sampling is linear in the frame count; millions of frames are valid but only slow.
    if (cameraPath.frameCount > 2000) return 0;
    const path::SampledPath sampled = path::samplePath(cameraPath);
    for (const path::CameraFrame& frame : sampled.frames)
      if (!finite(frame.position) || !finite(frame.gaze) || !finite(frame.up)) std::abort();
  } catch (const Error&) {
    // A located error is the expected answer to bad input.
  }
  return 0;
}
