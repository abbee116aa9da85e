#include "image/procedural_images.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>

#include <glm/geometric.hpp>

namespace flypath::image {

namespace {

constexpr double kPi = std::numbers::pi;

double radians(double degrees) {
  return degrees * kPi / 180.0;
}

// The SplitMix64 finalizer: an integer hash with full avalanche.
std::uint64_t mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

// A number in [0, 1) at lattice point (i, j) of a lattice `period` points wide (wrapped).
double lattice(int i, int j, int period, unsigned seed) {
  const auto wrap = [&](int k) { return std::uint64_t(((k % period) + period) % period); };
  const std::uint64_t h = mix((wrap(i) << 32 | wrap(j)) ^ (std::uint64_t(seed) << 48) ^
                              std::uint64_t(period) * 0x9e3779b97f4a7c15ull);
  return double(h >> 11) * (1.0 / 9007199254740992.0);
}

// Periodic value noise at (x, y) in lattice units, smoothstep-interpolated, in [0, 1).
double valueNoise(double x, double y, int period, unsigned seed) {
  const double fx = std::floor(x), fy = std::floor(y);
  const int i = int(fx), j = int(fy);
  const double sx = x - fx, sy = y - fy;
  const double u = sx * sx * (3.0 - 2.0 * sx), v = sy * sy * (3.0 - 2.0 * sy);
  const double a = lattice(i, j, period, seed), b = lattice(i + 1, j, period, seed);
  const double c = lattice(i, j + 1, period, seed), d = lattice(i + 1, j + 1, period, seed);
  return (a + (b - a) * u) * (1.0 - v) + (c + (d - c) * u) * v;
}

void setPixel(FloatImage& image, int x, int y, const glm::dvec3& rgb) {
  float* p = image.pixel(x, y);
  p[0] = float(rgb.x);
  p[1] = float(rgb.y);
  p[2] = float(rgb.z);
  p[3] = 1.0f;
}

}  // namespace

glm::dvec3 sunDirection(const SkySettings& sky) {
  const double h = radians(sky.sunElevationDegrees), a = radians(sky.sunAzimuthDegrees);
  return glm::dvec3(std::cos(h) * std::cos(a), std::cos(h) * std::sin(a), std::sin(h));
}

FloatImage proceduralSky(const SkySettings& sky) {
  const int width = std::max(sky.width, 2);
  const int height = std::max(width / 2, 1);
  FloatImage image(width, height);
  const glm::dvec3 sun = sunDirection(sky);
  for (int y = 0; y < height; ++y) {
    const double theta = kPi * (y + 0.5) / height;  // from the zenith
    const double sinH = std::cos(theta);            // sine of the elevation
    for (int x = 0; x < width; ++x) {
      const double phi = 2.0 * kPi * (0.5 - (x + 0.5) / width);
      const glm::dvec3 d(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), sinH);
      const double cosSun = std::clamp(glm::dot(d, sun), -1.0, 1.0);
      // cos^n of half the angle to the sun: ((1 + cos g) / 2)^(n / 2).
      const double half = 0.5 * (1.0 + cosSun);
      const double aureole = 0.7 * std::pow(half, 32.0) + 0.3 * std::pow(half, 4.0);
      glm::dvec3 radiance;
      if (sinH >= 0.0) {
        const double w = std::pow(1.0 - sinH, 4.0);
        radiance = sky.zenith + (sky.horizon - sky.zenith) * w;
        radiance += sky.glow * aureole * glm::dvec3(1.0, 0.9, 0.75);
      } else {
        // Below the horizon: the ground, brighter in the haze just under the horizon.
        const double haze = std::exp(sinH * 12.0);
        radiance = sky.ground + (sky.horizon - sky.ground) * (0.6 * haze);
      }
      setPixel(image, x, y, radiance);
    }
  }
  return image;
}

FloatImage proceduralTexture(const TextureSettings& texture) {
  const int size = std::max(texture.size, 1);
  const int cells = std::max(texture.cells, 1);
  FloatImage image(size, size);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const double u = (x + 0.5) / size, v = (y + 0.5) / size;
      double t = 0.0;  // 0: color a, 1: color b
      switch (texture.pattern) {
        case TexturePattern::Checker:
          t = ((int(u * cells) + int(v * cells)) % 2) == 0 ? 0.0 : 1.0;
          break;
        case TexturePattern::Stripes: {
          // A band edge softened over a tenth of a band, so the stripes do not alias.
          const double s = v * cells - std::floor(v * cells);
          const double edge = std::min(s, 1.0 - s) * 10.0;
          const bool odd = int(std::floor(v * cells)) % 2 == 1;
          const double sharp = odd ? 1.0 : 0.0;
          t = edge >= 1.0 ? sharp : 0.5 + (sharp - 0.5) * edge;
          break;
        }
        case TexturePattern::Grass: {
          // Five octaves of periodic value noise (each twice as fine, half as strong), then
          // a fine speckle of single pixels.
          double sum = 0.0, weight = 0.5, total = 0.0;
          int period = cells;
          for (int octave = 0; octave < 5; ++octave) {
            sum += weight * valueNoise(u * period, v * period, period, texture.seed + octave);
            total += weight;
            weight *= 0.5;
            period *= 2;
          }
          const double n = sum / total;
          const double speckle = lattice(x, y, size, texture.seed + 99);
          t = std::clamp((n - 0.5) * 2.2 + 0.5 + 0.25 * (speckle - 0.5), 0.0, 1.0);
          break;
        }
      }
      setPixel(image, x, y, texture.a + (texture.b - texture.a) * t);
    }
  return image;
}

}  // namespace flypath::image
