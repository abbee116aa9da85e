#pragma once

// Readers of the exported camera files, written for the tests from the formats' own
// documentation and independent of src/export: each turns a file back into flypath's cameras
// (camera-to-world in flypath's world, camera looking down -z with y up) so the tests compare
// them with `flypath sample`.

#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <nlohmann/json.hpp>

#include "support/base64.h"

namespace flypath::testing {

struct ReadCamera {
  int frame = 0;
  glm::dmat4 worldFromCamera{1.0};  // columns: right, up, back, position
  double fovYDegrees = 0.0;
  // glTF stores floats: the values as read, before widening (else empty).
  std::vector<float> gltfTranslation, gltfRotation;
  // The thin lens, where the file holds it: radius in scene units and focus distance.
  std::optional<double> aperture, focus;
};

inline double toRadians(double d) {
  return d * std::numbers::pi / 180.0;
}
inline double toDegrees(double r) {
  return r * 180.0 / std::numbers::pi;
}

// Numbers in a text (anything not part of a number separates them).
inline std::vector<double> numbersIn(const std::string& text) {
  std::vector<double> values;
  const char* p = text.c_str();
  while (*p) {
    if ((*p >= '0' && *p <= '9') || *p == '-' || *p == '+' || *p == '.') {
      char* end = nullptr;
      const double v = std::strtod(p, &end);
      if (end != p) {
        values.push_back(v);
        p = end;
        continue;
      }
    }
    ++p;
  }
  return values;
}

// A row-major 4x4 (16 numbers) as glm's column-major matrix.
inline glm::dmat4 fromRowMajor(const std::vector<double>& v, size_t at = 0) {
  glm::dmat4 m(1.0);
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 4; ++col) m[col][row] = v.at(at + 4 * row + col);
  return m;
}

// The text of `NAME = ...` up to the line that closes it, from the Blender script.
inline std::string pythonAssignment(const std::string& script, const std::string& name) {
  const size_t at = script.find("\n" + name + " = ");
  if (at == std::string::npos) throw std::runtime_error("no " + name + " in the script");
  const size_t start = at + name.size() + 4;
  size_t end = script.find('\n', start);
  if (script[start] == '[' && script.compare(start, 2, "[\n") == 0)
    end = script.find("\n]", start) + 2;
  return script.substr(start, end - start);
}

// Blender script: FRAMES, FOVS, APERTURES, FOCUS and MATRICES (camera-to-world, row-major;
// Blender cameras look down -Z with +Y up, as flypath's).
inline std::vector<ReadCamera> readBlenderScript(const std::string& script) {
  const std::vector<double> frames = numbersIn(pythonAssignment(script, "FRAMES"));
  const std::vector<double> fovs = numbersIn(pythonAssignment(script, "FOVS"));
  const std::vector<double> apertures = numbersIn(pythonAssignment(script, "APERTURES"));
  const std::vector<double> focus = numbersIn(pythonAssignment(script, "FOCUS"));
  const std::vector<double> matrices = numbersIn(pythonAssignment(script, "MATRICES"));
  if (fovs.size() != frames.size() || apertures.size() != frames.size() ||
      focus.size() != frames.size() || matrices.size() != 16 * frames.size())
    throw std::runtime_error("inconsistent FRAMES, FOVS, APERTURES, FOCUS, MATRICES");
  std::vector<ReadCamera> cameras;
  for (size_t i = 0; i < frames.size(); ++i) {
    ReadCamera camera;
    camera.frame = int(frames[i]);
    camera.worldFromCamera = fromRowMajor(matrices, 16 * i);
    camera.fovYDegrees = fovs[i];
    camera.aperture = apertures[i];
    camera.focus = focus[i];
    cameras.push_back(camera);
  }
  return cameras;
}

// The floats of accessor `index` of a glTF with an embedded buffer.
inline std::vector<float> gltfFloats(const nlohmann::json& gltf, size_t index) {
  const nlohmann::json& accessor = gltf.at("accessors").at(index);
  const nlohmann::json& view = gltf.at("bufferViews").at(accessor.at("bufferView").get<size_t>());
  const std::string uri = gltf.at("buffers").at(0).at("uri");
  const std::vector<std::uint8_t> buffer = base64Decode(uri.substr(uri.find(',') + 1));
  if (accessor.at("componentType") != 5126) throw std::runtime_error("not FLOAT");
  const std::map<std::string, size_t> sizes = {{"SCALAR", 1}, {"VEC3", 3}, {"VEC4", 4}};
  const size_t n = accessor.at("count").get<size_t>() * sizes.at(accessor.at("type"));
  const size_t offset = view.value("byteOffset", size_t(0));
  if (n * 4 > view.at("byteLength").get<size_t>() || offset + n * 4 > buffer.size())
    throw std::runtime_error("accessor outside its buffer");
  std::vector<float> values(n);
  std::memcpy(values.data(), buffer.data() + offset, n * 4);
  return values;
}

// glTF: the animation's STEP samplers (translation, rotation of the camera node) at times
// frame / fps, in glTF's y-up world, turned back into flypath's z-up world by the inverse of
// (x, y, z) -> (x, z, -y), that is (x, y, z) -> (x, -z, y) (what Blender's importer does).
// `zUp` false: the world was already y-up and is taken as it is.
inline std::vector<ReadCamera> readGltf(const std::string& text, double fps, bool zUp = true) {
  const nlohmann::json gltf = nlohmann::json::parse(text);
  const nlohmann::json& animation = gltf.at("animations").at(0);
  std::vector<float> times, translations, rotations;
  for (const nlohmann::json& channel : animation.at("channels")) {
    const nlohmann::json& sampler =
        animation.at("samplers").at(channel.at("sampler").get<size_t>());
    if (sampler.at("interpolation") != "STEP") throw std::runtime_error("not STEP");
    const std::string target = channel.at("target").at("path");
    if (target == "pointer") continue;
    times = gltfFloats(gltf, sampler.at("input"));
    (target == "translation" ? translations : rotations) = gltfFloats(gltf, sampler.at("output"));
  }
  const nlohmann::json& extras = gltf.at("nodes").at(0).at("extras");
  const std::vector<double> fovs = extras.at("flypath_fov_y_degrees");
  // The lens, when it opens: arrays aligned with the frames (and the animation's times).
  const std::vector<double> apertures = extras.value("flypath_aperture", std::vector<double>());
  const std::vector<double> focus = extras.value("flypath_focus", std::vector<double>());
  const double yfov = gltf.at("cameras").at(0).at("perspective").at("yfov");
  std::vector<ReadCamera> cameras;
  const glm::dmat3 worldFromGltf =
      zUp ? glm::dmat3(glm::dvec3(1, 0, 0), glm::dvec3(0, 0, 1), glm::dvec3(0, -1, 0))
          : glm::dmat3(1.0);
  for (size_t i = 0; i < times.size(); ++i) {
    ReadCamera camera;
    camera.frame = int(std::lround(double(times[i]) * fps));
    const glm::dvec3 t(translations.at(3 * i), translations.at(3 * i + 1),
                       translations.at(3 * i + 2));
    const glm::dquat q(rotations.at(4 * i + 3), rotations.at(4 * i), rotations.at(4 * i + 1),
                       rotations.at(4 * i + 2));  // glTF stores x, y, z, w
    camera.gltfTranslation.assign(translations.begin() + 3 * i, translations.begin() + 3 * i + 3);
    camera.gltfRotation.assign(rotations.begin() + 4 * i, rotations.begin() + 4 * i + 4);
    glm::dmat4 m(worldFromGltf * glm::mat3_cast(glm::normalize(q)));
    m[3] = glm::dvec4(worldFromGltf * t, 1.0);
    camera.worldFromCamera = m;
    camera.fovYDegrees = i < fovs.size() ? fovs[i] : toDegrees(yfov);
    if (!apertures.empty()) camera.aperture = apertures.at(i);
    if (!focus.empty()) camera.focus = focus.at(i);
    cameras.push_back(camera);
  }
  return cameras;
}

// Nuke .chan: frame tx ty tz rx ry rz vfov; rotation order ZXY (z applied first:
// R = Ry Rx Rz), degrees.
inline std::vector<ReadCamera> readNukeChan(const std::string& text) {
  std::vector<ReadCamera> cameras;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    const std::vector<double> v = numbersIn(line);
    if (v.size() != 8) throw std::runtime_error("chan line without 8 numbers: " + line);
    const double a = toRadians(v[4]), b = toRadians(v[5]), c = toRadians(v[6]);
    const glm::dmat3 rx(glm::dvec3(1, 0, 0), glm::dvec3(0, std::cos(a), std::sin(a)),
                        glm::dvec3(0, -std::sin(a), std::cos(a)));
    const glm::dmat3 ry(glm::dvec3(std::cos(b), 0, -std::sin(b)), glm::dvec3(0, 1, 0),
                        glm::dvec3(std::sin(b), 0, std::cos(b)));
    const glm::dmat3 rz(glm::dvec3(std::cos(c), std::sin(c), 0),
                        glm::dvec3(-std::sin(c), std::cos(c), 0), glm::dvec3(0, 0, 1));
    ReadCamera camera;
    camera.frame = int(v[0]);
    camera.worldFromCamera = glm::dmat4(ry * rx * rz);
    camera.worldFromCamera[3] = glm::dvec4(v[1], v[2], v[3], 1.0);
    camera.fovYDegrees = v[7];
    cameras.push_back(camera);
  }
  return cameras;
}

// nerfstudio camera path: camera_to_world row-major (OpenGL camera axes), fov vertical in
// degrees. Frame numbers, and the lens when it opens, from flypath's own keys (arrays aligned
// with camera_path; nerfstudio numbers the list from 0 and has no lens).
inline std::vector<ReadCamera> readNerfstudioCameraPath(const std::string& text) {
  const nlohmann::json file = nlohmann::json::parse(text);
  std::vector<ReadCamera> cameras;
  const nlohmann::json& path = file.at("camera_path");
  for (size_t i = 0; i < path.size(); ++i) {
    ReadCamera camera;
    camera.frame = file.at("flypath_frames").at(i).get<int>();
    camera.worldFromCamera = fromRowMajor(path[i].at("camera_to_world").get<std::vector<double>>());
    camera.fovYDegrees = path[i].at("fov").get<double>();
    if (file.contains("flypath_aperture"))
      camera.aperture = file.at("flypath_aperture").at(i).get<double>();
    if (file.contains("flypath_focus")) camera.focus = file.at("flypath_focus").at(i).get<double>();
    cameras.push_back(camera);
  }
  return cameras;
}

// transforms.json: transform_matrix (4 rows, camera to world, OpenGL camera axes); the fov
// from fl_y and h (per frame where given).
inline std::vector<ReadCamera> readTransformsJson(const std::string& text,
                                                  std::vector<std::string>* filePaths = nullptr) {
  const nlohmann::json file = nlohmann::json::parse(text);
  const double h = file.at("h");
  std::vector<ReadCamera> cameras;
  for (const nlohmann::json& frame : file.at("frames")) {
    std::vector<double> rows;
    for (const nlohmann::json& row : frame.at("transform_matrix"))
      for (double v : row) rows.push_back(v);
    const double fly = frame.value("fl_y", file.at("fl_y").get<double>());
    ReadCamera camera;
    camera.frame = frame.at("flypath_frame").get<int>();
    camera.worldFromCamera = fromRowMajor(rows);
    camera.fovYDegrees = toDegrees(2.0 * std::atan(0.5 * h / fly));
    // The lens, when it opens, in flypath's own keys (the format has none).
    if (frame.contains("flypath_aperture"))
      camera.aperture = frame.at("flypath_aperture").get<double>();
    if (frame.contains("flypath_focus")) camera.focus = frame.at("flypath_focus").get<double>();
    cameras.push_back(camera);
    if (filePaths) filePaths->push_back(frame.at("file_path"));
  }
  return cameras;
}

// COLMAP text model: images.txt's world-to-camera quaternion (qw qx qy qz, Hamilton) and
// translation in OpenCV axes (x right, y down, z forward); the fov from cameras.txt's PINHOLE
// fy and height. Frame numbers from the image names by `frameOfName`.
inline std::vector<ReadCamera> readColmapModel(const std::string& camerasText,
                                               const std::string& imagesText,
                                               int (*frameOfName)(const std::string&),
                                               std::vector<std::string>* names = nullptr) {
  std::map<int, double> fovs;
  std::istringstream cin(camerasText);
  for (std::string line; std::getline(cin, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    int id, w, h;
    std::string model;
    double fx, fy, cx, cy;
    words >> id >> model >> w >> h >> fx >> fy >> cx >> cy;
    if (model != "PINHOLE") throw std::runtime_error("not PINHOLE: " + line);
    fovs[id] = toDegrees(2.0 * std::atan(0.5 * h / fy));
  }
  std::vector<ReadCamera> cameras;
  std::istringstream in(imagesText);
  bool pointsLine = false;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line[0] == '#') continue;
    if (pointsLine) {  // the 2D points of the image before: none
      if (!line.empty()) throw std::runtime_error("2D points where none were expected: " + line);
      pointsLine = false;
      continue;
    }
    std::istringstream words(line);
    int id, cameraId;
    double qw, qx, qy, qz, tx, ty, tz;
    std::string name;
    words >> id >> qw >> qx >> qy >> qz >> tx >> ty >> tz >> cameraId >> name;
    // R from the unit quaternion (Hamilton, w first), written out.
    const double n = std::sqrt(qw * qw + qx * qx + qy * qy + qz * qz);
    qw /= n, qx /= n, qy /= n, qz /= n;
    glm::dmat3 r;  // r[col][row]
    r[0] =
        glm::dvec3(1 - 2 * (qy * qy + qz * qz), 2 * (qx * qy + qw * qz), 2 * (qx * qz - qw * qy));
    r[1] =
        glm::dvec3(2 * (qx * qy - qw * qz), 1 - 2 * (qx * qx + qz * qz), 2 * (qy * qz + qw * qx));
    r[2] =
        glm::dvec3(2 * (qx * qz + qw * qy), 2 * (qy * qz - qw * qx), 1 - 2 * (qx * qx + qy * qy));
    // Camera centre C = -R^T t; OpenCV camera axes to flypath's: y and z flip.
    const glm::dmat3 worldFromCv = glm::transpose(r);
    const glm::dvec3 centre = -(worldFromCv * glm::dvec3(tx, ty, tz));
    glm::dmat4 m(1.0);
    m[0] = glm::dvec4(worldFromCv[0], 0.0);
    m[1] = glm::dvec4(-worldFromCv[1], 0.0);
    m[2] = glm::dvec4(-worldFromCv[2], 0.0);
    m[3] = glm::dvec4(centre, 1.0);
    ReadCamera camera;
    camera.frame = frameOfName(name);
    camera.worldFromCamera = m;
    camera.fovYDegrees = fovs.at(cameraId);
    cameras.push_back(camera);
    if (names) names->push_back(name);
    pointsLine = true;
  }
  return cameras;
}

}  // namespace flypath::testing
