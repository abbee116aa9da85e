#include "image/half_pixels.h"

#include <cstring>

#if defined(__x86_64__) || defined(__i386__)
#include <cpuid.h>
#include <immintrin.h>
#define FLYPATH_HAVE_F16C_PATH 1
#else
#define FLYPATH_HAVE_F16C_PATH 0
#endif

namespace flypath::image {

namespace {

// Imath 3.1's imath_float_to_half() without F16C (its bit-shifting branch), written out here so
// that the bits do not depend on whether flypath is built with -march=native, which switches
// Imath's header to F16C and so changes the NaNs.
std::uint16_t floatToHalfBits(float value) {
  std::uint32_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  std::uint32_t magnitude = bits & 0x7fffffffu;
  const auto sign = static_cast<std::uint16_t>((bits >> 16) & 0x8000u);
  if (magnitude >= 0x38800000u) {  // a normal half, an infinity or a NaN
    if (magnitude >= 0x7f800000u) {
      if (magnitude == 0x7f800000u) return sign | 0x7c00u;  // infinity
      // NaN: the payload's top bits, and at least one bit so that it stays a NaN.
      const std::uint32_t payload = (magnitude & 0x7fffffu) >> 13;
      return static_cast<std::uint16_t>(sign | 0x7c00u | payload | (payload == 0 ? 1u : 0u));
    }
    if (magnitude > 0x477fefffu) return sign | 0x7c00u;  // rounds beyond 65504: infinity
    magnitude -= 0x38000000u;                            // rebias the exponent, 127 -> 15
    // Round to nearest, ties to even, at the 13 bits dropped.
    magnitude = (magnitude + 0x00000fffu + ((magnitude >> 13) & 1u)) >> 13;
    return static_cast<std::uint16_t>(sign | magnitude);
  }
  if (magnitude < 0x33000001u) return sign;  // at most half the smallest denormal: zero
  // A denormal half: the significand shifted right, rounded to nearest even.
  const std::uint32_t exponent = magnitude >> 23;
  const std::uint32_t shift = 0x7eu - exponent;
  const std::uint32_t significand = 0x800000u | (magnitude & 0x7fffffu);
  const std::uint32_t rest = significand << (32 - shift);
  auto result = static_cast<std::uint16_t>(sign | (significand >> shift));
  if (rest > 0x80000000u || (rest == 0x80000000u && (result & 1u) != 0)) ++result;
  return result;
}

#if FLYPATH_HAVE_F16C_PATH
#if defined(__clang__)
// Clang 14 (the fuzzing and sanitizer builds) knows no "f16c" for __builtin_cpu_supports:
// CPUID leaf 1 (ECX bit 27 OSXSAVE, 28 AVX, 29 F16C) and XCR0 (the OS saves the SSE and AVX
// registers, bits 1 and 2), the test the builtin makes.
bool cpuHasF16cNow() {
  unsigned a = 0, b = 0, c = 0, d = 0;
  if (__get_cpuid(1, &a, &b, &c, &d) == 0) return false;
  const unsigned needed = (1u << 27) | (1u << 28) | (1u << 29);
  if ((c & needed) != needed) return false;
  unsigned lo = 0, hi = 0;
  __asm__("xgetbv" : "=a"(lo), "=d"(hi) : "c"(0));
  return (lo & 6u) == 6u;
}
bool cpuHasF16c() {
  static const bool has = cpuHasF16cNow();
  return has;
}
#else
bool cpuHasF16c() {
  static const bool has = __builtin_cpu_supports("avx") && __builtin_cpu_supports("f16c");
  return has;
}
#endif

// Compiled for AVX and F16C, called only where the CPU has both.
__attribute__((target("avx,f16c"))) void floatsToHalvesF16c(const float* from, std::uint16_t* to,
                                                            std::size_t count) {
  std::size_t i = 0;
  for (; i + 8 <= count; i += 8) {
    const __m256 values = _mm256_loadu_ps(from + i);
    // A NaN is unordered with itself; a block with one takes Imath's bits (see the header).
    if (_mm256_movemask_ps(_mm256_cmp_ps(values, values, _CMP_UNORD_Q)) != 0) {
      floatsToHalvesPortable(from + i, to + i, 8);
      continue;
    }
    const __m128i halves = _mm256_cvtps_ph(values, _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(to + i), halves);
  }
  floatsToHalvesPortable(from + i, to + i, count - i);
}
#endif

}  // namespace

void floatsToHalvesPortable(const float* from, std::uint16_t* to, std::size_t count) {
  for (std::size_t i = 0; i < count; ++i) to[i] = floatToHalfBits(from[i]);
}

bool halfConversionUsesF16c() {
#if FLYPATH_HAVE_F16C_PATH
  return cpuHasF16c();
#else
  return false;
#endif
}

void floatsToHalves(const float* from, std::uint16_t* to, std::size_t count) {
#if FLYPATH_HAVE_F16C_PATH
  if (cpuHasF16c()) {
    floatsToHalvesF16c(from, to, count);
    return;
  }
#endif
  floatsToHalvesPortable(from, to, count);
}

}  // namespace flypath::image
