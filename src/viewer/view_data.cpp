#include "viewer/view_data.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <span>

#include <fmt/format.h>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "geometry/mesh_simplify.h"
#include "plot/path_plot.h"
#include "plot/plot_samples.h"
#include "plot/projection.h"

namespace flypath::viewer {

namespace {

using Json = nlohmann::ordered_json;

Json vec(const glm::dvec3& v) {
  return Json::array({v.x, v.y, v.z});
}

// Appends little-endian bytes, then pads to a multiple of 4; returns where they start.
template <typename T>
std::size_t appendArray(std::vector<std::uint8_t>& bytes, const std::vector<T>& values) {
  const std::size_t offset = bytes.size();
  for (const T& value : values) {
    std::uint8_t raw[sizeof(T)];
    std::memcpy(raw, &value, sizeof(T));
    // x86, ARM and every browser are little-endian; write it so on any build machine too.
    if constexpr (std::endian::native == std::endian::big) std::reverse(raw, raw + sizeof(T));
    bytes.insert(bytes.end(), raw, raw + sizeof(T));
  }
  while (bytes.size() % 4 != 0) bytes.push_back(0);
  return offset;
}

// One object's triangles, packed: positions as 16-bit fractions of its box (the page scales
// them back), normals in that box's space as 8-bit, indices 16-bit when they fit.
Json packObject(const ViewObject& object, const geometry::TriangleMesh& mesh,
                std::vector<std::uint8_t>& bytes) {
  plot::Bounds3 box;
  for (const glm::dvec3& p : mesh.positions) box.add(p);
  glm::dvec3 lo = box.empty() ? glm::dvec3(0.0) : box.lo;
  glm::dvec3 extent = box.empty() ? glm::dvec3(1.0) : box.extent();
  // A flat object keeps a tiny thickness: its scale must stay invertible for the normals.
  const double largest = std::max({extent.x, extent.y, extent.z, 1e-300});
  extent = glm::max(extent, glm::dvec3(1e-9 * largest));
  Json json;
  json["name"] = object.name;
  json["color"] = vec(object.color);
  json["emission"] = vec(object.emission);
  json["triangles"] = mesh.triangles.size();
  json["vertices"] = mesh.positions.size();
  json["lo"] = vec(lo);
  json["extent"] = vec(extent);

  std::vector<std::uint16_t> positions;
  positions.reserve(3 * mesh.positions.size());
  for (const glm::dvec3& p : mesh.positions)
    for (int k = 0; k < 3; ++k)
      positions.push_back(static_cast<std::uint16_t>(
          std::lround(std::clamp((p[k] - lo[k]) / extent[k], 0.0, 1.0) * 65535.0)));
  json["positions"] = {{"offset", appendArray(bytes, positions)}};
  if (!mesh.normals.empty()) {
    // A normal of the box's space: n_box ~ extent * n, so that the page's normal matrix (the
    // inverse transpose of the scale) gives back n.
    std::vector<std::int8_t> normals;
    normals.reserve(3 * mesh.normals.size());
    for (const glm::dvec3& n : mesh.normals) {
      glm::dvec3 q = extent * n;
      const double length = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z);
      q = length > 0.0 ? q / length : glm::dvec3(0, 0, 1);
      for (int k = 0; k < 3; ++k)
        normals.push_back(
            static_cast<std::int8_t>(std::lround(std::clamp(q[k], -1.0, 1.0) * 127.0)));
    }
    json["normals"] = {{"offset", appendArray(bytes, normals)}};
  } else {
    json["normals"] = nullptr;
  }
  if (mesh.positions.size() <= 65536) {
    std::vector<std::uint16_t> indices;
    for (const glm::uvec3& t : mesh.triangles)
      for (int k = 0; k < 3; ++k) indices.push_back(static_cast<std::uint16_t>(t[k]));
    json["indices"] = {{"offset", appendArray(bytes, indices)}, {"bits", 16}};
  } else {
    std::vector<std::uint32_t> indices;
    for (const glm::uvec3& t : mesh.triangles)
      for (int k = 0; k < 3; ++k) indices.push_back(t[k]);
    json["indices"] = {{"offset", appendArray(bytes, indices)}, {"bits", 32}};
  }
  return json;
}

std::string summaryText(const path::CameraPath& path, const path::SampledPath& sampled) {
  const path::PathSummary& s = sampled.summary;
  std::string speed = std::abs(s.maxSpeed - s.minSpeed) <= 1e-9 * std::max(1.0, s.maxSpeed)
                          ? fmt::format("speed {:.3g} units/s", s.maxSpeed)
                          : fmt::format("speed {:.3g} to {:.3g} units/s", s.minSpeed, s.maxSpeed);
  double fovLo = 1e300, fovHi = -1e300;
  for (const path::CameraFrame& f : sampled.frames) {
    fovLo = std::min(fovLo, f.fovYDegrees);
    fovHi = std::max(fovHi, f.fovYDegrees);
  }
  const std::string fov = fovHi - fovLo > 1e-9 ? fmt::format("fov {:g} to {:g} deg", fovLo, fovHi)
                                               : fmt::format("fov {:g} deg", fovHi);
  return fmt::format(
      "{}, order {}, {} control points; length {:.4g} units; {:g} s at {:g} fps, "
      "{} frames; {} timing, easing {}; {}; {}",
      path::curveTypeName(path.curve.type()), path.curve.order(), path.curve.controlPoints().size(),
      s.length, s.durationSeconds, s.fps, s.frameCount, path::timingName(path.timing),
      path::easingName(path.easing), speed, fov);
}

}  // namespace

ViewData buildViewData(const ViewInput& input, const ViewOptions& options) {
  const path::CameraPath& path = *input.path;
  const path::SampledPath& sampled = *input.sampled;
  ViewData data;
  plot::PathPlotOptions steps;
  steps.gazeEvery = options.gazeEvery;
  steps.tickEvery = options.tickEvery;
  data.gazeEvery = plot::gazeStep(steps, sampled.summary.frameCount);
  data.tickEvery = plot::tickStep(steps, sampled.summary.frameCount);

  Json json;
  json["format"] = "flypath-view 1";
  json["pathFile"] = input.pathFile;
  json["sceneFile"] = input.sceneFile;
  json["summary"] = summaryText(path, sampled);
  json["fps"] = sampled.summary.fps;
  json["frameCount"] = sampled.summary.frameCount;
  json["duration"] = sampled.summary.durationSeconds;
  json["aspect"] = input.frameAspect;
  json["worldUp"] = vec(path.camera.worldUp);
  const plot::WorldFrame frame = plot::worldFrameFor(path.camera.worldUp);
  json["frame"] = {
      {"a", vec(frame.a.vector())}, {"b", vec(frame.b.vector())}, {"up", vec(frame.up.vector())}};

  // The cameras, exactly as sampled.
  Json frames = Json::array();
  for (const path::CameraFrame& f : sampled.frames) {
    Json c;
    c["frame"] = f.frame;
    c["time"] = f.timeSeconds;
    c["t"] = f.t;
    c["s"] = f.s;
    c["position"] = vec(f.position);
    c["gaze"] = vec(f.gaze);
    c["up"] = vec(f.up);
    c["fov"] = f.fovYDegrees;
    c["roll"] = f.rollDegrees;
    c["speed"] = f.speed;
    if (f.target) c["target"] = vec(*f.target);
    frames.push_back(std::move(c));
  }
  json["frames"] = std::move(frames);

  // The curve between the frames, control points, knots, look-at point.
  const std::vector<plot::CurveSample> samples = plot::sampleForPlot(path, sampled);
  Json positions = Json::array(), speeds = Json::array();
  plot::Bounds3 pathBounds;
  for (const plot::CurveSample& s : samples) {
    for (int k = 0; k < 3; ++k) positions.push_back(s.position[k]);
    speeds.push_back(s.speed);
    pathBounds.add(s.position);
  }
  json["curve"] = {{"positions", std::move(positions)}, {"speeds", std::move(speeds)}};
  json["speedRange"] = Json::array({sampled.summary.minSpeed, sampled.summary.maxSpeed});
  Json controlPoints = Json::array();
  for (const glm::dvec3& p : path.curve.controlPoints()) {
    controlPoints.push_back(vec(p));
    pathBounds.add(p);
  }
  json["controlPoints"] = std::move(controlPoints);
  if (path.curve.weights().empty())
    json["weights"] = nullptr;
  else
    json["weights"] = path.curve.weights();
  Json knots = Json::array();
  for (const glm::dvec3& k : plot::knotPositions(path.curve)) knots.push_back(vec(k));
  json["knots"] = std::move(knots);
  Json waypoints = Json::array();
  for (const path::Waypoint& w : path.travel.waypoints) {
    Json entry;
    entry["position"] = vec(w.position);
    entry["time"] = w.timeSeconds ? Json(*w.timeSeconds) : Json(nullptr);
    waypoints.push_back(std::move(entry));
  }
  json["waypoints"] = std::move(waypoints);
  if (path.camera.lookAt) {
    json["lookAt"] = vec(*path.camera.lookAt);
    pathBounds.add(*path.camera.lookAt);
  } else {
    json["lookAt"] = nullptr;
  }
  json["flags"] = {{"velocityFallback", sampled.summary.velocityFallbackFrames},
                   {"nearVertical", sampled.summary.nearVerticalFrames},
                   {"gazeJump", sampled.summary.gazeJumpFrames}};
  json["gazeEvery"] = data.gazeEvery;
  json["tickEvery"] = data.tickEvery;
  const glm::dvec3 extent = pathBounds.extent();
  json["glyphLength"] = 0.09 * std::max({extent.x, extent.y, extent.z, 1e-9});

  // The scene, decimated to the budget.
  if (!input.sceneFile.empty()) {
    std::vector<const geometry::TriangleMesh*> meshes;
    for (const ViewObject& object : input.objects) meshes.push_back(object.mesh);
    const geometry::SimplifiedMeshes simplified = geometry::simplifyMeshes(
        std::span<const geometry::TriangleMesh* const>(meshes), options.maxTriangles);
    data.inputTriangles = simplified.inputTriangles;
    data.outputTriangles = simplified.outputTriangles;
    data.errorEstimate = simplified.errorEstimate;
    for (std::size_t m : simplified.clusteredMeshes)
      data.clusteredObjects.push_back(input.objects[m].name);
    Json objects = Json::array();
    plot::Bounds3 sceneBounds;
    for (std::size_t i = 0; i < input.objects.size(); ++i) {
      objects.push_back(packObject(input.objects[i], simplified.meshes[i], data.meshBytes));
      plot::Bounds3 b;
      for (const glm::dvec3& p : input.objects[i].mesh->positions) b.add(p);
      sceneBounds.add(b);
    }
    Json scene;
    scene["background"] = vec(input.background);
    scene["sun"] = input.sunDirection ? vec(*input.sunDirection) : Json(nullptr);
    scene["trianglesIn"] = data.inputTriangles;
    scene["trianglesOut"] = data.outputTriangles;
    scene["radius"] = sceneBounds.empty() ? 0.0 : 0.5 * glm::length(sceneBounds.extent());
    scene["objects"] = std::move(objects);
    json["scene"] = std::move(scene);
  } else {
    json["scene"] = nullptr;
  }
  // What the first view frames: the path with its control points and look-at point (the
  // scene is around it; zoom out to see more).
  json["viewBounds"] = {{"lo", vec(pathBounds.lo)}, {"hi", vec(pathBounds.hi)}};

  // nlohmann writes doubles in the shortest form that reads back exactly.
  data.json = json.dump();
  return data;
}

}  // namespace flypath::viewer
