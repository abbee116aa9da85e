// README's "Your first flythrough", run as a new user runs it: the two files it shows are the
// bundled ones, and its plot, preview and render commands work on them (smaller and with fewer
// frames here), writing into folders that do not exist yet.

#include <array>
#include <cmath>
#include <numbers>
#include <regex>

#include <gtest/gtest.h>

#include "cli_test_support.h"

namespace {

using namespace flypath::testing;

std::string source(const std::string& relative) {
  return std::string(FLYPATH_SOURCE_DIR) + "/" + relative;
}

// The ```yaml blocks of README's quick start section, in order.
std::vector<std::string> quickStartYaml() {
  const std::string readme = readFile(source("README.md"));
  const size_t start = readme.find("## Your first flythrough");
  const size_t end = readme.find("\n## ", start + 1);
  if (start == std::string::npos) return {};
  const std::string section = readme.substr(start, end - start);
  std::vector<std::string> blocks;
  const std::regex block("```yaml\n([\\s\\S]*?)```");
  for (auto it = std::sregex_iterator(section.begin(), section.end(), block);
       it != std::sregex_iterator(); ++it)
    blocks.push_back((*it)[1]);
  return blocks;
}

class QuickStart : public FlypathCli {};

TEST_F(QuickStart, TheReadmeShowsTheBundledFiles) {
  const std::vector<std::string> blocks = quickStartYaml();
  ASSERT_EQ(blocks.size(), 2u);
  EXPECT_EQ(blocks[0], readFile(source("scenes/turntable.yaml")));
  EXPECT_EQ(blocks[1], readFile(source("paths/turntable.yaml")));
}

TEST_F(QuickStart, PlotPreviewAndRenderWorkOnThem) {
  const std::string scene = source("scenes/turntable.yaml");
  const std::string path = source("paths/turntable.yaml");
  const fs::path out = work_ / "out" / "turntable";
  const RunResult plot =
      run({"plot", path, "--scene", scene, "-o", (out / "plot.png").string(), "--size", "960x720"});
  ASSERT_EQ(plot.status, 0) << describe(plot);
  EXPECT_NE(plot.err.find("created the folder " + out.string()), std::string::npos) << plot.err;
  const RunResult preview = run({"preview", scene, path, "-o", (out / "sheet.png").string(),
                                 "--count", "2", "--size", "64x36", "--spp", "1"});
  ASSERT_EQ(preview.status, 0) << describe(preview);
  const RunResult render =
      run({"render", scene, path, "-o", (out / "frames" / "f_####.png").string(), "--frames",
           "0,48", "--size", "64x36", "--spp", "1"});
  ASSERT_EQ(render.status, 0) << describe(render);
  EXPECT_NE(render.err.find("exposure: auto, "), std::string::npos) << render.err;
  for (const char* file : {"plot.png", "sheet.png", "frames/f_0000.png", "frames/f_0048.png"})
    EXPECT_TRUE(fs::is_regular_file(out / file)) << file;
}

// What the README says of the orbit: frames 0 to 95, on the circle of radius 7 at height 3.5
// starting on +x, and the view after frame 95 is frame 0 again (one step further round).
TEST_F(QuickStart, TheOrbitHasEachViewOnceAndLoops) {
  const RunResult r = run({"sample", source("paths/turntable.yaml")});
  ASSERT_EQ(r.status, 0) << describe(r);
  const std::vector<std::string> rows = lines(r.out);
  ASSERT_EQ(rows.size(), 97u);  // the header and frames 0 ... 95
  EXPECT_EQ(split(rows[96], ',')[0], "95");
  const auto position = [&](size_t row) {
    const std::vector<std::string> cells = split(rows[row], ',');
    return std::array<double, 3>{parseNumber(cells[4]), parseNumber(cells[5]),
                                 parseNumber(cells[6])};
  };
  const auto first = position(1);
  EXPECT_NEAR(first[0], 7.0, 1e-9);
  EXPECT_NEAR(first[1], 0.0, 1e-9);
  for (size_t row = 1; row < rows.size(); ++row) {
    const auto p = position(row);
    EXPECT_NEAR(std::hypot(p[0], p[1]), 7.0, 1e-9) << rows[row];
    EXPECT_NEAR(p[2], 3.5, 1e-9) << rows[row];
    // Frame k is k/96 of the way round: frame 95 is one step short of frame 0.
    const double angle = 2.0 * std::numbers::pi * double(row - 1) / 96.0;
    EXPECT_NEAR(p[0], 7.0 * std::cos(angle), 1e-9) << rows[row];
    EXPECT_NEAR(p[1], 7.0 * std::sin(angle), 1e-9) << rows[row];
  }
}

}  // namespace
