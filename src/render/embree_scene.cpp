#include "render/embree_scene.h"

#include <atomic>
#include <cmath>
#include <string>

#include <glm/common.hpp>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/error.h"
#include "render/surface_textures.h"
#include "render/tangent_frames.h"
#include "spline/finite.h"

namespace flypath::render {

namespace {

// Vertices or triangles per parallel range of the copy into Embree's buffers.
constexpr std::size_t kCopyGrain = 1 << 14;

[[noreturn]] void objectError(const scene::SceneObject& object, const std::string& message) {
  throw Error(object.source, "object '" + object.name + "': " + message);
}

}  // namespace

EmbreeScene::~EmbreeScene() = default;

EmbreeScene::EmbreeScene(EmbreeDevice& device, const scene::Scene& scene, bool exactSpheres,
                         const std::vector<ShadingMaterial>* materials,
                         const image::TextureCache* textures,
                         const std::function<void(std::size_t object)>& uploaded) {
  scene_.reset(rtcNewScene(device.handle()));
  device.throwIfError("creating the scene");
  // Static geometry, medium quality: the BVH is built once per sequence and Embree's
  // medium-quality builder is deterministic, so frames do not depend on the thread count.
  rtcSetSceneFlags(handle(), RTC_SCENE_FLAG_NONE);
  rtcSetSceneBuildQuality(handle(), RTC_BUILD_QUALITY_MEDIUM);

  buffers_.reserve(scene.objects.size());
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const scene::SceneObject& object = scene.objects[i];
    if (object.material < 0 || std::size_t(object.material) >= scene.materials.size())
      objectError(object, "material index " + std::to_string(object.material) +
                              " is out of range; the scene has " +
                              std::to_string(scene.materials.size()) + " materials");
    if (exactSpheres && object.sphere)
      addSphere(device.handle(), object, int(i));
    else
      addMesh(device.handle(), object, int(i),
              materials && std::size_t(object.material) < materials->size()
                  ? &(*materials)[std::size_t(object.material)]
                  : nullptr,
              textures);
    device.throwIfError(("adding object '" + object.name + "'").c_str());
    if (uploaded) uploaded(i);
  }

  rtcCommitScene(handle());
  device.throwIfError("building the scene");
  if (!records_.empty()) {
    RTCBounds bounds;
    rtcGetSceneBounds(handle(), &bounds);
    lower_ = glm::vec3(bounds.lower_x, bounds.lower_y, bounds.lower_z);
    upper_ = glm::vec3(bounds.upper_x, bounds.upper_y, bounds.upper_z);
  }
}

void EmbreeScene::attach(RTCGeometry geometry, GeometryRecord record) {
  rtcCommitGeometry(geometry);
  // Explicit IDs, so that records_[geomID] is the table lookup the tracer relies on.
  rtcAttachGeometryByID(handle(), geometry, unsigned(records_.size()));
  // The scene holds the geometry from here on.
  rtcReleaseGeometry(geometry);
  records_.push_back(record);
}

void EmbreeScene::addMesh(RTCDevice device, const scene::SceneObject& object, int objectIndex,
                          const ShadingMaterial* material, const image::TextureCache* textures) {
  const geometry::TriangleMesh& mesh = object.mesh;
  if (mesh.triangles.empty()) return;  // nothing to trace; Embree rejects empty buffers
  const std::size_t vertexCount = mesh.positions.size();
  if (!mesh.normals.empty() && mesh.normals.size() != vertexCount)
    objectError(object, "the mesh has " + std::to_string(mesh.normals.size()) + " normals for " +
                            std::to_string(vertexCount) + " vertices; one per vertex or none");

  // Copied in parallel (over the calling arena's threads); each problem is reported at its
  // first offender, the same whatever the thread count.
  MeshBuffers buffers;
  // One float of padding: Embree loads each vertex as 16 bytes.
  buffers.positions.resize(3 * vertexCount + 1, 0.0f);
  std::atomic<std::size_t> badVertex{vertexCount};
  const auto noteBad = [](std::atomic<std::size_t>& first, std::size_t at) {
    std::size_t seen = first.load();
    while (at < seen && !first.compare_exchange_weak(seen, at)) {
    }
  };
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, vertexCount, kCopyGrain),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      for (std::size_t v = range.begin(); v < range.end(); ++v) {
                        const glm::dvec3& p = mesh.positions[v];
                        const glm::vec3 q(p);
                        if (!(std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z))) {
                          noteBad(badVertex, v);
                          break;  // later vertices of this range cannot come first
                        }
                        buffers.positions[3 * v + 0] = q.x;
                        buffers.positions[3 * v + 1] = q.y;
                        buffers.positions[3 * v + 2] = q.z;
                      }
                    });
  if (const std::size_t v = badVertex.load(); v < vertexCount) {
    // Embree silently drops primitives with a non-finite corner; say so instead.
    if (!spline::isFinite(mesh.positions[v]))
      objectError(object, "vertex " + std::to_string(v) +
                              " has a non-finite position; positions must be finite");
    objectError(object, "vertex " + std::to_string(v) +
                            " lies beyond single precision; coordinates must be below 3e38");
  }
  const std::size_t triangleCount = mesh.triangles.size();
  buffers.indices.resize(3 * triangleCount);
  std::atomic<std::size_t> badTriangle{triangleCount};
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, triangleCount, kCopyGrain),
      [&](const tbb::blocked_range<std::size_t>& range) {
        for (std::size_t t = range.begin(); t < range.end(); ++t) {
          const glm::uvec3& triangle = mesh.triangles[t];
          if (triangle.x >= vertexCount || triangle.y >= vertexCount || triangle.z >= vertexCount) {
            noteBad(badTriangle, t);
            break;
          }
          buffers.indices[3 * t + 0] = triangle.x;
          buffers.indices[3 * t + 1] = triangle.y;
          buffers.indices[3 * t + 2] = triangle.z;
        }
      });
  if (const std::size_t t = badTriangle.load(); t < triangleCount)
    for (int k = 0; k < 3; ++k) {
      const unsigned index = mesh.triangles[t][k];
      if (index >= vertexCount)
        objectError(object, "triangle " + std::to_string(t) + " refers to vertex " +
                                std::to_string(index) + "; the mesh has " +
                                std::to_string(vertexCount) + " vertices");
    }
  if (!mesh.normals.empty()) {
    buffers.normals.resize(3 * vertexCount);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, vertexCount, kCopyGrain),
                      [&](const tbb::blocked_range<std::size_t>& range) {
                        for (std::size_t v = range.begin(); v < range.end(); ++v) {
                          // A broken normal becomes 0, which shading replaces by the
                          // geometric normal.
                          const glm::dvec3& n = mesh.normals[v];
                          const bool usable = spline::isFinite(n) && glm::length(n) > 1e-12;
                          const glm::vec3 unit =
                              usable ? glm::vec3(glm::normalize(n)) : glm::vec3(0.0f);
                          buffers.normals[3 * v + 0] = unit.x;
                          buffers.normals[3 * v + 1] = unit.y;
                          buffers.normals[3 * v + 2] = unit.z;
                        }
                      });
  }

  if (mesh.uvs.size() == vertexCount) {
    buffers.uvs.resize(2 * vertexCount);
    for (std::size_t v = 0; v < vertexCount; ++v) {
      buffers.uvs[2 * v + 0] = float(mesh.uvs[v].x);
      buffers.uvs[2 * v + 1] = float(mesh.uvs[v].y);
    }
  }

  if (material && material->normalTexture >= 0 && !buffers.uvs.empty())
    buffers.tangents = vertexTangents(
        buffers.positions.data(), buffers.normals.empty() ? nullptr : buffers.normals.data(),
        buffers.uvs.data(), vertexCount, buffers.indices.data(), mesh.triangles.size());

  RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  // A colour texture without alpha cuts nothing out (its alpha is 1), so it is not looked up
  // per hit; a cut-out with no such texture and an opacity at or above the cutoff keeps every
  // hit, so it needs no filter at all (Embree calls a filter for every candidate hit).
  const int alphaTexture = material && textures && material->colorTexture >= 0 &&
                                   textures->hasAlpha(material->colorTexture)
                               ? material->colorTexture
                               : -1;
  const bool cutsOut = material && material->alphaMask &&
                       (alphaTexture >= 0 || !(material->opacity >= material->alphaCutoff));
  if (material && (cutsOut || !material->doubleSided)) {
    // Cut-outs and single-sided faces: hits are accepted or rejected by the filter, for
    // camera, bounce and shadow rays alike.
    buffers.filter = std::make_unique<SurfaceFilter>();
    SurfaceFilter& filter = *buffers.filter;
    filter.positions = buffers.positions.data();
    filter.indices = buffers.indices.data();
    filter.uvs = buffers.uvs.empty() ? nullptr : buffers.uvs.data();
    filter.textures = textures;
    filter.alphaTexture = alphaTexture;
    filter.alphaUv = material->colorUv;
    filter.opacity = material->opacity;
    filter.alphaCutoff = material->alphaCutoff;
    filter.alphaMask = cutsOut;
    filter.cullBackFaces = !material->doubleSided;
    rtcSetGeometryUserData(geometry, buffers.filter.get());
    rtcSetGeometryIntersectFilterFunction(geometry, filterSurfaceHits);
    rtcSetGeometryOccludedFilterFunction(geometry, filterSurfaceHits);
  }
  rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                             buffers.positions.data(), 0, 3 * sizeof(float), vertexCount);
  rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                             buffers.indices.data(), 0, 3 * sizeof(std::uint32_t), triangleCount);

  GeometryRecord record;
  record.kind = GeometryKind::Triangles;
  record.object = objectIndex;
  record.material = object.material;
  record.primitiveCount = mesh.triangles.size();
  record.positions = buffers.positions.data();
  record.indices = buffers.indices.data();
  record.normals = buffers.normals.empty() ? nullptr : buffers.normals.data();
  record.uvs = buffers.uvs.empty() ? nullptr : buffers.uvs.data();
  record.tangents = buffers.tangents.empty() ? nullptr : buffers.tangents.data();
  buffers_.push_back(std::move(buffers));  // moving a vector keeps its storage in place
  attach(geometry, record);
  triangles_ += mesh.triangles.size();
}

void EmbreeScene::addSphere(RTCDevice device, const scene::SceneObject& object, int objectIndex) {
  const scene::SceneObject::Sphere& sphere = *object.sphere;
  if (!spline::isFinite(sphere.center))
    objectError(object, "the sphere's centre is not finite; it must be");
  if (!(std::isfinite(sphere.radius) && sphere.radius > 0.0))
    objectError(object, "the sphere's radius is " + std::to_string(sphere.radius) +
                            "; it must be finite and > 0");

  RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_SPHERE_POINT);
  auto* point = static_cast<float*>(rtcSetNewGeometryBuffer(
      geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, 4 * sizeof(float), 1));
  if (!point) {
    rtcReleaseGeometry(geometry);
    return;  // the error callback has the reason; the caller throws it
  }
  GeometryRecord record;
  record.kind = GeometryKind::Sphere;
  record.object = objectIndex;
  record.material = object.material;
  record.primitiveCount = 1;
  record.center = glm::vec3(sphere.center);
  record.radius = float(sphere.radius);
  point[0] = record.center.x;
  point[1] = record.center.y;
  point[2] = record.center.z;
  point[3] = record.radius;
  attach(geometry, record);
  ++spheres_;
}

}  // namespace flypath::render
