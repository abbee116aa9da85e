#include "sequence/frame_list.h"

#include <algorithm>
#include <random>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/error.h"
#include "sequence_test_support.h"

namespace flypath::sequence {
namespace {

using testing::errorText;

constexpr int kFrameCount = 241;  // a 10 s path at 24 fps: frames 0-240
const std::string kSyntax =
    "use N, A-B or A-BxS (step S > 0) separated by commas, e.g. 5,10,20-30 or 1-240x4";

std::vector<int> range(int first, int last, int step = 1) {
  std::vector<int> frames;
  for (int f = first; f <= last; f += step) frames.push_back(f);
  return frames;
}

std::string parseError(const std::string& text, int frameCount = kFrameCount) {
  return errorText([&] { parseFrameList(text, frameCount); });
}

TEST(ParseFrameList, TheIssueExamples) {
  EXPECT_EQ(parseFrameList("1-240", kFrameCount), range(1, 240));
  EXPECT_EQ(parseFrameList("1-240x4", kFrameCount), range(1, 240, 4));
  std::vector<int> expected{5, 10};
  for (int f = 20; f <= 30; ++f) expected.push_back(f);
  EXPECT_EQ(parseFrameList("5,10,20-30", kFrameCount), expected);
}

TEST(ParseFrameList, SingleFramesAndTheEnds) {
  EXPECT_EQ(parseFrameList("0", kFrameCount), (std::vector<int>{0}));
  EXPECT_EQ(parseFrameList("240", kFrameCount), (std::vector<int>{240}));
  EXPECT_EQ(parseFrameList("0-240", kFrameCount), range(0, 240));
  EXPECT_EQ(parseFrameList("7-7", kFrameCount), (std::vector<int>{7}));
  EXPECT_EQ(parseFrameList("007", kFrameCount), (std::vector<int>{7}));
}

// A stepped range starts at A and never passes B; B itself only when it is on the step.
TEST(ParseFrameList, SteppedRanges) {
  EXPECT_EQ(parseFrameList("0-10x5", kFrameCount), (std::vector<int>{0, 5, 10}));
  EXPECT_EQ(parseFrameList("0-11x5", kFrameCount), (std::vector<int>{0, 5, 10}));
  EXPECT_EQ(parseFrameList("3-3x100", kFrameCount), (std::vector<int>{3}));
  EXPECT_EQ(parseFrameList("0-240x1000", kFrameCount), (std::vector<int>{0}));
  EXPECT_EQ(parseFrameList("0-240X120", kFrameCount), (std::vector<int>{0, 120, 240}));
  // A step far beyond int does not overflow the loop.
  EXPECT_EQ(parseFrameList("1-240x99999999999999999999", kFrameCount), (std::vector<int>{1}));
}

TEST(ParseFrameList, SortsAndRemovesDuplicates) {
  EXPECT_EQ(parseFrameList("30,10,20,10,0-2,1", kFrameCount),
            (std::vector<int>{0, 1, 2, 10, 20, 30}));
  EXPECT_EQ(parseFrameList("0-20x10,0-20x5", kFrameCount), (std::vector<int>{0, 5, 10, 15, 20}));
}

TEST(ParseFrameList, ToleratesWhitespace) {
  EXPECT_EQ(parseFrameList("  5 , 10,\t20 - 30 x 5 ", kFrameCount),
            (std::vector<int>{5, 10, 20, 25, 30}));
}

// Against a direct reference: random lists of random items, fixed seed.
TEST(ParseFrameList, MatchesAReferenceOnRandomLists) {
  std::mt19937 random(20240607);
  std::uniform_int_distribution<int> frame(0, kFrameCount - 1), kind(0, 2), step(1, 50),
      items(1, 6);
  for (int trial = 0; trial < 1000; ++trial) {
    std::string text;
    std::set<int> expected;
    for (int i = items(random); i > 0; --i) {
      int a = frame(random), b = frame(random);
      if (a > b) std::swap(a, b);
      const int k = kind(random), s = step(random);
      if (!text.empty()) text += ",";
      if (k == 0) {
        text += std::to_string(a);
        expected.insert(a);
      } else if (k == 1) {
        text += std::to_string(a) + "-" + std::to_string(b);
        for (int f = a; f <= b; ++f) expected.insert(f);
      } else {
        text += std::to_string(a) + "-" + std::to_string(b) + "x" + std::to_string(s);
        for (int f = a; f <= b; f += s) expected.insert(f);
      }
    }
    EXPECT_EQ(parseFrameList(text, kFrameCount), std::vector<int>(expected.begin(), expected.end()))
        << "text=" << text;
  }
}

TEST(ParseFrameList, ErrorEmptyList) {
  EXPECT_EQ(parseError(""), "--frames: error: the frame list is empty; " + kSyntax);
  EXPECT_EQ(parseError("  "), "--frames: error: the frame list is empty; " + kSyntax);
}

TEST(ParseFrameList, ErrorEmptyItem) {
  EXPECT_EQ(parseError("1,,2"),
            "--frames: error: the frame list '1,,2' has an empty item; " + kSyntax);
  EXPECT_EQ(parseError("1,2,"),
            "--frames: error: the frame list '1,2,' has an empty item; " + kSyntax);
  EXPECT_EQ(parseError(",1, ,2"),
            "--frames: error: the frame list ',1, ,2' has an empty item; " + kSyntax);
}

TEST(ParseFrameList, ErrorBadItems) {
  for (const std::string item : {"x", "1-", "-5", "1-x", "1-10x", "1-10x-2", "1.5", "1-2-3", "1 2",
                                 "1-10x2x3", "+3", "1..10", "1-10:2", "ten"}) {
    EXPECT_EQ(parseError(item),
              "--frames: error: '" + item + "' is not a frame number or range; " + kSyntax)
        << "item=" << item;
  }
}

TEST(ParseFrameList, ErrorBackwardsRange) {
  EXPECT_EQ(parseError("10-5"),
            "--frames: error: the range '10-5' runs backwards; write the first frame first, as "
            "in 5-10");
  EXPECT_EQ(parseError("30-20x2"),
            "--frames: error: the range '30-20x2' runs backwards; write the first frame first, "
            "as in 20-30");
}

TEST(ParseFrameList, ErrorZeroStep) {
  EXPECT_EQ(parseError("1-10x0"),
            "--frames: error: the step of '1-10x0' is 0; the step must be at least 1");
}

TEST(ParseFrameList, ErrorOutsideThePath) {
  EXPECT_EQ(parseError("241"), "--frames: error: frame 241 is outside the path's frames 0-240");
  EXPECT_EQ(parseError("1-300"),
            "--frames: error: frame 300 in '1-300' is outside the path's frames 0-240");
  EXPECT_EQ(parseError("1-240x4", 240),
            "--frames: error: frame 240 in '1-240x4' is outside the path's frames 0-239");
  EXPECT_EQ(parseError("300-400"),
            "--frames: error: frame 300 in '300-400' is outside the path's frames 0-240");
  EXPECT_EQ(parseError("99999999999999999999"),
            "--frames: error: frame 99999999999999999999 is outside the path's frames 0-240");
  EXPECT_EQ(parseError("0", 0), "--frames: error: the path has no frames");
}

// Every bad item is reported in one run, in order, each on its own line.
TEST(ParseFrameList, ReportsEveryBadItem) {
  EXPECT_EQ(parseError("5, x, 10-1, 400, 20-30"),
            "--frames: error: 'x' is not a frame number or range; " + kSyntax +
                "\n"
                "--frames: error: the range '10-1' runs backwards; write the first frame first, "
                "as in 1-10\n"
                "--frames: error: frame 400 is outside the path's frames 0-240");
}

TEST(ParseFrameList, LocationIsTheCallersOption) {
  EXPECT_EQ(errorText([] {
              parseFrameList("x", 10, SourceLoc{"render --frames", 0, 0});
            }),
            "render --frames: error: 'x' is not a frame number or range; " + kSyntax);
}

TEST(AllFrames, IsZeroToCountMinusOne) {
  EXPECT_EQ(allFrames(4), (std::vector<int>{0, 1, 2, 3}));
  EXPECT_TRUE(allFrames(0).empty());
}

TEST(EvenlySpacedFrames, FirstAndLastAmongThemEvenlyBetween) {
  EXPECT_EQ(evenlySpacedFrames(145, 12),
            (std::vector<int>{0, 13, 26, 39, 52, 65, 79, 92, 105, 118, 131, 144}));
  EXPECT_EQ(evenlySpacedFrames(11, 3), (std::vector<int>{0, 5, 10}));
  EXPECT_EQ(evenlySpacedFrames(10, 2), (std::vector<int>{0, 9}));
  EXPECT_EQ(evenlySpacedFrames(10, 1), (std::vector<int>{4}));
  EXPECT_EQ(evenlySpacedFrames(4, 12), (std::vector<int>{0, 1, 2, 3})) << "all, not repeats";
  // Distinct and ascending, and the gaps differ by at most one, for every count below the
  // frame count.
  for (int frames = 2; frames < 60; ++frames) {
    for (int count = 2; count < frames; ++count) {
      const std::vector<int> picked = evenlySpacedFrames(frames, count);
      ASSERT_EQ(picked.size(), size_t(count));
      EXPECT_EQ(picked.front(), 0);
      EXPECT_EQ(picked.back(), frames - 1);
      int smallest = frames, largest = 0;
      for (size_t k = 1; k < picked.size(); ++k) {
        smallest = std::min(smallest, picked[k] - picked[k - 1]);
        largest = std::max(largest, picked[k] - picked[k - 1]);
      }
      EXPECT_GE(smallest, 1) << frames << " frames, count " << count;
      EXPECT_LE(largest - smallest, 1) << frames << " frames, count " << count;
    }
  }
}

}  // namespace
}  // namespace flypath::sequence
