#pragma once

// Counter-based random numbers: every number a sample uses is a hash of (seed, frame, pixel,
// sample index, dimension), with no state carried between samples. A frame is therefore the
// same whichever thread renders which tile, in whatever order, in whichever process.
//
// The hash is the SplitMix64 finalizer (Steele, Lea and Flood, "Fast splittable pseudorandom
// number generators", OOPSLA 2014), applied to the key and to the key combined with the
// dimension.

#include <cstdint>

namespace flypath::render {

// The SplitMix64 bit mixer: a bijection on 64-bit integers with full avalanche.
inline std::uint64_t mix64(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

// What a dimension is used for. With the bounce and an index (a light) it names one random
// number of a path, so the same decision draws the same number whatever else the path did.
enum class Dimension : std::uint32_t {
  PixelJitter = 0,       // 2D: position inside the pixel
  LobeChoice,            // 1D: which BSDF lobe to sample
  BsdfDirection,         // 2D: the sampled direction
  Roulette,              // 1D: Russian roulette
  LightPosition,         // 2D: a point on a light (sun disc, emitter), index = light
  EmitterChoice,         // 1D: which emitting primitive
  EnvironmentDirection,  // 2D: a direction toward the environment
  LensPosition,          // 2D: the point on the thin lens a camera ray leaves from
  ShutterTime,           // 1D: the instant of the shutter a camera ray leaves at
};

// The random numbers of one sample of one pixel.
class SampleStream {
 public:
  SampleStream() = default;
  // `frame` is the frame number for animated noise and 0 for a fixed pattern; `pixel` is
  // y * width + x.
  SampleStream(std::uint64_t seed, std::uint32_t frame, std::uint32_t pixel, std::uint32_t sample)
      : SampleStream(frameKey(seed, frame), pixel, sample) {}

  // The same from frameKey(seed, frame), computed once per frame.
  SampleStream(std::uint64_t frameKey, std::uint32_t pixel, std::uint32_t sample)
      // (pixel, sample) fill the 64 bits without overlap and mix64 is a bijection, so no two
      // samples of a frame share a key.
      : key_(mix64(frameKey ^ (std::uint64_t(pixel) << 32 | sample))) {}

  static std::uint64_t frameKey(std::uint64_t seed, std::uint32_t frame) {
    return mix64(mix64(seed ^ 0x6a09e667f3bcc909ull) + frame);
  }

  // A uniform number in [0, 1).
  float get1D(Dimension dimension, std::uint32_t bounce, std::uint32_t index = 0) const {
    return toUnit(hash(dimension, bounce, index) >> 40);
  }
  // Two independent uniform numbers in [0, 1), from the two halves of one hash.
  void get2D(Dimension dimension, std::uint32_t bounce, std::uint32_t index, float& u,
             float& v) const {
    const std::uint64_t h = hash(dimension, bounce, index);
    u = toUnit(h >> 40);
    v = toUnit((h >> 8) & 0xffffffu);
  }

  std::uint64_t key() const { return key_; }

 private:
  std::uint64_t hash(Dimension dimension, std::uint32_t bounce, std::uint32_t index) const {
    const std::uint64_t d =
        (std::uint64_t(bounce) << 40) ^ (std::uint64_t(index) << 8) ^ std::uint64_t(dimension);
    return mix64(key_ + (d + 1) * 0x9e3779b97f4a7c15ull);
  }
  // 24 random bits to a float in [0, 1): exactly representable, never 1.
  static float toUnit(std::uint64_t bits24) { return float(bits24) * (1.0f / 16777216.0f); }

  std::uint64_t key_ = 0;
};

}  // namespace flypath::render
