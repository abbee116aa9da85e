#pragma once

// Shared pieces of the renderer tests: tiny scenes built in code (quads, UV spheres, fans),
// cameras looking at a point, and pixel statistics of a film.

#include <cmath>
#include <cstring>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "path/camera_frame.h"
#include "render/film.h"
#include "scene/scene.h"

namespace flypath::render::testing {

inline std::string text(const glm::dvec3& p) {
  std::ostringstream out;
  out.precision(9);
  out << "(" << p.x << ", " << p.y << ", " << p.z << ")";
  return out.str();
}

// A camera at `position` looking at `target`, levelled against `worldUp`.
inline path::CameraFrame lookAt(const glm::dvec3& position, const glm::dvec3& target,
                                const glm::dvec3& worldUp = {0.0, 0.0, 1.0}) {
  path::CameraFrame frame;
  frame.position = position;
  frame.gaze = glm::normalize(target - position);
  frame.right = glm::normalize(glm::cross(frame.gaze, worldUp));
  frame.up = glm::cross(frame.right, frame.gaze);
  return frame;
}

// A square of side `size` centred at `center`, spanned by the unit vectors a and b, with
// normals a x b: two triangles, counter-clockwise about the normal.
inline geometry::TriangleMesh quad(const glm::dvec3& center, const glm::dvec3& a,
                                   const glm::dvec3& b, double size) {
  geometry::TriangleMesh mesh;
  const double h = 0.5 * size;
  mesh.positions = {center - h * a - h * b, center + h * a - h * b, center + h * a + h * b,
                    center - h * a + h * b};
  const glm::dvec3 n = glm::normalize(glm::cross(a, b));
  mesh.normals.assign(4, n);
  mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
  return mesh;
}

// A UV sphere: `rings` latitude bands, `segments` longitude segments, exact vertex normals.
inline geometry::TriangleMesh uvSphere(const glm::dvec3& center, double radius, int rings,
                                       int segments) {
  geometry::TriangleMesh mesh;
  const double pi = std::numbers::pi;
  mesh.positions.push_back(center + glm::dvec3(0, 0, radius));
  mesh.normals.push_back({0, 0, 1});
  for (int r = 1; r < rings; ++r) {
    const double theta = pi * r / rings;
    for (int s = 0; s < segments; ++s) {
      const double phi = 2.0 * pi * s / segments;
      const glm::dvec3 n(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                         std::cos(theta));
      mesh.positions.push_back(center + radius * n);
      mesh.normals.push_back(n);
    }
  }
  mesh.positions.push_back(center - glm::dvec3(0, 0, radius));
  mesh.normals.push_back({0, 0, -1});
  const unsigned south = unsigned(mesh.positions.size() - 1);
  const auto ring = [&](int r, int s) { return unsigned(1 + (r - 1) * segments + s % segments); };
  for (int s = 0; s < segments; ++s) mesh.triangles.push_back({0, ring(1, s), ring(1, s + 1)});
  for (int r = 1; r < rings - 1; ++r)
    for (int s = 0; s < segments; ++s) {
      mesh.triangles.push_back({ring(r, s), ring(r + 1, s), ring(r + 1, s + 1)});
      mesh.triangles.push_back({ring(r, s), ring(r + 1, s + 1), ring(r, s + 1)});
    }
  for (int s = 0; s < segments; ++s)
    mesh.triangles.push_back({south, ring(rings - 1, s + 1), ring(rings - 1, s)});
  return mesh;
}

inline scene::Material material(const std::string& name, const glm::dvec3& color,
                                double roughness = 1.0, double metallic = 0.0,
                                const glm::dvec3& emission = glm::dvec3(0.0)) {
  scene::Material m;
  m.name = name;
  m.color = color;
  m.roughness = roughness;
  m.metallic = metallic;
  m.emission = emission;
  return m;
}

inline scene::SceneObject meshObject(const std::string& name, geometry::TriangleMesh mesh,
                                     int material) {
  scene::SceneObject object;
  object.name = name;
  object.kind = scene::ObjectKind::Mesh;
  object.material = material;
  object.mesh = std::move(mesh);
  object.source = SourceLoc{"test.yaml", 7, 3};
  return object;
}

// An exact sphere, with a coarse tessellation as the loader would give it.
inline scene::SceneObject sphereObject(const std::string& name, const glm::dvec3& center,
                                       double radius, int material) {
  scene::SceneObject object = meshObject(name, uvSphere(center, radius, 8, 16), material);
  object.kind = scene::ObjectKind::Sphere;
  object.sphere = scene::SceneObject::Sphere{center, radius};
  return object;
}

inline scene::Light sun(const glm::dvec3& direction, double irradiance, double angleDegrees) {
  scene::Light light;
  light.type = scene::LightType::Sun;
  light.direction = glm::normalize(direction);
  light.intensity = irradiance;
  light.angleDegrees = angleDegrees;
  return light;
}

inline scene::Light pointLight(const glm::dvec3& position, double intensity) {
  scene::Light light;
  light.type = scene::LightType::Point;
  light.position = position;
  light.intensity = intensity;
  return light;
}

inline scene::Scene emptyScene(int width, int height, int spp, int maxBounces,
                               const glm::dvec3& background = glm::dvec3(0.0)) {
  scene::Scene scene;
  scene.file = "test.yaml";
  scene.render.width = width;
  scene.render.height = height;
  scene.render.samplesPerPixel = spp;
  scene.render.maxBounces = maxBounces;
  scene.render.background = background;
  return scene;
}

// Mean of channel c over the pixels [x0, x1) x [y0, y1).
inline double meanChannel(const Film& film, int c, int x0, int y0, int x1, int y1) {
  double sum = 0.0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) sum += film.pixel(x, y)[c];
  return sum / (double(x1 - x0) * double(y1 - y0));
}

// Bitwise equality of two films (NaN-safe, -0 != +0): what "byte-identical" means.
inline bool identical(const Film& a, const Film& b) {
  return a.width == b.width && a.height == b.height && a.rgba.size() == b.rgba.size() &&
         std::memcmp(a.rgba.data(), b.rgba.data(), a.rgba.size() * sizeof(float)) == 0;
}

}  // namespace flypath::render::testing
