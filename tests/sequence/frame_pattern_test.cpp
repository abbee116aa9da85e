#include "sequence/frame_pattern.h"

#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "core/error.h"
#include "sequence_test_support.h"

namespace flypath::sequence {
namespace {

using testing::errorText;

std::string patternError(const std::string& pattern) {
  return errorText([&] { FramePattern{pattern}; });
}

TEST(FramePattern, HashRunsPadToTheirLength) {
  EXPECT_EQ(frameFileName("out/frame_####.exr", 7), "out/frame_0007.exr");
  EXPECT_EQ(frameFileName("out/frame_####.exr", 0), "out/frame_0000.exr");
  EXPECT_EQ(frameFileName("f#.png", 7), "f7.png");
  EXPECT_EQ(frameFileName("f######.png", 123), "f000123.png");
  EXPECT_EQ(frameFileName("#.png", 42), "42.png");
}

TEST(FramePattern, PrintfConversions) {
  EXPECT_EQ(frameFileName("out/frame_%04d.exr", 7), "out/frame_0007.exr");
  EXPECT_EQ(frameFileName("out/frame_%d.exr", 7), "out/frame_7.exr");
  EXPECT_EQ(frameFileName("f%06d.png", 123), "f000123.png");
  EXPECT_EQ(frameFileName("f%0d.png", 5), "f5.png");  // printf: the 0 flag without a width
  EXPECT_EQ(frameFileName("f%010d.png", 5), "f0000000005.png");
}

TEST(FramePattern, PercentPercentIsALiteral) {
  EXPECT_EQ(frameFileName("100%%_%04d.png", 3), "100%_0003.png");
  EXPECT_EQ(frameFileName("a%%b_####_%%.png", 3), "a%b_0003_%.png");
}

// Wider numbers grow; negative numbers follow printf (the sign counts toward the width), the
// same for both spellings.
TEST(FramePattern, OversizedAndNegativeNumbersFollowPrintf) {
  EXPECT_EQ(frameFileName("f_####.exr", 12345), "f_12345.exr");
  EXPECT_EQ(frameFileName("f_%04d.exr", 12345), "f_12345.exr");
  EXPECT_EQ(frameFileName("f_####.exr", -7), "f_-007.exr");
  EXPECT_EQ(frameFileName("f_%04d.exr", -7), "f_-007.exr");
  EXPECT_EQ(frameFileName("f_%d.exr", -7), "f_-7.exr");
  EXPECT_EQ(frameFileName("f_##.exr", -1234), "f_-1234.exr");
  EXPECT_EQ(frameFileName("f_%d.exr", -2147483647 - 1), "f_-2147483648.exr");
  EXPECT_EQ(frameFileName("f_%d.exr", 2147483647), "f_2147483647.exr");
}

// Against snprintf itself, for the printf spelling, over a range of widths and numbers.
TEST(FramePattern, MatchesSnprintf) {
  for (int width = 0; width <= 9; ++width) {
    const std::string conversion = width == 0 ? "%d" : "%0" + std::to_string(width) + "d";
    for (int frame : {-100000, -999, -10, -1, 0, 1, 9, 10, 99, 1000, 123456789}) {
      char expected[64];
      std::snprintf(expected, sizeof expected, ("x_" + conversion + ".exr").c_str(), frame);
      EXPECT_EQ(frameFileName("x_" + conversion + ".exr", frame), expected)
          << "conversion=" << conversion << " frame=" << frame;
      if (width > 0) {
        const std::string hashes(static_cast<size_t>(width), '#');
        EXPECT_EQ(frameFileName("x_" + hashes + ".exr", frame), expected)
            << "width=" << width << " frame=" << frame;
      }
    }
  }
}

TEST(FramePattern, KeepsThePattern) {
  EXPECT_EQ(FramePattern("a_##.png").pattern(), "a_##.png");
}

TEST(FramePattern, ErrorNoPlaceholder) {
  EXPECT_EQ(patternError("out/frame.exr"),
            "--output: error: the output pattern 'out/frame.exr' has no frame number placeholder; "
            "use #### or %04d");
  EXPECT_EQ(patternError("100%%.png"),
            "--output: error: the output pattern '100%%.png' has no frame number placeholder; "
            "use #### or %04d");
}

TEST(FramePattern, OptionalPlaceholderNamesOneFile) {
  using enum FramePattern::Placeholder;
  const FramePattern still("out/still.png", SourceLoc{"--output", 0, 0}, Optional);
  EXPECT_FALSE(still.hasPlaceholder());
  EXPECT_EQ(still.fileName(40), "out/still.png");
  EXPECT_EQ(still.fileName(0), "out/still.png");
  EXPECT_EQ(FramePattern("100%%.png", SourceLoc{}, Optional).fileName(3), "100%.png");
  // requirePlaceholder() gives the Required error, at its own location.
  EXPECT_EQ(errorText([&] {
              still.requirePlaceholder(SourceLoc{"-o", 0, 0});
            }),
            "-o: error: the output pattern 'out/still.png' has no frame number placeholder; use "
            "#### or %04d");
  // With one, nothing changes.
  const FramePattern numbered("f_####.png", SourceLoc{}, Optional);
  EXPECT_TRUE(numbered.hasPlaceholder());
  EXPECT_NO_THROW(numbered.requirePlaceholder());
  EXPECT_EQ(numbered.fileName(40), "f_0040.png");
  // The other errors stay errors.
  EXPECT_EQ(errorText([] {
              FramePattern("a_#_#.png", SourceLoc{"--output", 0, 0}, Optional);
            }),
            "--output: error: the output pattern 'a_#_#.png' has 2 frame number placeholders; "
            "use exactly one (#### or %04d)");
  EXPECT_EQ(errorText([] {
              FramePattern("a_%s.png", SourceLoc{"--output", 0, 0}, Optional);
            }),
            "--output: error: the output pattern 'a_%s.png' has an unsupported conversion '%s'; "
            "use %d or %0Nd for the frame number and %% for a literal %");
}

TEST(FramePattern, ErrorSeveralPlaceholders) {
  EXPECT_EQ(patternError("shot##/frame_####.exr"),
            "--output: error: the output pattern 'shot##/frame_####.exr' has 2 frame number "
            "placeholders; use exactly one (#### or %04d)");
  EXPECT_EQ(patternError("f_%04d_%d_#.exr"),
            "--output: error: the output pattern 'f_%04d_%d_#.exr' has 3 frame number "
            "placeholders; use exactly one (#### or %04d)");
}

TEST(FramePattern, ErrorUnsupportedConversions) {
  const std::string allowed = "; use %d or %0Nd for the frame number and %% for a literal %";
  EXPECT_EQ(patternError("f_%s.exr"),
            "--output: error: the output pattern 'f_%s.exr' has an "
            "unsupported conversion '%s'" +
                allowed);
  EXPECT_EQ(patternError("f_%4d.exr"),
            "--output: error: the output pattern 'f_%4d.exr' has an "
            "unsupported conversion '%4d'" +
                allowed);
  EXPECT_EQ(patternError("f_%-4d.exr"),
            "--output: error: the output pattern 'f_%-4d.exr' has "
            "an unsupported conversion '%-4d'" +
                allowed);
  EXPECT_EQ(patternError("f_%04x.exr"),
            "--output: error: the output pattern 'f_%04x.exr' has "
            "an unsupported conversion '%04x'" +
                allowed);
  EXPECT_EQ(patternError("f_%ld.exr"),
            "--output: error: the output pattern 'f_%ld.exr' has an "
            "unsupported conversion '%ld'" +
                allowed);
  EXPECT_EQ(patternError("f_####%"),
            "--output: error: the output pattern 'f_####%' has an "
            "unsupported conversion '%'" +
                allowed);
}

TEST(FramePattern, ErrorPaddingLongerThanAFileName) {
  EXPECT_EQ(patternError("f_%0256d.exr"),
            "--output: error: the frame number padding in the output pattern 'f_%0256d.exr' is "
            "longer than a file name may be (at most 255 characters)");
  EXPECT_EQ(patternError("f_%099999999999999999999d.exr"),
            "--output: error: the frame number padding in the output pattern "
            "'f_%099999999999999999999d.exr' is longer than a file name may be (at most 255 "
            "characters)");
  EXPECT_EQ(patternError("f_" + std::string(256, '#') + ".exr"),
            "--output: error: the frame number padding in the output pattern 'f_" +
                std::string(256, '#') +
                ".exr' is longer than a file name may be (at most 255 characters)");
  EXPECT_NO_THROW(FramePattern("f_%0255d.exr"));
}

TEST(FramePattern, LocationIsTheCallersOption) {
  EXPECT_EQ(errorText([] {
              FramePattern("x.png", SourceLoc{"-o", 0, 0});
            }),
            "-o: error: the output pattern 'x.png' has no frame number placeholder; use #### or "
            "%04d");
}

}  // namespace
}  // namespace flypath::sequence
