#pragma once

// A scene as its file describes it, before anything is tessellated or loaded: what
// parse::loadSceneDescription produces and buildScene turns into a Scene. Every object keeps
// the location of its entry so that errors found while building still point at the file.

#include <string>
#include <variant>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "core/source_loc.h"
#include "geometry/surface_tessellator.h"
#include "scene/scene.h"
#include "spline/nurbs_surface.h"

namespace flypath::scene {

// Scale, then rotate about x, then y, then z (degrees), then translate.
struct Transform {
  glm::dvec3 translate{0.0};
  glm::dvec3 rotateDegrees{0.0};
  glm::dvec3 scale{1.0};

  glm::dmat4 worldFromObject() const;
};

// One NURBS patch, or several tessellated together and welded where they share boundaries.
struct NurbsShape {
  std::vector<spline::NurbsSurface> patches;
  geometry::TessellationOptions tessellation;
};

struct MeshShape {
  std::string file;  // resolved against the scene file's folder
  // glTF is y-up: turn (x, y, z) -> (x, -z, y) before the object's transform (Blender's
  // importer rotation).
  bool yUpToZUp = false;
  // A `gltf` object: the file's node tree, one scene object per node (and material) with a
  // mesh, instead of one object for the whole file.
  bool nodes = false;
};

struct SphereShape {
  glm::dvec3 center{0.0};
  double radius = 1.0;
  // The chordal tolerance of its triangle mesh (for tools and plots; the renderer traces
  // the exact sphere).
  double tolerance = 0.0;  // 0: radius / 1000
};

struct PlaneShape {
  glm::dvec3 point{0.0};
  glm::dvec3 normal{0.0, 0.0, 1.0};  // unit
  double size = 100.0;               // edge length of the square
};

struct ObjectDescription {
  std::string name;
  ObjectKind kind = ObjectKind::Mesh;
  std::variant<NurbsShape, MeshShape, SphereShape, PlaneShape> shape;
  int material = 0;
  Transform transform;
  SourceLoc source;
};

struct SceneDescription {
  std::string file;
  RenderSettings render;
  std::vector<Material> materials;  // [0] is the default material when none is named
  std::vector<Light> lights;
  Environment environment;  // the map's pixels are read by buildScene
  std::vector<ObjectDescription> objects;
};

}  // namespace flypath::scene
