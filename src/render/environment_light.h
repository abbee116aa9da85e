#pragma once

// The environment: radiance from infinitely far away along every direction a ray escapes in,
// one colour or an equirectangular map (scene::Environment has the convention: z up, u = 0.5
// facing +x, u = 0.5 - atan2(y, x) / (2 pi), row 0 at the zenith, turned about z).
//
// The map's radiance is piecewise constant over its texels (the nearest texel; no filtering,
// so that the radiance the tracer adds is exactly the function it samples). Importance
// sampling follows PBRT 4th ed., 12.5.2: a piecewise-constant 2D distribution over (u, v)
// with density proportional to luminance x sin(theta) of each texel (the sine is the
// Jacobian of the sphere's area, so polar texels are not oversampled), sampled by its
// marginal over rows and the conditional over the row's texels; a direction's solid-angle
// density is p(u, v) / (2 pi^2 sin theta). A constant colour is sampled uniformly over the
// sphere (density 1 / (4 pi)). The tracer combines these samples with BSDF sampling by MIS.

#include <cstddef>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "render/guided_cdf.h"
#include "render/light_sampling.h"
#include "scene/scene.h"

namespace flypath::render {

class EnvironmentLight {
 public:
  // No environment: nothing is ever added.
  EnvironmentLight() = default;
  // Throws flypath::Error at the environment's entry for a negative or non-finite intensity,
  // a map whose size does not match its pixels, or a texel that is negative or not finite.
  // `importanceSampled` false: no light samples are drawn (escaping BSDF rays alone find
  // the environment; for tests and comparisons).
  EnvironmentLight(const scene::Environment& environment, bool importanceSampled);

  bool present() const { return kind_ != scene::Environment::Kind::None; }
  // Whether shading points draw light samples from it.
  bool sampled() const { return sampled_; }

  // The radiance arriving along -dir, i.e. seen looking in the unit direction `dir`.
  glm::vec3 radiance(const glm::vec3& dir) const;
  // radiance(dir) and pdf(dir) at once, from one mapping of the direction (a ray that escapes
  // after a BSDF sample needs both); the same values.
  glm::vec3 radiance(const glm::vec3& dir, float& pdf) const;
  // A direction toward the environment from (u, v) uniform in [0, 1); false where the
  // density is zero (a black map).
  bool sample(float u, float v, LightSample& out) const;
  // The solid-angle density with which sample() returns the unit direction `dir`.
  float pdf(const glm::vec3& dir) const;

  // The (u, v) in [0, 1) of a unit direction, and back (the mapping convention above).
  glm::vec2 uvOf(const glm::vec3& dir) const;
  glm::vec3 directionOf(float u, float v) const;

 private:
  // The texel (column, row) holding (u, v).
  std::size_t texelIndex(float u, float v) const;

  scene::Environment::Kind kind_ = scene::Environment::Kind::None;
  bool sampled_ = false;
  glm::vec3 color_{0.0f};  // Color: radiance x intensity
  int width_ = 0, height_ = 0;
  // Each texel's radiance x intensity and its density p(u, v) (0 when not sampled), row by
  // row: a sample reads both, so they share a cache line.
  struct Texel {
    glm::vec3 radiance{0.0f};
    float density = 0.0f;
  };
  std::vector<Texel> texels_;
  float rotationTurns_ = 0.0f;  // rotation / 360
  // Sampling: the marginal CDF over rows (one table of height + 1 values from 0 to 1) and the
  // conditional CDF of each row (height tables of width + 1 values from 0 to 1).
  GuidedCdfs rowCdf_;
  GuidedCdfs columnCdf_;
};

}  // namespace flypath::render
