#pragma once

// A scene ready to render: render settings, materials, lights, and every object as a world-
// space triangle mesh (NURBS patches already tessellated, transforms applied) or an exact
// sphere. Built from a scene file by parse::loadScene; the renderer reads nothing else.

#include <optional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "core/source_loc.h"
#include "geometry/triangle_mesh.h"

namespace flypath::scene {

struct RenderSettings {
  int width = 1280;
  int height = 720;
  int samplesPerPixel = 16;
  int maxBounces = 4;  // 0: camera ray plus next-event shadow rays, no indirect bounce
  glm::dvec3 background{0.05, 0.05, 0.08};  // linear RGB radiance of rays that escape
  unsigned long long seed = 0;              // the sampler's seed
  // Animated: the noise pattern changes from frame to frame (frame number in the hash);
  // fixed: every frame uses the same pattern.
  enum class SeedMode { Animated, Fixed } seedMode = SeedMode::Animated;
  double exposure = 0.0;  // stops, for tone-mapped outputs (PNG, JPEG, TIFF)
  // `exposure: auto`: one exposure for the whole sequence, metered before the first frame
  // (app/auto_exposure.h); `exposure` is then unused.
  bool autoExposure = false;
  // Camera motion blur: the shutter is open this fraction of the frame interval (0 ... 1),
  // centred on the frame's time; 0 (the default) renders the frame's instant alone.
  double shutter = 0.0;
};

// A GGX-style specular lobe over a diffuse base.
struct Material {
  std::string name;
  glm::dvec3 color{0.8, 0.8, 0.8};  // linear RGB albedo (base colour for metals)
  double roughness = 0.5;           // 0 (mirror) ... 1
  double metallic = 0.0;            // 0 (dielectric, diffuse + specular) ... 1 (metal)
  glm::dvec3 emission{0.0};         // linear RGB emitted radiance
  // A texture that multiplies `color` (image/texture_cache.h: sRGB for 8- and 16-bit files,
  // linear for float ones), looked up at the mesh's texture coordinates; a path, or empty.
  std::string colorTexture;
  // The maps of glTF's metallic-roughness material (paths, or empty): green x roughness and
  // blue x metallic (linear); an sRGB texture multiplying `emission`; a tangent-space normal
  // map (+x along the texture's u, +y along its v, +z out; x and y scaled by normalScale).
  std::string metallicRoughnessTexture;
  std::string emissionTexture;
  std::string normalTexture;
  double normalScale = 1.0;
  // Cut-outs (glTF's alphaMode MASK): where alpha (x the colour texture's alpha) is below
  // alphaCutoff the surface is not there, for every ray.
  double alpha = 1.0;
  bool alphaMask = false;
  double alphaCutoff = 0.5;
  // False: a face exists only from the side its counter-clockwise winding faces (glTF's
  // doubleSided false, back faces culled); rays reach through its back.
  bool doubleSided = true;
  // Each texture's KHR_texture_transform: applied to (u, 1 - v), the image's coordinates from
  // its top-left corner: (s, t) = offset + rotate(rotation) (scale * (u, 1 - v)).
  struct TextureTransform {
    glm::dvec2 offset{0.0};
    double rotation = 0.0;  // radians
    glm::dvec2 scale{1.0};
  };
  TextureTransform colorTransform, metallicRoughnessTransform, emissionTransform, normalTransform;
};

enum class LightType { Sun, Point };

struct Light {
  LightType type = LightType::Sun;
  glm::dvec3 direction{0.0, 0.0, -1.0};  // sun: unit direction the light travels
  glm::dvec3 position{0.0};              // point light
  glm::dvec3 color{1.0};
  // Sun: irradiance (W/m^2-like) on a surface facing it; point: radiant intensity, so the
  // irradiance at distance d facing it is intensity / d^2.
  double intensity = 1.0;
  double angleDegrees = 0.5;  // sun: apparent angular diameter (soft shadows); 0 = hard
};

// The light from infinitely far away that every escaping ray sees: one colour, or an
// equirectangular radiance map (Blender's world-texture convention): z up, the image centre
// (u = 0.5) faces +x, u = 0.5 - atan2(y, x) / (2 pi), v = theta / pi with row 0 at the
// zenith, turned by `rotationDegrees` about z. When a scene has one it replaces
// RenderSettings::background, lights the scene and is importance-sampled.
struct Environment {
  enum class Kind { None, Color, Map } kind = Kind::None;
  glm::dvec3 color{0.0};   // Color: linear RGB radiance
  std::string file;        // Map: resolved against the scene file's folder
  double intensity = 1.0;  // multiplies the colour or the map
  double rotationDegrees = 0.0;
  // Map: linear RGB radiance, 3 floats per texel, rows from the zenith down; every value
  // finite and >= 0 (the loader checks).
  int width = 0;
  int height = 0;
  std::vector<float> rgb;
  SourceLoc source;  // the `environment` entry
};

enum class ObjectKind { NurbsPatch, Mesh, Sphere, Plane };

struct SceneObject {
  std::string name;  // "objects[3]" or the object's `name`
  ObjectKind kind = ObjectKind::Mesh;
  int material = 0;  // index into Scene::materials
  // World-space triangles (for every kind; a sphere's is its tessellation, used by tools
  // such as `tessellate` and plots, while the renderer may trace the exact sphere below).
  geometry::TriangleMesh mesh;
  // The largest measured distance between the exact surface and `mesh`, in world units
  // (0 for meshes and planes, which are exact).
  double maxDeviation = 0.0;
  // How many threads tessellated its patches (a render's --threads bounds them); 0 for what
  // is not tessellated from patches.
  int tessellationThreads = 0;
  struct Sphere {
    glm::dvec3 center{0.0};
    double radius = 1.0;
  };
  std::optional<Sphere> sphere;  // exact sphere, world space
  SourceLoc source;
};

struct Scene {
  std::string file;
  RenderSettings render;
  std::vector<Material> materials;
  std::vector<Light> lights;
  Environment environment;
  std::vector<SceneObject> objects;
};

}  // namespace flypath::scene
