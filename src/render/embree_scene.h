#pragma once

// The Embree scene of a flypath scene, built once per Renderer (the geometry is static; only
// the camera moves), and the table from Embree's geometry IDs back to objects and materials.
//
// Triangle meshes become RTC_GEOMETRY_TYPE_TRIANGLE geometries whose vertex and index buffers
// are shared with Embree (float, the vertex buffer padded by one float so that Embree's 16-byte
// loads of the last vertex stay inside it). Exact spheres become RTC_GEOMETRY_TYPE_SPHERE_POINT
// geometries: one float4 (x, y, z, r) point, intersected exactly rather than tessellated.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include <embree3/rtcore.h>
#include <glm/vec3.hpp>

#include "image/texture_cache.h"
#include "render/embree_device.h"
#include "render/material_bsdf.h"
#include "scene/scene.h"

namespace flypath::render {

struct SurfaceFilter;

enum class GeometryKind : std::uint8_t { Triangles, Sphere };

// What the renderer needs to shade a hit on one Embree geometry.
struct GeometryRecord {
  GeometryKind kind = GeometryKind::Triangles;
  int object = 0;    // index into Scene::objects
  int material = 0;  // index into Scene::materials
  std::size_t primitiveCount = 0;
  // Triangles: 3 floats per vertex (the buffers Embree traces), 3 indices per triangle, and
  // unit vertex normals (3 floats per vertex) or null for flat shading.
  const float* positions = nullptr;
  const std::uint32_t* indices = nullptr;
  const float* normals = nullptr;
  // Texture coordinates (2 floats per vertex; OpenGL's convention, v up) or null.
  const float* uvs = nullptr;
  // Tangents for the material's normal map (4 floats per vertex: render/tangent_frames.h),
  // or null when it has none.
  const float* tangents = nullptr;
  // Sphere.
  glm::vec3 center{0.0f};
  float radius = 0.0f;
  // Index of this geometry's primitive 0 in the light sampler's emitter table, or -1 when
  // its material emits nothing.
  int emitterOffset = -1;
};

class EmbreeScene {
 public:
  // Uploads every object of `scene` and builds the BVH (medium quality, which Embree builds
  // deterministically whatever the thread count). Call it inside the task arena whose
  // threads should build. Throws flypath::Error, located at the object, for a material index
  // out of range, an index out of range, a non-finite vertex or a bad sphere radius, and for
  // any error Embree reports. With `materials` (the shading materials of scene.materials),
  // meshes whose material has a normal map get tangents, and cut-out or single-sided ones
  // Embree filter functions (render/surface_textures.h) that look up `textures`.
  // `uploaded(i)`, when given, is called once object i's triangles are copied into Embree's
  // buffers, before the BVH is built: a caller that owns the scene frees the mesh there, so
  // that a big mesh is not held twice while the BVH's memory grows.
  EmbreeScene(EmbreeDevice& device, const scene::Scene& scene, bool exactSpheres,
              const std::vector<ShadingMaterial>* materials = nullptr,
              const image::TextureCache* textures = nullptr,
              const std::function<void(std::size_t object)>& uploaded = {});
  ~EmbreeScene();
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  RTCScene handle() const { return scene_.get(); }
  std::size_t geometryCount() const { return records_.size(); }
  GeometryRecord& geometry(unsigned geomID) { return records_[geomID]; }
  const GeometryRecord& geometry(unsigned geomID) const { return records_[geomID]; }
  std::size_t triangleCount() const { return triangles_; }
  std::size_t sphereCount() const { return spheres_; }
  // The scene's bounds (lower, upper); both 0 for an empty scene.
  glm::vec3 boundsLower() const { return lower_; }
  glm::vec3 boundsUpper() const { return upper_; }

 private:
  // The arrays behind a triangle geometry; Embree reads them in place.
  struct MeshBuffers {
    std::vector<float> positions;
    std::vector<std::uint32_t> indices;
    std::vector<float> normals;
    std::vector<float> uvs;
    std::vector<float> tangents;
    std::unique_ptr<SurfaceFilter> filter;  // Embree's user data; its address stays put
  };

  void addMesh(RTCDevice device, const scene::SceneObject& object, int objectIndex,
               const ShadingMaterial* material, const image::TextureCache* textures);
  void addSphere(RTCDevice device, const scene::SceneObject& object, int objectIndex);
  void attach(RTCGeometry geometry, GeometryRecord record);

  // Owned, and released also when the constructor throws half-way (a bad object after good
  // ones), which a destructor would not see.
  std::unique_ptr<RTCSceneTy, void (*)(RTCScene)> scene_{nullptr, &rtcReleaseScene};
  std::vector<MeshBuffers> buffers_;
  std::vector<GeometryRecord> records_;  // indexed by geomID
  std::size_t triangles_ = 0;
  std::size_t spheres_ = 0;
  glm::vec3 lower_{0.0f};
  glm::vec3 upper_{0.0f};
};

}  // namespace flypath::render
