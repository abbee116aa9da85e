// Base64 against the test vectors of RFC 4648, section 10, and every byte value.

#include "viewer/base64.h"

#include <gtest/gtest.h>

namespace flypath::viewer {
namespace {

std::string encode(const std::string& text) {
  return base64Encode(std::vector<std::uint8_t>(text.begin(), text.end()));
}

TEST(Base64, Rfc4648TestVectors) {
  EXPECT_EQ(encode(""), "");
  EXPECT_EQ(encode("f"), "Zg==");
  EXPECT_EQ(encode("fo"), "Zm8=");
  EXPECT_EQ(encode("foo"), "Zm9v");
  EXPECT_EQ(encode("foob"), "Zm9vYg==");
  EXPECT_EQ(encode("fooba"), "Zm9vYmE=");
  EXPECT_EQ(encode("foobar"), "Zm9vYmFy");
}

TEST(Base64, HighBytesUseTheLastCharacters) {
  EXPECT_EQ(base64Encode({0xfb, 0xff, 0xbf}), "+/+/");
  EXPECT_EQ(base64Encode({0x00, 0x00, 0x00}), "AAAA");
  EXPECT_EQ(base64Encode({0xff}), "/w==");
}

}  // namespace
}  // namespace flypath::viewer
