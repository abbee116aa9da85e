#include <cstdint>
#include <cstring>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "export/camera_conventions.h"
#include "export/format_writers.h"

namespace flypath::exporting {

namespace {

// RFC 4648 base64 with padding, for the buffer's data URI.
std::string base64(const std::vector<std::uint8_t>& bytes) {
  static const char* const kDigits =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (size_t i = 0; i < bytes.size(); i += 3) {
    const std::uint32_t b0 = bytes[i];
    const std::uint32_t b1 = i + 1 < bytes.size() ? bytes[i + 1] : 0;
    const std::uint32_t b2 = i + 2 < bytes.size() ? bytes[i + 2] : 0;
    const std::uint32_t triple = (b0 << 16) | (b1 << 8) | b2;
    out += kDigits[(triple >> 18) & 63];
    out += kDigits[(triple >> 12) & 63];
    out += i + 1 < bytes.size() ? kDigits[(triple >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? kDigits[triple & 63] : '=';
  }
  return out;
}

// Little-endian float32 values appended to the buffer (glTF animation data is float32 by the
// specification; x86 and ARM are little-endian, as glTF requires).
void appendFloats(std::vector<std::uint8_t>& buffer, const std::vector<float>& values) {
  const size_t at = buffer.size();
  buffer.resize(at + values.size() * sizeof(float));
  std::memcpy(buffer.data() + at, values.data(), values.size() * sizeof(float));
}

}  // namespace

ExportedFiles writeGltf(const CameraExport& cameras) {
  using nlohmann::json;
  const glm::dmat3 toGltf = gltfFromWorld(cameras.worldUp);

  // The poses in glTF's world: translation and rotation of the camera node.
  std::vector<float> times, translations, rotations, fovs;
  json extrasFrames = json::array(), extrasFovs = json::array();
  json extrasApertures = json::array(), extrasFocus = json::array();
  bool fovAnimated = false;
  for (const path::CameraFrame& frame : cameras.frames) {
    const glm::dmat4 worldFromCamera = path::worldFromCamera(frame);
    const glm::dvec3 position = toGltf * glm::dvec3(worldFromCamera[3]);
    const glm::dquat q = quaternionFromRotation(toGltf * glm::dmat3(worldFromCamera));
    times.push_back(static_cast<float>(frame.frame / cameras.fps));
    for (int k = 0; k < 3; ++k) translations.push_back(static_cast<float>(position[k]));
    for (double v : {q.x, q.y, q.z, q.w}) rotations.push_back(static_cast<float>(v));
    fovs.push_back(static_cast<float>(radians(frame.fovYDegrees)));
    extrasFrames.push_back(frame.frame);
    extrasFovs.push_back(frame.fovYDegrees);
    extrasApertures.push_back(frame.apertureRadius);
    extrasFocus.push_back(frame.focusDistance);
    fovAnimated = fovAnimated || frame.fovYDegrees != cameras.frames.front().fovYDegrees;
  }

  // glTF keeps times as 32-bit floats, which must increase strictly: past 2^23 frames two
  // frames can round to one time.
  for (size_t i = 1; i < times.size(); ++i)
    if (!(times[i] > times[i - 1]))
      throw Error(
          SourceLoc{"--frames", 0, 0},
          fmt::format("glTF keeps animation times as 32-bit floats, and frames {} and {} "
                      "at {} fps round to the same time ({} s), where glTF's times must "
                      "increase; export a range of frames that ends earlier (--frames)",
                      cameras.frames[i - 1].frame, cameras.frames[i].frame, cameras.fps, times[i]));

  // One buffer: times, translations, rotations (and fovs), each its own view and accessor.
  std::vector<std::uint8_t> buffer;
  json views = json::array(), accessors = json::array();
  auto addAccessor = [&](const std::vector<float>& values, const char* type, int components,
                         bool withBounds) {
    const size_t offset = buffer.size();
    appendFloats(buffer, values);
    views.push_back(
        {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", values.size() * sizeof(float)}});
    json accessor = {{"bufferView", views.size() - 1},
                     {"componentType", 5126},  // FLOAT
                     {"count", values.size() / components},
                     {"type", type}};
    if (withBounds) {
      // Required for animation inputs: the exact float min and max.
      float lo = values.front(), hi = values.front();
      for (float v : values) lo = std::min(lo, v), hi = std::max(hi, v);
      accessor["min"] = {lo};
      accessor["max"] = {hi};
    }
    accessors.push_back(accessor);
    return accessors.size() - 1;
  };
  const size_t timeAccessor = addAccessor(times, "SCALAR", 1, true);
  const size_t translationAccessor = addAccessor(translations, "VEC3", 3, false);
  const size_t rotationAccessor = addAccessor(rotations, "VEC4", 4, false);

  json samplers = json::array(), channels = json::array();
  samplers.push_back(
      {{"input", timeAccessor}, {"output", translationAccessor}, {"interpolation", "STEP"}});
  samplers.push_back(
      {{"input", timeAccessor}, {"output", rotationAccessor}, {"interpolation", "STEP"}});
  channels.push_back({{"sampler", 0}, {"target", {{"node", 0}, {"path", "translation"}}}});
  channels.push_back({{"sampler", 1}, {"target", {{"node", 0}, {"path", "rotation"}}}});
  json gltf;
  json animations = {{{"name", "flypath_camera"}, {"samplers", samplers}, {"channels", channels}}};
  if (fovAnimated) {
    // The fov in an animation of its own: readers without KHR_animation_pointer (Assimp 5.2
    // takes its unknown path for a translation) still play the camera's animation right.
    const size_t fovAccessor = addAccessor(fovs, "SCALAR", 1, false);
    animations.push_back(
        {{"name", "flypath_fov"},
         {"samplers",
          {{{"input", timeAccessor}, {"output", fovAccessor}, {"interpolation", "STEP"}}}},
         {"channels",
          {{{"sampler", 0},
            {"target",
             {{"path", "pointer"},
              {"extensions",
               {{"KHR_animation_pointer", {{"pointer", "/cameras/0/perspective/yfov"}}}}}}}}}}});
    gltf["extensionsUsed"] = {"KHR_animation_pointer"};
  }

  // The node's rest pose is the first frame's, in full precision.
  const path::CameraFrame& first = cameras.frames.front();
  const glm::dmat4 firstWorldFromCamera = path::worldFromCamera(first);
  const glm::dvec3 firstPosition = toGltf * glm::dvec3(firstWorldFromCamera[3]);
  const glm::dquat firstRotation =
      quaternionFromRotation(toGltf * glm::dmat3(firstWorldFromCamera));

  gltf["asset"] = {{"version", "2.0"}, {"generator", "flypath"}};
  gltf["scene"] = 0;
  gltf["scenes"] = {{{"name", "flypath"}, {"nodes", {0}}}};
  json extras = {{"flypath_frames", extrasFrames},
                 {"flypath_fov_y_degrees", extrasFovs},
                 {"flypath_fps", cameras.fps}};
  if (lensOpens(cameras)) {
    // Core glTF 2.0 cameras have no lens: flypath's, per frame, aligned with the frames and
    // the animation's times (in the path's units: the y-up turn keeps lengths).
    extras["flypath_aperture"] = extrasApertures;
    extras["flypath_focus"] = extrasFocus;
  }
  gltf["nodes"] = {
      {{"name", "flypath_camera"},
       {"camera", 0},
       {"translation", {firstPosition.x, firstPosition.y, firstPosition.z}},
       {"rotation", {firstRotation.x, firstRotation.y, firstRotation.z, firstRotation.w}},
       {"extras", extras}}};
  gltf["cameras"] = {{{"name", "flypath_camera"},
                      {"type", "perspective"},
                      {"perspective",
                       {{"yfov", radians(first.fovYDegrees)},
                        {"aspectRatio", double(cameras.width) / double(cameras.height)},
                        {"znear", 0.01}}}}};
  gltf["animations"] = animations;
  gltf["accessors"] = accessors;
  gltf["bufferViews"] = views;
  gltf["buffers"] = {{{"byteLength", buffer.size()},
                      {"uri", "data:application/octet-stream;base64," + base64(buffer)}}};
  return {ExportedFile{"", gltf.dump(2) + "\n"}};
}

}  // namespace flypath::exporting
