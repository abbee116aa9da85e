// image/half_pixels.h against Imath's and OpenImageIO's own float to half conversion (what
// EXR frames were converted with before), on every sign, exponent and significand prefix with
// the low bits that decide the rounding, and on NaNs, infinities, denormals and odd lengths.

#include "image/half_pixels.h"

#include <Imath/half.h>
#include <bit>
#include <cstdint>
#include <random>
#include <vector>

#include <OpenImageIO/fmath.h>
#include <gtest/gtest.h>

namespace flypath::image {
namespace {

float fromBits(std::uint32_t bits) {
  return std::bit_cast<float>(bits);
}

// Every sign and exponent, every 10-bit significand prefix (the half's significand), and the
// 13 dropped bits at the values where rounding changes: 0, 1, just below, at and above the
// tie, the largest, and two random ones. 4.7 million floats.
std::vector<float> roundingSweep() {
  std::mt19937 random(15);
  std::vector<float> values;
  const std::uint32_t lowBits[] = {0x0000, 0x0001, 0x0fff, 0x1000, 0x1001, 0x1fff};
  for (std::uint32_t sign = 0; sign < 2; ++sign)
    for (std::uint32_t exponent = 0; exponent < 256; ++exponent)
      for (std::uint32_t prefix = 0; prefix < 1024; ++prefix) {
        const std::uint32_t high = (sign << 31) | (exponent << 23) | (prefix << 13);
        for (std::uint32_t low : lowBits) values.push_back(fromBits(high | low));
        for (int k = 0; k < 2; ++k) values.push_back(fromBits(high | (random() & 0x1fffu)));
      }
  return values;
}

std::uint16_t bitsOf(half value) {
  return value.bits();
}

TEST(FloatsToHalves, EqualImathAndOpenImageIoOnEveryExponentAndRoundingCase) {
  const std::vector<float> values = roundingSweep();
  std::vector<std::uint16_t> fast(values.size()), portable(values.size());
  std::vector<half> oiio(values.size());
  floatsToHalves(values.data(), fast.data(), values.size());
  floatsToHalvesPortable(values.data(), portable.data(), values.size());
  OIIO::convert_type<float, half>(values.data(), oiio.data(), values.size());
  size_t nans = 0;
  for (size_t i = 0; i < values.size(); ++i) {
    const std::uint32_t in = std::bit_cast<std::uint32_t>(values[i]);
    ASSERT_EQ(fast[i], portable[i]) << std::hex << "float bits 0x" << in;
    if (values[i] != values[i]) {  // NaN: Imath's header may use F16C, which sets the quiet bit
      ++nans;
      ASSERT_EQ(portable[i] & 0x7c00u, 0x7c00u) << std::hex << "0x" << in;
      ASSERT_NE(portable[i] & 0x03ffu, 0u) << std::hex << "0x" << in;
      continue;
    }
    ASSERT_EQ(portable[i], bitsOf(half(values[i]))) << std::hex << "float bits 0x" << in;
    ASSERT_EQ(portable[i], bitsOf(oiio[i])) << std::hex << "float bits 0x" << in;
  }
  EXPECT_GT(nans, 0u);
  // The sweep passes through F16C on this machine or says it did not.
  if (!halfConversionUsesF16c()) std::printf("note: this CPU has no F16C; the portable path ran\n");
}

TEST(FloatsToHalves, KnownValues) {
  struct Case {
    float value;
    std::uint16_t bits;
  };
  const Case cases[] = {
      {0.0f, 0x0000},
      {-0.0f, 0x8000},
      {1.0f, 0x3c00},
      {-2.0f, 0xc000},
      {65504.0f, 0x7bff},
      {65519.99f, 0x7bff},
      {65520.0f, 0x7c00},
      {1e9f, 0x7c00},
      {-1e9f, 0xfc00},
      {0x1p-14f, 0x0400},
      {0x1p-24f, 0x0001},
      {0x1p-25f, 0x0000},  // tie to even: 0
      {0x1.8p-24f, 0x0002},
      {0x1.8p-25f, 0x0001},
      {1.0f + 0x1p-11f, 0x3c00},  // tie: even
      {1.0f + 0x3p-11f, 0x3c02},  // tie: up to even
      {fromBits(0x7f800000u), 0x7c00},
      {fromBits(0xff800000u), 0xfc00},
      {fromBits(0x7fc00000u), 0x7e00},  // the quiet NaN arithmetic makes
      {fromBits(0x7f800001u), 0x7c01},  // a NaN whose payload is below the half's bits
      {fromBits(0xffc02000u), 0xfe01},
  };
  for (const Case& c : cases) {
    std::uint16_t fast = 0, portable = 0;
    floatsToHalves(&c.value, &fast, 1);
    floatsToHalvesPortable(&c.value, &portable, 1);
    EXPECT_EQ(portable, c.bits) << std::hex << std::bit_cast<std::uint32_t>(c.value);
    EXPECT_EQ(fast, c.bits) << std::hex << std::bit_cast<std::uint32_t>(c.value);
  }
}

TEST(FloatsToHalves, NaNsInBlocksAndTailsAndEveryLengthAndOffset) {
  std::mt19937 random(7);
  std::uniform_real_distribution<float> radiance(0.0f, 4.0f);
  std::vector<float> values(64);
  for (float& v : values) v = radiance(random);
  values[3] = fromBits(0x7f800001u);   // a signalling NaN in the first block of 8
  values[29] = fromBits(0xffc00000u);  // a negative quiet NaN
  values[62] = fromBits(0x7fbfffffu);  // in the tail of some lengths
  for (size_t offset = 0; offset < 8; ++offset)
    for (size_t count = 0; offset + count <= values.size(); ++count) {
      std::vector<std::uint16_t> fast(count + 1, 0xabcd), portable(count + 1, 0xabcd);
      floatsToHalves(values.data() + offset, fast.data(), count);
      floatsToHalvesPortable(values.data() + offset, portable.data(), count);
      ASSERT_EQ(fast, portable) << "offset " << offset << " count " << count;
      ASSERT_EQ(fast[count], 0xabcd)
          << "wrote past the end: offset " << offset << " count " << count;
    }
}

}  // namespace
}  // namespace flypath::image
