#include "render/environment_light.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "core/error.h"
#include "render/material_bsdf.h"
#include "render/sampling_warps.h"

namespace flypath::render {

namespace {

constexpr float kPi = std::numbers::pi_v<float>;

}  // namespace

EnvironmentLight::EnvironmentLight(const scene::Environment& environment, bool importanceSampled)
    : kind_(environment.kind) {
  using Kind = scene::Environment::Kind;
  if (kind_ == Kind::None) return;
  const SourceLoc& where = environment.source;
  if (!(std::isfinite(environment.intensity) && environment.intensity >= 0.0))
    throw Error(where, "the environment's intensity is " + std::to_string(environment.intensity) +
                           "; it must be finite and >= 0");
  rotationTurns_ = float(environment.rotationDegrees / 360.0);
  const double intensity = environment.intensity;
  if (kind_ == Kind::Color) {
    const glm::dvec3 c = environment.color * intensity;
    if (!(std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z)) || c.x < 0 || c.y < 0 ||
        c.z < 0)
      throw Error(where, "the environment's colour must be finite and >= 0");
    color_ = glm::vec3(c);
    sampled_ = importanceSampled && luminance(color_) > 0.0f;
    return;
  }

  width_ = environment.width;
  height_ = environment.height;
  const std::size_t count = std::size_t(width_) * std::size_t(height_);
  if (width_ < 1 || height_ < 1 || environment.rgb.size() != 3 * count)
    throw Error(where, "the environment map '" + environment.file + "' has no pixels");
  texels_.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    const float* p = &environment.rgb[3 * i];
    for (int c = 0; c < 3; ++c)
      if (!(std::isfinite(p[c]) && p[c] >= 0.0f))
        throw Error(where, "the environment map '" + environment.file + "' has a texel (x " +
                               std::to_string(i % std::size_t(width_)) + ", y " +
                               std::to_string(i / std::size_t(width_)) +
                               ") that is negative or not finite; radiance must be >= 0");
    texels_[i].radiance =
        glm::vec3(float(p[0] * intensity), float(p[1] * intensity), float(p[2] * intensity));
  }
  if (!importanceSampled) return;

  // Luminance x sin(theta) at each row's centre, summed in double.
  std::vector<double> weight(count);
  std::vector<double> rowSum(std::size_t(height_), 0.0);
  double total = 0.0;
  for (int y = 0; y < height_; ++y) {
    const double sinTheta = std::sin(std::numbers::pi * (y + 0.5) / height_);
    for (int x = 0; x < width_; ++x) {
      const std::size_t i = std::size_t(y) * std::size_t(width_) + std::size_t(x);
      weight[i] = double(luminance(texels_[i].radiance)) * sinTheta;
      rowSum[std::size_t(y)] += weight[i];
    }
    total += rowSum[std::size_t(y)];
  }
  if (!(total > 0.0)) return;  // black: nothing to sample
  sampled_ = true;
  std::vector<float> rowCdf(std::size_t(height_) + 1);
  std::vector<float> columnCdf(std::size_t(height_) * (std::size_t(width_) + 1));
  double running = 0.0;
  rowCdf[0] = 0.0f;
  for (int y = 0; y < height_; ++y) {
    running += rowSum[std::size_t(y)];
    rowCdf[std::size_t(y) + 1] = y + 1 == height_ ? 1.0f : float(running / total);
    float* cdf = &columnCdf[std::size_t(y) * (std::size_t(width_) + 1)];
    double inRow = 0.0;
    cdf[0] = 0.0f;
    for (int x = 0; x < width_; ++x) {
      const std::size_t i = std::size_t(y) * std::size_t(width_) + std::size_t(x);
      inRow += weight[i];
      cdf[x + 1] = rowSum[std::size_t(y)] > 0.0
                       ? (x + 1 == width_ ? 1.0f : float(inRow / rowSum[std::size_t(y)]))
                       : float(x + 1) / float(width_);
      texels_[i].density = float(weight[i] * double(count) / total);
    }
  }
  rowCdf_ = GuidedCdfs(std::move(rowCdf), 1, std::size_t(height_));
  columnCdf_ = GuidedCdfs(std::move(columnCdf), std::size_t(height_), std::size_t(width_));
}

glm::vec2 EnvironmentLight::uvOf(const glm::vec3& dir) const {
  float u = 0.5f - std::atan2(dir.y, dir.x) / (2.0f * kPi) + rotationTurns_;
  u -= std::floor(u);
  const float v = std::acos(std::clamp(dir.z, -1.0f, 1.0f)) / kPi;
  return glm::vec2(u, v);
}

glm::vec3 EnvironmentLight::directionOf(float u, float v) const {
  const float phi = 2.0f * kPi * (0.5f - u + rotationTurns_);
  const float theta = kPi * v;
  const float sinTheta = std::sin(theta);
  return glm::vec3(sinTheta * std::cos(phi), sinTheta * std::sin(phi), std::cos(theta));
}

std::size_t EnvironmentLight::texelIndex(float u, float v) const {
  const int x = std::clamp(int(u * float(width_)), 0, width_ - 1);
  const int y = std::clamp(int(v * float(height_)), 0, height_ - 1);
  return std::size_t(y) * std::size_t(width_) + std::size_t(x);
}

glm::vec3 EnvironmentLight::radiance(const glm::vec3& dir) const {
  switch (kind_) {
    case scene::Environment::Kind::None:
      return glm::vec3(0.0f);
    case scene::Environment::Kind::Color:
      return color_;
    case scene::Environment::Kind::Map:
      break;
  }
  const glm::vec2 uv = uvOf(dir);
  return texels_[texelIndex(uv.x, uv.y)].radiance;
}

glm::vec3 EnvironmentLight::radiance(const glm::vec3& dir, float& pdf) const {
  if (kind_ != scene::Environment::Kind::Map) {
    pdf = this->pdf(dir);
    return radiance(dir);
  }
  const glm::vec2 uv = uvOf(dir);
  const Texel& texel = texels_[texelIndex(uv.x, uv.y)];
  pdf = 0.0f;
  const float sinTheta = std::sqrt(dir.x * dir.x + dir.y * dir.y);
  if (sampled_ && sinTheta > 0.0f) pdf = texel.density / (2.0f * kPi * kPi * sinTheta);
  return texel.radiance;
}

bool EnvironmentLight::sample(float u, float v, LightSample& out) const {
  if (!sampled_) return false;
  if (kind_ == scene::Environment::Kind::Color) {
    // Uniform over the sphere.
    const float z = 1.0f - 2.0f * u;
    const float r = std::sqrt(std::max(0.0f, 1.0f - z * z));
    float s, c;
    sinCos2Pi(v, s, c);
    out.wi = glm::vec3(r * c, r * s, z);
    out.distance = std::numeric_limits<float>::infinity();
    out.pdf = 1.0f / (4.0f * kPi);
    out.radianceOverPdf = color_ * (4.0f * kPi);
    return true;
  }
  float dv, du;
  const std::size_t row = rowCdf_.sample(0, v, dv);
  const std::size_t column = columnCdf_.sample(row, u, du);
  const float mapV = std::min((float(row) + dv) / float(height_), 0x1.fffffep-1f);
  const float mapU = std::min((float(column) + du) / float(width_), 0x1.fffffep-1f);
  const Texel& texel = texels_[row * std::size_t(width_) + column];
  const float sinTheta = std::sin(kPi * mapV);
  if (!(sinTheta > 0.0f) || !(texel.density > 0.0f)) return false;
  out.wi = directionOf(mapU, mapV);
  out.distance = std::numeric_limits<float>::infinity();
  out.pdf = texel.density / (2.0f * kPi * kPi * sinTheta);
  out.radianceOverPdf = texel.radiance / out.pdf;
  return true;
}

float EnvironmentLight::pdf(const glm::vec3& dir) const {
  if (!sampled_) return 0.0f;
  if (kind_ == scene::Environment::Kind::Color) return 1.0f / (4.0f * kPi);
  const float sinTheta = std::sqrt(dir.x * dir.x + dir.y * dir.y);
  if (!(sinTheta > 0.0f)) return 0.0f;
  const glm::vec2 uv = uvOf(dir);
  return texels_[texelIndex(uv.x, uv.y)].density / (2.0f * kPi * kPi * sinTheta);
}

}  // namespace flypath::render
