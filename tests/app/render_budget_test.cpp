// Absurd requests are refused in the first second, with the estimate that makes them absurd.

#include "app/render_budget.h"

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

}  // namespace
