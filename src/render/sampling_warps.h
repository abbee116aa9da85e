#pragma once

// Warps from uniform numbers in [0, 1) to directions, and the frame they live in: the
// cosine-weighted hemisphere, a uniform cone, and an orthonormal basis around a vector.
// They run for every sample of every light and bounce, so the sine and cosine of the
// azimuth come from a short polynomial rather than libm (same results on every machine and
// thread, since it is plain float arithmetic).

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace flypath::render {

// sin(2 pi u) and cos(2 pi u) for u in [0, 1), to within 4e-7: the turn is reduced to the
// nearest quarter (an exact multiply by 4), leaving |r| <= pi / 4 for Taylor polynomials of
// degree 9 (sine) and 10 (cosine), whose remainders are below 3.3e-7 and 2.5e-8 there.
inline void sinCos2Pi(float u, float& s, float& c) {
  const float x = 4.0f * u;
  const int quadrant = int(x + 0.5f);
  const float r = (x - float(quadrant)) * 1.57079632679f;
  const float r2 = r * r;
  const float sr =
      r * (1.0f + r2 * (-1.0f / 6.0f +
                        r2 * (1.0f / 120.0f + r2 * (-1.0f / 5040.0f + r2 * (1.0f / 362880.0f)))));
  const float cr =
      1.0f + r2 * (-0.5f + r2 * (1.0f / 24.0f + r2 * (-1.0f / 720.0f + r2 * (1.0f / 40320.0f))));
  // Rotate by the quadrant without branches (the quadrant is random, so a branch would be
  // mispredicted half the time): odd quadrants swap sine and cosine, and the sign bits of
  // sin and cos flip in quadrants 2-3 and 1-2.
  const std::uint32_t swap = 0u - std::uint32_t(quadrant & 1);
  const std::uint32_t srBits = std::bit_cast<std::uint32_t>(sr);
  const std::uint32_t crBits = std::bit_cast<std::uint32_t>(cr);
  const std::uint32_t sinBits = (crBits & swap) | (srBits & ~swap);
  const std::uint32_t cosBits = (srBits & swap) | (crBits & ~swap);
  s = std::bit_cast<float>(sinBits ^ (std::uint32_t(quadrant & 2) << 30));
  c = std::bit_cast<float>(cosBits ^ (std::uint32_t((quadrant + 1) & 2) << 30));
}

// An orthonormal basis (t, b) completing the unit vector n (Duff et al., "Building an
// Orthonormal Basis, Revisited", JCGT 2017): branch-free and continuous except where n.z
// changes sign.
inline void orthonormalBasis(const glm::vec3& n, glm::vec3& t, glm::vec3& b) {
  const float sign = std::copysign(1.0f, n.z);
  const float a = -1.0f / (sign + n.z);
  const float c = n.x * n.y * a;
  t = glm::vec3(1.0f + sign * n.x * n.x * a, sign * c, -sign * n.x);
  b = glm::vec3(c, sign + n.y * n.y * a, -n.y);
}

// A uniform point on the unit disc (polar: radius sqrt(u1), angle 2 pi u2; PBRT 4th ed.
// A.5.1), as (x, y).
inline glm::vec2 sampleUniformDisk(float u1, float u2) {
  const float r = std::sqrt(u1);
  float s, c;
  sinCos2Pi(u2, s, c);
  return glm::vec2(r * c, r * s);
}

// A cosine-weighted direction about +z (Malley's method: a uniform point on the disc, lifted
// to the hemisphere); pdf cos(theta) / pi.
inline glm::vec3 sampleCosineHemisphere(float u1, float u2) {
  const float r = std::sqrt(u1);
  float s, c;
  sinCos2Pi(u2, s, c);
  return glm::vec3(r * c, r * s, std::sqrt(std::max(0.0f, 1.0f - u1)));
}

// A direction within the cone of half-angle theta_max about the unit `axis` of the
// orthonormal frame (t, b, axis), uniform in solid angle (pdf 1 / (2 pi (1 - cos theta_max))).
// oneMinusCosMax = 1 - cos(theta_max) is passed rather than the cosine for precision with the
// tiny cones of sun discs.
inline glm::vec3 sampleCone(const glm::vec3& axis, const glm::vec3& t, const glm::vec3& b,
                            float oneMinusCosMax, float u, float v) {
  const float oneMinusCos = u * oneMinusCosMax;
  const float sinTheta = std::sqrt(std::max(0.0f, oneMinusCos * (2.0f - oneMinusCos)));
  float s, c;
  sinCos2Pi(v, s, c);
  // Unit up to rounding: the frame is orthonormal and sin^2 + cos^2 = 1.
  return (sinTheta * c) * t + (sinTheta * s) * b + (1.0f - oneMinusCos) * axis;
}

}  // namespace flypath::render
