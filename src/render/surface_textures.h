#pragma once

// The textures of a material at one hit on a triangle mesh, and the Embree filter function
// that makes glTF's cut-outs (alphaMode MASK) and single-sided faces (doubleSided false).
//
// Footprint rule (no ray differentials): a ray carries the camera's pixel cone, so at a hit at
// path length d (camera to the hit, summed over bounces) on a surface seen at angle theta the
// lookup filters over w = d * 2 tan(fovY/2) / height / sqrt|cos theta| in world units (the
// geometric mean of the footprint ellipse's axes), times the triangle's
// sqrt(uv area / world area) in texture units, times sqrt|det| of the texture's transform.
// Distant and slanted textures come from coarser MIP levels and do not shimmer.

#include <cstdint>

#include <embree3/rtcore.h>
#include <glm/vec3.hpp>

#include "image/texture_cache.h"
#include "render/embree_scene.h"
#include "render/material_bsdf.h"
#include "scene/scene.h"

namespace flypath::render {

// KHR_texture_transform as the map from a mesh's (u, v) (v up) to a lookup's (s, t) (t down
// from the image's top row): (s, t) = offset + R (scale * (u, 1 - v)) with
// R = [[cos r, sin r], [-sin r, cos r]], the matrix of the glTF Sample Viewer and three.js,
// which maps the extension's example (offset [0, 1], rotation pi/2, scale 0.5) onto the
// image's lower-left quadrant as its text says.
ShadingMaterial::UvMap uvMap(const scene::Material::TextureTransform& transform);

// `material` at the hit (barycentrics u, v of triangle primID of `g`, which has texture
// coordinates) with every map it has applied: colour x colour texture, roughness x green and
// metallic x blue of the metallic-roughness map, emission x emission texture; and the shading
// normal `ns` (unit, on the side of the unit geometric normal `ng`, which faces the viewer)
// bent by the normal map in the tangent frame of `g` (render/tangent_frames.h), as glTF
// defines it: n = normalize(x t + y b + z n) with x, y scaled by normalScale. On the back of
// a two-sided face the whole frame turns with the normal. `worldFootprint` is the ray cone's
// width at the hit (see above). Only the maps the material has are looked up, each once;
// `thread`: the calling thread's texture context, or null.
ShadingMaterial texturedMaterial(const image::TextureCache& textures,
                                 const ShadingMaterial& material, const GeometryRecord& g,
                                 std::uint32_t primID, float u, float v, float worldFootprint,
                                 const glm::vec3& ng, glm::vec3& ns,
                                 image::TextureCache::ThreadContext* thread = nullptr);

// What the filter function of one triangle geometry needs; Embree's geometry user data.
struct SurfaceFilter {
  const float* positions = nullptr;
  const std::uint32_t* indices = nullptr;
  const float* uvs = nullptr;  // or null
  const image::TextureCache* textures = nullptr;
  int alphaTexture = -1;  // the colour texture, whose alpha cuts out; or -1 (none, or no alpha)
  ShadingMaterial::UvMap alphaUv;
  float opacity = 1.0f;
  float alphaCutoff = 0.5f;
  bool alphaMask = false;  // the material is a cut-out that can cut something out
  bool cullBackFaces = false;
};

// An Embree intersection and occlusion filter (RTCFilterFunctionN): rejects the hits where
// the surface is cut out (alpha, the material's times the colour texture's at the finest MIP
// level, below the cutoff) or where a single-sided face is hit from behind (the ray runs
// along its counter-clockwise normal). Pure, so the order in which Embree calls it does not
// matter: frames stay deterministic.
void filterSurfaceHits(const RTCFilterFunctionNArguments* args);

}  // namespace flypath::render
