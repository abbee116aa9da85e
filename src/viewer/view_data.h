#pragma once

// What the path view's page shows, as data: the sampled cameras frame by frame, the curve and
// its glyphs, and the scene's triangles decimated to a budget and packed as binary.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "geometry/triangle_mesh.h"
#include "path/camera_path.h"
#include "path/frame_sampler.h"

namespace flypath::viewer {

// The triangle budget of the scene in a view unless --max-triangles says otherwise.
inline constexpr std::size_t kDefaultMaxTriangles = 300'000;

struct ViewObject {
  std::string name;
  const geometry::TriangleMesh* mesh = nullptr;  // world space
  glm::dvec3 color{0.8};                         // linear albedo
  glm::dvec3 emission{0.0};                      // linear radiance (a lamp)
};

struct ViewInput {
  std::string pathFile;   // as the user named it, for the title
  std::string sceneFile;  // empty without a scene
  const path::CameraPath* path = nullptr;
  const path::SampledPath* sampled = nullptr;
  std::vector<ViewObject> objects;
  double frameAspect = 16.0 / 9.0;          // the frames' width / height, for the frustums
  glm::dvec3 background{0.05, 0.05, 0.08};  // linear radiance of the renders' background
  std::optional<glm::dvec3> sunDirection;   // the direction the sunlight travels
};

struct ViewOptions {
  std::size_t maxTriangles = kDefaultMaxTriangles;  // of the whole scene
  int gazeEvery = 0;  // gaze arrows, up glyphs and frustums every K frames; 0: about 12
  int tickEvery = 0;  // numbered frame ticks every K frames; 0: about 16
};

struct ViewData {
  // The page's data (#flypath-data), JSON: per frame {frame, time, t, s, position, gaze, up,
  // fov, roll, speed} as sampled (shortest round-trip doubles), plus the curve, control points,
  // knots, glyph steps and the scene's objects (their arrays in `meshBytes`).
  std::string json;
  // The objects' vertex and index arrays, little-endian, each at a multiple of 4 bytes:
  // positions as 16-bit fractions of the object's box, normals as 8-bit, indices 16 or 32-bit.
  std::vector<std::uint8_t> meshBytes;
  std::size_t inputTriangles = 0;
  std::size_t outputTriangles = 0;
  double errorEstimate = 0.0;                 // of the decimation, scene units (meshoptimizer's)
  std::vector<std::string> clusteredObjects;  // decimated by clustering (mesh_simplify.h)
  int gazeEvery = 1;
  int tickEvery = 1;
};

// Builds the data of a view of `input`: the scene decimated to options.maxTriangles
// (geometry::simplifyMeshes), the curve sampled densely between frames (plot::sampleForPlot).
ViewData buildViewData(const ViewInput& input, const ViewOptions& options);

}  // namespace flypath::viewer
