// Absurd requests are refused in the first second, with the estimate that makes them absurd.

#include "app/render_budget.h"

#include <regex>

#include <gtest/gtest.h>

#include "cli_test_support.h"
#include "core/error.h"
#include "tiny_render_scene.h"

namespace {

using namespace flypath::testing;
using flypath::Error;
using flypath::IoError;
using flypath::SourceLoc;
using flypath::app::checkRenderBudget;
using flypath::app::frameBufferBytes;

std::string messageOf(const Error& error) {
  return error.diagnostics().front().toString();
}

TEST(RenderBudget, TheSamplesOfAFrameAreCappedAt2To38WithTheTimeTheyWouldTake) {
  // 8K at 8192 spp is exactly the limit; one more sample per pixel is over it.
  EXPECT_NO_THROW(checkRenderBudget(7680, 4320, 8192, SourceLoc{"--spp", 0, 0}, std::nullopt));
  EXPECT_NO_THROW(checkRenderBudget(16384, 16384, 1024, SourceLoc{"--spp", 0, 0}, std::nullopt));
  try {
    checkRenderBudget(16384, 16384, 65536, SourceLoc{"--spp", 0, 0}, std::nullopt);
    FAIL() << "16384^2 at 65536 spp was accepted";
  } catch (const IoError&) {
    FAIL() << "an absurd request is bad input, not an environment failure";
  } catch (const Error& error) {
    // 2^44 samples at 4e6 a second: 4.4e6 s = 51 days.
    EXPECT_EQ(messageOf(error),
              "--spp: error: 16384x16384 pixels at 65536 spp is 1.8e+13 samples per frame, about "
              "51 days per frame at 4 million samples a second; at most 2.7e+11 (2^38) samples "
              "per frame: lower the spp or the size");
  }
}

TEST(RenderBudget, FrameBuffersMustFitInTheFreeMemory) {
  // Film, the writer's copy and the encoder's buffer: 48 bytes a pixel.
  EXPECT_EQ(frameBufferBytes(1920, 1080), 1920ull * 1080ull * 48ull);
  EXPECT_EQ(frameBufferBytes(10, 10, 12), 100ull * 60ull);
  const std::uint64_t need = frameBufferBytes(16384, 16384);  // 12.9 GB
  EXPECT_NO_THROW(checkRenderBudget(16384, 16384, 1, SourceLoc{"--size", 0, 0}, need));
  try {
    checkRenderBudget(16384, 16384, 1, SourceLoc{"--size", 0, 0}, need - 1);
    FAIL() << "a frame larger than the free memory was accepted";
  } catch (const IoError& error) {
    EXPECT_EQ(messageOf(error),
              "--size: error: the buffers of a 16384x16384 frame take 12.9 GB and this machine "
              "has 12.9 GB of memory free; lower the size or free memory");
  }
}

class RenderBudgetCli : public TinyRenderCli {};

// The real binary refuses before it builds the scene or creates the output folder.
TEST_F(RenderBudgetCli, AbsurdRequestsAreRefusedBeforeAnyWork) {
  const fs::path folder = work_ / "frames";
  const RunResult flags =
      run({"render", (root_ / "scene.yaml").string(), (root_ / "path.yaml").string(), "-o",
           (folder / "f_###.exr").string(), "--size", "16384x16384", "--spp", "65536"});
  EXPECT_EQ(flags.status, 2) << describe(flags);
  EXPECT_EQ(flags.err,
            "--spp: error: 16384x16384 pixels at 65536 spp is 1.8e+13 samples per frame, about "
            "51 days per frame at 4 million samples a second; at most 2.7e+11 (2^38) samples "
            "per frame: lower the spp or the size\n");
  EXPECT_FALSE(fs::exists(folder));

  // From the scene file, the error names it.
  writeFile(root_ / "huge.yaml",
            "render: {width: 16384, height: 16384, spp: 65536}\nobjects: []\n");
  const RunResult scene =
      run({"render", (root_ / "huge.yaml").string(), (root_ / "path.yaml").string(), "-o",
           (folder / "f_###.png").string()});
  EXPECT_EQ(scene.status, 2) << describe(scene);
  EXPECT_EQ(scene.err.rfind((root_ / "huge.yaml").string() + ": error: 16384x16384 pixels", 0), 0u)
      << scene.err;
  EXPECT_EQ(scene.err.find("building the scene"), std::string::npos) << scene.err;
  EXPECT_FALSE(fs::exists(folder));
}

// A long frame shows its progress while it renders (here every 50 ms of a frame that takes
// far longer: 240x135 at 32 spp); --progress-every 0 and -q show none.
TEST_F(RenderBudgetCli, LongFramesShowTheirProgressWhileTheyRender) {
  const std::vector<std::string> slow = {"--frames", "0", "--size", "240x135", "--spp", "32"};
  auto args = [&](const fs::path& folder, std::vector<std::string> extra) {
    std::vector<std::string> all = {"render", sceneFile().string(), pathFile().string(), "-o",
                                    (folder / "f_###.exr").string()};
    all.insert(all.end(), slow.begin(), slow.end());
    all.insert(all.end(), extra.begin(), extra.end());
    return all;
  };
  const RunResult shown = run(args(work_ / "a", {"--progress-every", "0.05"}));
  ASSERT_EQ(shown.status, 0) << describe(shown);
  const std::regex line(R"(frame 0: \d+% of its tiles, elapsed [^,]+, ETA [^\n]+\n)");
  EXPECT_TRUE(std::regex_search(shown.err, line)) << shown.err;
  const RunResult off = run(args(work_ / "b", {"--progress-every", "0"}));
  ASSERT_EQ(off.status, 0) << describe(off);
  EXPECT_EQ(off.err.find("of its tiles"), std::string::npos) << off.err;
  const RunResult quiet = run(args(work_ / "c", {"--progress-every", "0.05", "-q"}));
  ASSERT_EQ(quiet.status, 0) << describe(quiet);
  EXPECT_EQ(quiet.err, "");
  // Progress changes no pixel.
  EXPECT_EQ(readFile(work_ / "a" / "f_000.exr"), readFile(work_ / "b" / "f_000.exr"));
}

}  // namespace
