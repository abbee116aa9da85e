#pragma once

// The BSDF of a flypath material: a GGX specular lobe over a diffuse base, blended toward a
// metal by `metallic`. Reflection only; surfaces are two-sided (the tracer turns the frame
// toward the viewer).
//
//   f = (1 - m) [ c (1 - Ec(mu_o)) (1 - Ec(mu_i)) / (pi (1 - Ec_avg))     diffuse base
//                 + w f_ggx(F = Schlick(0.04)) ]                          dielectric coat
//     + m [ f_ggx(F = Schlick(c)) + f_ms(c) ]                             metal
//
// with c the colour, m metallic, r the roughness, alpha = max(r^2, 1e-3), w = 1 - r the
// coat's weight and Ec = w E(mu, alpha, 0.04) the coat's directional albedo (see
// specular_albedo.h). The base receives exactly the energy the coat does not reflect
// (Kelemen and Szirmay-Kalos 2001), so a white dielectric reflects all light at any
// roughness; f_ms is Kulla and Conty's multiple-scattering lobe, so a white metal does too.
// The coat fades out with roughness so that roughness 1 is an exactly Lambertian surface:
// matte means matte, and the closed forms of diffuse lighting hold.
//
// Sampling: visible GGX normals (Heitz 2018) or a cosine-weighted direction, chosen in
// proportion to the energy the lobes reflect toward wo; pdf() is the pdf of that mixture.

#include <string>

#include <glm/vec3.hpp>

#include "render/specular_albedo.h"
#include "scene/scene.h"

namespace flypath::render {

// A material in the form shading needs, with the quantities that depend only on it.
struct ShadingMaterial {
  glm::vec3 color{0.8f};
  float roughness = 0.5f;
  float metallic = 0.0f;
  glm::vec3 emission{0.0f};
  bool emits = false;
  // Derived.
  float alpha = 0.25f;
  float coatWeight = 0.5f;  // (1 - r): the dielectric coat's strength
  SpecularAlbedo::Row row;
  float coatAverage = 0.0f;             // Ec_avg
  float metalAverage = 0.0f;            // E_avg with F = 1
  glm::vec3 multipleScatterTint{0.0f};  // Kulla-Conty's F_avg^2 E_avg / (1 - F_avg (1 - E_avg))
  // The texture multiplying `color` (an index into the renderer's image::TextureCache), or -1.
  int colorTexture = -1;
  // glTF's other maps (render/surface_textures.h), each an index or -1: metallic-roughness
  // (linear), emission (sRGB) and the tangent-space normal map (linear).
  int metallicRoughnessTexture = -1;
  int emissionTexture = -1;
  int normalTexture = -1;
  float normalScale = 1.0f;
  // Each map's KHR_texture_transform as the affine map from the mesh's (u, v) to the texture
  // lookup's (s, t): s = m[0] u + m[1] v + m[2], t = m[3] u + m[4] v + m[5]. The default is
  // (u, 1 - v): OpenGL's v runs up from the bottom row, OpenImageIO's t down from the top.
  struct UvMap {
    float m[6] = {1.0f, 0.0f, 0.0f, 0.0f, -1.0f, 1.0f};
  };
  UvMap colorUv, metallicRoughnessUv, emissionUv, normalUv;
  // Cut-outs and culling, applied by the Embree filter functions (surface_textures.h).
  float opacity = 1.0f;  // alpha (x the colour texture's alpha where it has one)
  bool alphaMask = false;
  float alphaCutoff = 0.5f;
  bool doubleSided = true;
  bool textured() const {
    return colorTexture >= 0 || metallicRoughnessTexture >= 0 || emissionTexture >= 0 ||
           normalTexture >= 0;
  }
};

// `material` with its colour replaced by `color` (each component in [0, 1]) and the terms
// that depend on it updated: a textured material at one shading point.
ShadingMaterial withColor(const ShadingMaterial& material, const glm::vec3& color);

// `material` with colour, roughness and metallic replaced (each in [0, 1]) and every derived
// term updated: a material whose metallic-roughness map varies over the surface.
ShadingMaterial withSurface(const ShadingMaterial& material, const glm::vec3& color,
                            float roughness, float metallic);

// Throws flypath::Error, located at the scene file and naming the material, when a colour or
// emission component is negative or not finite, a colour component exceeds 1, or roughness
// or metallic lie outside [0, 1].
ShadingMaterial makeShadingMaterial(const scene::Material& material, const std::string& file);

// The BSDF at one shading point, in its local frame (normal +z), for a fixed outgoing
// direction wo with wo.z > 0.
class Bsdf {
 public:
  Bsdf(const ShadingMaterial& material, const glm::vec3& wo);

  // f(wo, wi) |cos(theta_i)|, 0 for wi below the surface; and in `pdf` the solid-angle
  // density with which sample() returns wi.
  glm::vec3 evaluate(const glm::vec3& wi, float& pdf) const;

  struct Sample {
    glm::vec3 wi{0.0f};
    glm::vec3 weight{0.0f};  // f |cos| / pdf
    float pdf = 0.0f;
  };
  // Samples wi from (uLobe, u1, u2), uniform in [0, 1). False when the material reflects
  // nothing or the sample left the hemisphere (the path ends there).
  bool sample(float uLobe, float u1, float u2, Sample& out) const;

  // Reflects nothing (a black matte dielectric): no sample, no light.
  bool black() const { return specularProbability_ < 0.0f; }

 private:
  const ShadingMaterial& material_;
  glm::vec3 wo_;
  float coatAlbedoO_ = 0.0f;   // Ec(mu_o)
  float metalAlbedoO_ = 0.0f;  // E(mu_o) with F = 1
  float diffuseScale_ = 0.0f;  // (1 - m) (1 - Ec(mu_o)) / (pi (1 - Ec_avg))
  glm::vec3 msScale_{0.0f};    // m tint (1 - E1(mu_o)) / (pi (1 - E1_avg))
  float lambdaO_ = 0.0f;
  float specularProbability_ = 0.0f;  // < 0: nothing to sample
  // Roughness 1 and not metallic: exactly Lambertian, so evaluate() and sample() skip the
  // specular lobe and the albedo tables (the same values, a fraction of the work).
  bool lambertian_ = false;
};

// Luminance of linear Rec. 709 RGB.
inline float luminance(const glm::vec3& c) {
  return 0.2126f * c.x + 0.7152f * c.y + 0.0722f * c.z;
}

}  // namespace flypath::render
