#include "scene/scene_builder.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "core/error.h"
#include "geometry/mesh_import.h"
#include "geometry/primitives.h"
#include "geometry/surface_tessellator.h"
#include "geometry/triangle_mesh.h"
#include "image/radiance_image.h"

namespace flypath::scene {

namespace {

// The world-space mesh of one part of an object, checked, or throws Error at its entry.
void finishMesh(SceneObject& object, const ObjectDescription& description) {
  object.mesh.name = object.name;
  geometry::transformMesh(object.mesh, description.transform.worldFromObject());
  // Nothing non-finite or degenerate reaches a renderer (Embree would drop it silently).
  geometry::removeDegenerateTriangles(object.mesh);
  if (auto problem = geometry::meshProblem(object.mesh))
    throw Error(description.source, object.name + ": " + *problem);
  if (object.mesh.triangleCount() == 0)
    throw Error(description.source, object.name + " has no triangles to render");
}

Material::TextureTransform sceneTransform(const geometry::TextureTransform& t) {
  return Material::TextureTransform{t.offset, t.rotation, t.scale};
}

// The scene material for a mesh file's material.
Material sceneMaterial(const geometry::ImportedMaterial& imported, const std::string& name) {
  Material material;
  material.name = name;
  material.color = imported.color;
  material.roughness = imported.roughness;
  material.metallic = imported.metallic;
  material.emission = imported.emission;
  material.colorTexture = imported.colorTexture;
  material.metallicRoughnessTexture = imported.metallicRoughnessTexture;
  material.emissionTexture = imported.emissionTexture;
  material.normalTexture = imported.normalTexture;
  material.normalScale = imported.normalScale;
  material.alpha = imported.alpha;
  material.alphaMask = imported.alphaMode == geometry::AlphaMode::Mask;
  material.alphaCutoff = imported.alphaCutoff;
  material.doubleSided = imported.doubleSided;
  material.colorTransform = sceneTransform(imported.colorTransform);
  material.metallicRoughnessTransform = sceneTransform(imported.metallicRoughnessTransform);
  material.emissionTransform = sceneTransform(imported.emissionTransform);
  material.normalTransform = sceneTransform(imported.normalTransform);
  return material;
}

// A mesh object that names no material takes the file's (OBJ/MTL, glTF): one scene object
// per material of the file, each with a scene material made from the file's, appended to
// `materials`. Parts with no material in the file get the default material. A `gltf` object
// gives one scene object per node and material, named "name/node"; with a `material` every
// part takes that one instead.
std::vector<SceneObject> buildMaterialMeshes(const ObjectDescription& description,
                                             const MeshShape& shape,
                                             std::vector<Material>& materials) {
  geometry::ImportedModel model =
      shape.nodes ? geometry::importGltfScene(shape.file, description.source, shape.yUpToZUp)
                  : geometry::importModel(shape.file, description.source, shape.yUpToZUp);
  const bool own = description.material != 0;
  std::vector<int> materialIndex(model.materials.size());
  if (!own)
    for (std::size_t m = 0; m < model.materials.size(); ++m) {
      const geometry::ImportedMaterial& imported = model.materials[m];
      materialIndex[m] = int(materials.size());
      materials.push_back(sceneMaterial(
          imported,
          description.name + "/" + (imported.name.empty() ? std::to_string(m) : imported.name)));
    }
  std::vector<SceneObject> objects;
  for (geometry::MeshPart& part : model.parts) {
    SceneObject object;
    object.name = description.name;
    if (shape.nodes) object.name += "/" + part.node;
    const bool several =
        shape.nodes
            ? std::count_if(model.parts.begin(), model.parts.end(),
                            [&](const geometry::MeshPart& p) { return p.node == part.node; }) > 1
            : model.parts.size() > 1;
    if (several && part.material >= 0)
      object.name += " (" + model.materials[std::size_t(part.material)].name + ")";
    object.kind = description.kind;
    object.material = own ? description.material
                          : (part.material >= 0 ? materialIndex[std::size_t(part.material)] : 0);
    object.source = description.source;
    object.mesh = std::move(part.mesh);
    finishMesh(object, description);
    objects.push_back(std::move(object));
  }
  return objects;
}

// Builds one object's world-space mesh (and exact sphere), or throws Error at its entry.
SceneObject buildObject(const ObjectDescription& description) {
  SceneObject object;
  object.name = description.name;
  object.kind = description.kind;
  object.material = description.material;
  object.source = description.source;
  const glm::dmat4 worldFromObject = description.transform.worldFromObject();
  const double stretch = geometry::maxStretch(worldFromObject);

  if (const auto* nurbs = std::get_if<NurbsShape>(&description.shape)) {
    // The tolerance is in world units: tessellate finer by the transform's largest stretch.
    geometry::TessellationOptions options = nurbs->tessellation;
    options.tolerance /= stretch;
    geometry::Tessellation tessellation =
        geometry::tessellate(nurbs->patches, options, object.name);
    object.mesh = std::move(tessellation.mesh);
    object.maxDeviation = tessellation.maxDeviation * stretch;
    object.tessellationThreads = tessellation.threads;
  } else if (const auto* mesh = std::get_if<MeshShape>(&description.shape)) {
    // One mesh in the object's own material (the file's materials are not used).
    // The first part is moved, not copied: a big mesh is held once.
    for (geometry::MeshPart& part :
         geometry::importModel(mesh->file, description.source, mesh->yUpToZUp).parts) {
      if (object.mesh.positions.empty())
        object.mesh = std::move(part.mesh);
      else
        geometry::appendMesh(object.mesh, part.mesh);
      part.mesh = geometry::TriangleMesh();  // freed at once, not after the last part
    }
  } else if (const auto* sphere = std::get_if<SphereShape>(&description.shape)) {
    // The exact sphere for the renderer; its tessellation for everything else. A transform
    // that does not scale uniformly would make it an ellipsoid: keep the mesh only then.
    geometry::TessellationOptions options;
    options.tolerance =
        (sphere->tolerance > 0 ? sphere->tolerance : 1e-3 * sphere->radius) / stretch;
    geometry::Tessellation tessellation = geometry::sphereMesh(
        sphere->center, sphere->radius, options, object.name, description.source);
    object.mesh = std::move(tessellation.mesh);
    object.maxDeviation = tessellation.maxDeviation * stretch;
    const glm::dvec3 center = glm::dvec3(worldFromObject * glm::dvec4(sphere->center, 1.0));
    const double sx = glm::length(glm::dvec3(worldFromObject[0]));
    const double sy = glm::length(glm::dvec3(worldFromObject[1]));
    const double sz = glm::length(glm::dvec3(worldFromObject[2]));
    if (std::abs(sx - sy) <= 1e-12 * sx && std::abs(sx - sz) <= 1e-12 * sx)
      object.sphere = SceneObject::Sphere{center, sphere->radius * sx};
  } else {
    const auto& plane = std::get<PlaneShape>(description.shape);
    object.mesh = geometry::planeMesh(plane.point, plane.normal, plane.size, 1, object.name,
                                      description.source)
                      .mesh;
  }
  finishMesh(object, description);
  return object;
}

// Reads the map's texels and checks them: radiance is finite and >= 0, and a NaN or negative
// texel (a broken bake, a subtracted plate) would otherwise be a black hole or a firefly.
void loadEnvironmentMap(Environment& environment) {
  const std::string what = "environment.file";
  image::RadianceImage map = image::readRadianceImage(environment.file, environment.source, what);
  std::size_t bad = 0, first = 0;
  for (std::size_t i = 0; i < map.rgb.size(); ++i)
    if (!(std::isfinite(map.rgb[i]) && map.rgb[i] >= 0.0f)) {
      if (bad++ == 0) first = i / 3;
    }
  if (bad > 0) {
    const std::size_t width = std::size_t(map.width);
    throw Error(environment.source,
                what + " '" + environment.file + "' has " + std::to_string(bad) +
                    (bad == 1 ? " value that is" : " values that are") +
                    " negative, infinite or NaN (the first in the texel at x " +
                    std::to_string(first % width) + ", y " + std::to_string(first / width) +
                    "); an environment map holds radiance, finite and >= 0");
  }
  environment.width = map.width;
  environment.height = map.height;
  environment.rgb = std::move(map.rgb);
}

}  // namespace

Scene buildScene(const SceneDescription& description, const BuildProgress& progress,
                 geometry::WorkerThreads* workers) {
  if (workers) {
    Scene scene;
    workers->run([&] { scene = buildScene(description, progress, nullptr); });
    return scene;
  }
  Scene scene;
  scene.file = description.file;
  scene.render = description.render;
  scene.materials = description.materials;
  scene.lights = description.lights;
  scene.environment = description.environment;
  if (scene.environment.kind == Environment::Kind::Map) loadEnvironmentMap(scene.environment);
  scene.objects.reserve(description.objects.size());
  for (size_t i = 0; i < description.objects.size(); ++i) {
    const ObjectDescription& object = description.objects[i];
    try {
      const auto* mesh = std::get_if<MeshShape>(&object.shape);
      if (mesh && (object.material == 0 || mesh->nodes)) {
        for (SceneObject& part : buildMaterialMeshes(object, *mesh, scene.materials))
          scene.objects.push_back(std::move(part));
      } else {
        scene.objects.push_back(buildObject(object));
      }
    } catch (const IoError&) {
      throw;
    } catch (const Error& e) {
      // Errors from geometry name the problem; the scene file says where.
      std::vector<Diagnostic> located;
      for (const Diagnostic& d : e.diagnostics())
        located.push_back(Diagnostic{d.loc.line > 0 ? d.loc : object.source, d.message});
      throw Error(std::move(located));
    }
    if (progress) progress(i, description.objects.size(), scene.objects.back());
  }
  return scene;
}

void releaseMeshes(Scene& scene) {
  for (SceneObject& object : scene.objects) object.mesh = geometry::TriangleMesh();
}

}  // namespace flypath::scene
