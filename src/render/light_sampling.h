#pragma once

// Next-event estimation: sampling a direction toward each light from a shading point, and the
// densities multiple importance sampling needs when a BSDF-sampled ray finds a light itself.
//
// Suns are uniform-radiance discs of the given angular diameter (uniform cone sampling; an
// angle of 0 is a delta light with hard shadows); their radiance L is such that a surface
// facing the sun receives the given irradiance: E = L pi sin^2(theta_max). Point lights are
// delta lights of radiant intensity I (irradiance I / d^2). Emissive geometry emits its
// material's radiance from both sides of every triangle and from the outside and inside of
// exact spheres; one emitting primitive is chosen per shading point in proportion to its
// power (area x luminance), then a triangle is sampled uniformly by area and a sphere
// uniformly within the cone it subtends (by area from inside it). Sources: Pharr, Jakob and
// Humphreys, "Physically Based Rendering", 4th ed., ch. 12 (lights) and 13.4 (MIS).

#include <cstdint>
#include <limits>
#include <vector>

#include <glm/vec3.hpp>

#include "render/embree_scene.h"
#include "render/material_bsdf.h"
#include "scene/scene.h"

namespace flypath::render {

// One sampled direction toward a light.
struct LightSample {
  glm::vec3 wi{0.0f};  // unit, from the shading point toward the light
  float distance = std::numeric_limits<float>::infinity();  // to the light point
  glm::vec3 radianceOverPdf{0.0f};                          // incident radiance / solid-angle pdf
  float pdf = 0.0f;  // solid-angle pdf; 0 for delta lights (no MIS)
};

// The power heuristic (beta = 2) weight pdf^2 / (pdf^2 + otherPdf^2) of a sample drawn with
// density `pdf` > 0 against one other strategy of density `otherPdf` (Veach 1997, 9.2.4;
// PBRT 4th ed. 2.2.3), written with the ratio so that the huge densities of tiny sun discs
// and near-mirror lobes cannot overflow into inf / inf.
inline float powerHeuristic(float pdf, float otherPdf) {
  const float r = otherPdf / pdf;
  return 1.0f / (1.0f + r * r);
}

class LightSampler {
 public:
  // Gathers the scene's lights and every primitive whose material emits, and records in
  // each emitting geometry its emitterOffset. Throws flypath::Error (at the scene file) for a
  // light with a non-finite or negative intensity or colour, a zero sun direction, or a sun
  // angle outside [0, 90] degrees.
  LightSampler(const scene::Scene& scene, EmbreeScene& embreeScene,
               const std::vector<ShadingMaterial>& materials);

  // Suns and point lights, which every shading point samples, each with its own shadow ray.
  int analyticLightCount() const { return int(suns_.size() + points_.size()); }
  bool sampleAnalytic(int light, const glm::vec3& point, float u, float v, LightSample& out) const;

  // Emitting primitives, of which a shading point samples one.
  bool hasEmitters() const { return !emitters_.empty(); }
  std::size_t emitterCount() const { return emitters_.size(); }
  bool sampleEmitter(const glm::vec3& point, float uChoice, float u, float v,
                     LightSample& out) const;
  // The solid-angle density with which sampleEmitter, called at `from`, returns the
  // direction toward `hitPoint` on emitter `emitterIndex` (geometry's emitterOffset +
  // primID), whose unit geometric normal is `normal`.
  float emitterPdf(int emitterIndex, const glm::vec3& from, const glm::vec3& hitPoint,
                   const glm::vec3& normal) const;

  // The radiance of the sun discs along the unit direction `dir` of a ray that escapes,
  // each weighted for MIS against its own next-event sample by the power heuristic with the
  // BSDF density `bsdfPdf` (0: a camera ray, weight 1).
  glm::vec3 sunRadiance(const glm::vec3& dir, float bsdfPdf) const;

 private:
  struct Sun {
    glm::vec3 towardSun;  // unit
    glm::vec3 tangent, bitangent;
    glm::vec3 irradiance;  // colour x intensity
    float cosMax = 1.0f;   // cos of the half angle; 1 for a delta sun
    float oneMinusCosMax = 0.0f;
    glm::vec3 radiance{0.0f};         // disc radiance (0 for a delta sun)
    float pdf = 0.0f;                 // 1 / solid angle (0 for a delta sun)
    glm::vec3 radianceOverPdf{0.0f};  // what one cone sample carries
  };
  struct Point {
    glm::vec3 position;
    glm::vec3 intensity;  // colour x intensity
  };
  struct Emitter {
    const GeometryRecord* geometry;
    std::uint32_t primitive;
    glm::vec3 emission;
    float area;
    float probability;  // of being chosen
  };

  std::vector<Sun> suns_;
  std::vector<Point> points_;
  std::vector<Emitter> emitters_;
  std::vector<double> cdf_;  // cdf_[i] = total power of emitters 0..i, normalized to end at 1
};

}  // namespace flypath::render
