#pragma once

// Pictures flypath makes itself, so a scene needs nothing downloaded: an equirectangular sky
// to light it (`flypath sky`) and tileable colour textures (`flypath texture`). Plain
// arithmetic on pixel centres with an integer hash for noise, so the same options give the
// same pixels on every machine.

#include <string>

#include <glm/vec3.hpp>

#include "image/float_image.h"

namespace flypath::image {

struct SkySettings {
  int width = 1024;                      // height = width / 2
  double sunElevationDegrees = 30.0;     // above the horizon
  double sunAzimuthDegrees = 135.0;      // from +x toward +y, about z
  glm::dvec3 zenith{0.16, 0.32, 0.80};   // linear radiance straight up
  glm::dvec3 horizon{0.75, 0.82, 0.92};  // linear radiance at the horizon
  glm::dvec3 ground{0.16, 0.15, 0.13};   // below the horizon
  double glow = 6.0;  // radiance of the aureole toward the sun (no disc: pair a sun light)
};

// The unit direction toward the sun of `sky` (z up).
glm::dvec3 sunDirection(const SkySettings& sky);

// A clear sky as an equirectangular map in flypath's (Blender's) convention: z up, column u
// (0 ... 1) at azimuth 2 pi (0.5 - u) from +x, row v at polar angle pi v from the zenith.
// Radiance at elevation h and angle g from the sun: above the horizon
// zenith + (horizon - zenith) (1 - sin h)^4 (a gradient that whitens toward the horizon), plus
// glow (0.7 cos^64(g / 2) + 0.3 cos^8(g / 2)) (1, 0.9, 0.75): an aureole around the sun and a
// faint broad one; below it the ground colour, brighter in the haze just under the horizon.
// RGB, alpha 1; linear radiance for an EXR file.
FloatImage proceduralSky(const SkySettings& sky);

enum class TexturePattern {
  Checker,  // cells x cells squares of color a and b
  Grass,    // tileable fractal value noise between a and b, with fine speckle
  Stripes,  // `cells` bands along the image's height (v), a and b, softened at their edges
};

struct TextureSettings {
  TexturePattern pattern = TexturePattern::Checker;
  int size = 512;               // pixels a side
  int cells = 8;                // checker squares or stripes per side; the noise's coarsest lattice
  glm::dvec3 a{0.8, 0.8, 0.8};  // linear albedos, 0 ... 1
  glm::dvec3 b{0.2, 0.2, 0.2};
  unsigned seed = 1;  // the noise's
};

// The pattern as a linear albedo image (RGB, alpha 1) that tiles: its right edge meets its
// left, its bottom its top (textures wrap periodically).
FloatImage proceduralTexture(const TextureSettings& texture);

}  // namespace flypath::image
