// End to end: `render --threads N` bounds every thread of the run, the scene's tessellation
// included (geometry/worker_threads.h), not only the frames': the render says on how many
// threads the patches were tessellated.

#include <string>

#include <gtest/gtest.h>

#include "cli_test_support.h"
#include "tiny_render_scene.h"

namespace {

using namespace flypath::testing;

// A nurbs_model of 6 x 6 bumpy bicubic Bezier patches sharing their edges, at a tolerance
// that gives each patch several hundred triangles: unbounded, they spread over the cores.
std::string quiltScene() {
  std::string patches;
  for (int a = 0; a < 6; ++a)
    for (int b = 0; b < 6; ++b) {
      std::string rows;
      for (int i = 0; i < 4; ++i) {
        std::string row;
        for (int k = 0; k < 4; ++k) {
          const int gi = 3 * a + i, gk = 3 * b + k;
          const double z = ((gi * 7 + gk * 13) % 5) * 0.15;
          row += (k ? ", " : "") + std::string("[") + std::to_string(gi * 0.5) + ", " +
                 std::to_string(gk * 0.5) + ", " + std::to_string(z) + "]";
        }
        rows += (i ? ", " : "") + std::string("[") + row + "]";
      }
      patches += "      - {order: 4, points: [" + rows + "]}\n";
    }
  return R"(render: {width: 32, height: 18, spp: 1, max_bounces: 0}
materials:
  clay: {color: [0.8, 0.5, 0.3]}
lights:
  - {type: sun, direction: [-1, -0.5, -2], intensity: 3}
objects:
  - type: nurbs_model
    name: quilt
    material: clay
    tessellation: {tolerance: 0.005}
    patches:
)" + patches;
}

using RenderThreads = TinyRenderCli;

TEST_F(RenderThreads, ThreadsBoundTheTessellationToo) {
  writeFile(sceneFile(), quiltScene());
  for (const char* threads : {"1", "2"}) {
    fs::create_directories(work_ / threads);
    const RunResult r =
        run({"render", sceneFile().string(), pathFile().string(), "-o",
             (work_ / threads / "f.png").string(), "--frames", "0", "--threads", threads});
    ASSERT_EQ(r.status, 0) << describe(r);
    if (std::string(threads) == "1")
      EXPECT_NE(r.err.find("patches tessellated on 1 thread;"), std::string::npos) << r.err;
    else
      EXPECT_TRUE(r.err.find("patches tessellated on 1 thread;") != std::string::npos ||
                  r.err.find("patches tessellated on 2 threads;") != std::string::npos)
          << r.err;
    EXPECT_NE(r.err.find(std::string(threads) + " threads\n"), std::string::npos) << r.err;
  }
  EXPECT_EQ(readFile(work_ / "1" / "f.png"), readFile(work_ / "2" / "f.png"));
}

}  // namespace
