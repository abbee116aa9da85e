// End-to-end tests of the browser view, `flypath plot PATH [--scene SCENE] -o view.html`, run
// as a user runs it and read back independently (tests/app/view_test_support.h): one
// self-contained page with no external URL, the per-frame cameras equal to `flypath sample`'s,
// the scene decimated to the budget within a measured Hausdorff distance of the tessellated
// scene (`flypath tessellate`), the file written whole or not at all, and clear errors.

#include <cmath>
#include <cstdio>
#include <map>
#include <regex>

#include <gtest/gtest.h>

#include "cli_test_support.h"
#include "geometry/mesh_distance.h"
#include "view_test_support.h"

namespace {

using namespace flypath::testing;
using Json = nlohmann::json;

std::string repoFile(const std::string& relative) {
  return std::string(FLYPATH_SOURCE_DIR) + "/" + relative;
}

bool hasText(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

std::vector<std::string> leftoverTemporaryFiles(const fs::path& folder) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder)) {
    const std::string name = entry.path().filename().string();
    if (name[0] == '.' && hasText(name, ".tmp-")) names.push_back(name);
  }
  return names;
}

// The objects of an OBJ file written by `flypath tessellate` (one `o` per scene object).
std::map<std::string, flypath::geometry::TriangleMesh> readObjObjects(const std::string& text) {
  std::map<std::string, flypath::geometry::TriangleMesh> objects;
  std::vector<glm::dvec3> positions;
  flypath::geometry::TriangleMesh* current = nullptr;
  std::map<unsigned, unsigned> local;  // global vertex -> the current object's
  for (const std::string& line : lines(text)) {
    std::istringstream in(line);
    std::string kind;
    in >> kind;
    if (kind == "o") {
      std::string name;
      std::getline(in >> std::ws, name);
      current = &objects[name];
      current->name = name;
      local.clear();
    } else if (kind == "v") {
      glm::dvec3 p;
      in >> p.x >> p.y >> p.z;
      positions.push_back(p);
    } else if (kind == "f" && current) {
      glm::uvec3 t;
      for (int k = 0; k < 3; ++k) {
        std::string corner;
        in >> corner;
        const unsigned global = static_cast<unsigned>(std::stoul(corner)) - 1;
        auto [it, added] = local.emplace(global, static_cast<unsigned>(current->positions.size()));
        if (added) current->positions.push_back(positions.at(global));
        t[k] = it->second;
      }
      current->triangles.push_back(t);
    }
  }
  return objects;
}

class PlotView : public FlypathCli {
 protected:
  RunResult plot(const std::string& path, const fs::path& output,
                 std::vector<std::string> extra = {}) const {
    std::vector<std::string> args = {"plot", path, "-o", output.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    return run(args);
  }
  std::string demoScene() const { return repoFile("scenes/demo.yaml"); }
};

TEST_F(PlotView, WritesOneSelfContainedPage) {
  const RunResult r =
      plot(examplePath("flythrough.yaml"), work_ / "view.html", {"--scene", demoScene()});
  ASSERT_EQ(r.status, 0) << describe(r);
  EXPECT_TRUE(hasText(r.err, "wrote the 3D view of")) << r.err;
  EXPECT_EQ(workFiles(), std::set<std::string>{"view.html"});
  const std::string html = readFile(work_ / "view.html");
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u) << html.substr(0, 100);
  EXPECT_EQ(html.substr(html.size() - 8), "</html>\n");
  // three.js r111 and its orbit controls are inside, and the page's script.
  EXPECT_TRUE(hasText(html, "REVISION=\"111\""));
  EXPECT_TRUE(hasText(html, "OrbitControls"));
  EXPECT_TRUE(hasText(html, "flypath-view ready"));
  const Json data = viewData(html);
  ASSERT_TRUE(data.is_object());
  EXPECT_EQ(data["format"], "flypath-view 1");
  EXPECT_EQ(data["frameCount"], 145);  // 6 s at 24 fps
  EXPECT_EQ(data["scene"]["objects"].size(), 6u);
  EXPECT_EQ(data["scene"]["objects"][0]["name"], "hills");
  // The demo scene is under the default budget of 300,000: nothing is decimated.
  EXPECT_EQ(data["scene"]["trianglesOut"], data["scene"]["trianglesIn"]);
}

TEST_F(PlotView, HasNoExternalUrlAndForbidsLoadingAny) {
  ASSERT_EQ(
      plot(examplePath("flythrough.yaml"), work_ / "view.html", {"--scene", demoScene(), "-q"})
          .status,
      0);
  const std::string html = readFile(work_ / "view.html");
  // No src or href names a URL (there is no src or href at all), nor a CSS url().
  const std::regex attribute(R"re(\b(src|href)\s*=\s*["']?([^"'\s>]*))re", std::regex::icase);
  for (auto it = std::sregex_iterator(html.begin(), html.end(), attribute);
       it != std::sregex_iterator(); ++it) {
    const std::string value = (*it)[2];
    EXPECT_FALSE(hasText(value, "//")) << it->str();
    EXPECT_FALSE(std::regex_search(value, std::regex("^[a-z]+:", std::regex::icase))) << it->str();
  }
  const std::size_t style = html.find("<style>");
  ASSERT_NE(style, std::string::npos);
  const std::string css = html.substr(style, html.find("</style>") - style);
  EXPECT_FALSE(std::regex_search(css, std::regex(R"(url\s*\()", std::regex::icase))) << css;
  EXPECT_FALSE(std::regex_search(css, std::regex(R"(@import)", std::regex::icase))) << css;
  // The content security policy lets the page load nothing from anywhere.
  EXPECT_TRUE(
      hasText(html, "http-equiv=\"Content-Security-Policy\" content=\"default-src 'none';"));
  // "://" appears only in the inlined three.js, in an XML namespace name, a citation inside a
  // shader comment and the authors' credits of OrbitControls.js, none of them loaded.
  const std::set<std::string> known = {
      "http://www.w3.org/1999/xhtml", "https://graphics.stanford.edu/papers/envmap/envmap.pdf",
      "https://github.com/qiao",      "http://mrdoob.com",
      "http://alteredqualia.com/",    "http://github.com/WestLangley",
      "http://erichaines.com",        "http://github.com/sciecode"};
  const std::size_t threeStart = html.find("// three.js r111 (three.min.js");
  const std::size_t threeEnd = html.find("</script>", html.find("// three.js r111 examples/js"));
  ASSERT_NE(threeStart, std::string::npos);
  ASSERT_NE(threeEnd, std::string::npos);
  int found = 0;
  for (std::size_t at = html.find("://"); at != std::string::npos; at = html.find("://", at + 3)) {
    std::size_t begin = at;
    while (begin > 0 && std::isalpha(static_cast<unsigned char>(html[begin - 1]))) --begin;
    std::size_t end = at + 3;
    while (end < html.size() && !std::strchr("\"' )\n\t,", html[end])) ++end;
    const std::string url = html.substr(begin, end - begin);
    EXPECT_TRUE(begin > threeStart && end < threeEnd) << url << " outside three.js";
    EXPECT_TRUE(known.count(url)) << url;
    ++found;
  }
  EXPECT_GT(found, 0);  // the scan did look at three.js
}

TEST_F(PlotView, CamerasAreExactlyTheSampledOnes) {
  for (const std::string name :
       {"flythrough.yaml", "orbit.yaml", "vertical_loop.yaml", "bezier_arc.yaml"}) {
    SCOPED_TRACE(name);
    ASSERT_EQ(plot(examplePath(name), work_ / "view.html", {"-q"}).status, 0);
    ASSERT_EQ(run({"sample", examplePath(name), "--format", "json", "-o",
                   (work_ / "frames.json").string(), "--quiet"})
                  .status,
              0);
    const Json view = viewData(readFile(work_ / "view.html"));
    const Json sample = Json::parse(readFile(work_ / "frames.json"));
    ASSERT_EQ(view["frames"].size(), sample["frames"].size());
    ASSERT_GT(view["frames"].size(), 1u);
    const char* const axes[3] = {"x", "y", "z"};
    for (std::size_t f = 0; f < view["frames"].size(); ++f) {
      const Json& v = view["frames"][f];
      const Json& s = sample["frames"][f];
      ASSERT_EQ(v["frame"], s["frame"]);
      EXPECT_NEAR(double(v["time"]), double(s["time"]), 1e-12) << "frame " << f;
      EXPECT_NEAR(double(v["speed"]), double(s["speed"]), 1e-12) << "frame " << f;
      for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(double(v["position"][k]), double(s[axes[k]]), 1e-12) << "frame " << f;
        EXPECT_NEAR(double(v["gaze"][k]), double(s[std::string("g") + axes[k]]), 1e-12)
            << "frame " << f;
        EXPECT_NEAR(double(v["up"][k]), double(s[std::string("u") + axes[k]]), 1e-12)
            << "frame " << f;
      }
      // The frame's own fov (sample's per-frame `fov` where it prints one, else the path's).
      const double fov = s.contains("fov") ? double(s["fov"]) : double(sample["summary"]["fov"]);
      EXPECT_NEAR(double(v["fov"]), fov, 1e-12) << "frame " << f;
    }
  }
}

TEST_F(PlotView, SceneIsDecimatedToTheBudgetAndStaysCloseToIt) {
  const std::size_t budget = 20000;
  const RunResult r = plot(examplePath("flythrough.yaml"), work_ / "view.html",
                           {"--scene", demoScene(), "--max-triangles", std::to_string(budget)});
  ASSERT_EQ(r.status, 0) << describe(r);
  EXPECT_TRUE(hasText(r.err, "decimating the scene's")) << r.err;
  EXPECT_TRUE(hasText(r.err, "to at most 20,000 (--max-triangles)")) << r.err;
  const std::string html = readFile(work_ / "view.html");
  const Json data = viewData(html);
  const std::vector<flypath::geometry::TriangleMesh> meshes = viewMeshes(html, data);
  std::size_t total = 0;
  for (const auto& mesh : meshes) total += mesh.triangleCount();
  EXPECT_LE(total, budget);
  EXPECT_GE(total, budget * 8 / 10) << "the budget is used";
  EXPECT_EQ(std::size_t(data["scene"]["trianglesOut"]), total);

  // Each object as the page draws it against the scene as tessellate writes it.
  ASSERT_EQ(run({"tessellate", demoScene(), "-o", (work_ / "demo.obj").string(), "--quiet"}).status,
            0);
  const auto original = readObjObjects(readFile(work_ / "demo.obj"));
  std::size_t originalTotal = 0;
  for (const auto& [name, mesh] : original) originalTotal += mesh.triangleCount();
  EXPECT_EQ(std::size_t(data["scene"]["trianglesIn"]), originalTotal);
  ASSERT_GT(originalTotal, budget);
  for (const auto& mesh : meshes) {
    ASSERT_TRUE(original.count(mesh.name)) << mesh.name;
    const auto& exact = original.at(mesh.name);
    glm::dvec3 lo(1e300), hi(-1e300);
    for (const glm::dvec3& p : exact.positions) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
    const double diagonal = glm::length(hi - lo);
    const double hausdorff = flypath::geometry::hausdorffDistance(exact, mesh);
    std::printf("%-6s %7zu -> %6zu triangles, Hausdorff distance %.4g (%.3g%% of its size %.3g)\n",
                mesh.name.c_str(), exact.triangleCount(), mesh.triangleCount(), hausdorff,
                100.0 * hausdorff / diagonal, diagonal);
    RecordProperty("hausdorff_" + mesh.name, std::to_string(hausdorff));
    EXPECT_LT(hausdorff, 0.02 * diagonal) << mesh.name;
  }
}

TEST_F(PlotView, ByteIdenticalAcrossRuns) {
  for (const std::string name : {"one.html", "two.html"})
    ASSERT_EQ(plot(examplePath("flythrough.yaml"), work_ / name,
                   {"--scene", demoScene(), "--max-triangles", "30000", "-q"})
                  .status,
              0);
  EXPECT_TRUE(readFile(work_ / "one.html") == readFile(work_ / "two.html"));
}

TEST_F(PlotView, WithoutASceneThereIsNoScene) {
  ASSERT_EQ(plot(examplePath("orbit.yaml"), work_ / "orbit.html", {"-q"}).status, 0);
  const std::string html = readFile(work_ / "orbit.html");
  const Json data = viewData(html);
  EXPECT_TRUE(data["scene"].is_null());
  EXPECT_EQ(*scriptText(html, "flypath-meshes"), "");
  EXPECT_EQ(data["lookAt"], Json::array({0, 0, 1}));
  // The steps are the PNG plot's.
  const RunResult png = plot(examplePath("orbit.yaml"), work_ / "orbit.png");
  ASSERT_EQ(png.status, 0) << describe(png);
  std::smatch steps;
  ASSERT_TRUE(
      std::regex_search(png.err, steps, std::regex(R"(gaze every (\d+), ticks every (\d+))")))
      << png.err;
  EXPECT_EQ(data["gazeEvery"], std::stoi(steps[1]));
  EXPECT_EQ(data["tickEvery"], std::stoi(steps[2]));
}

TEST_F(PlotView, WrittenWholeOrNotAtAll) {
  // A missing folder is made, as for every output (mkdir -p); a file in the folder's place
  // is an environment error before any work, nothing written.
  const RunResult made = plot(examplePath("orbit.yaml"), work_ / "new" / "view.html", {"-q"});
  EXPECT_EQ(made.status, 0) << describe(made);
  EXPECT_TRUE(fs::is_regular_file(work_ / "new" / "view.html"));
  fs::remove_all(work_ / "new");
  writeFile(work_ / "blocker", "");
  const RunResult blocked = plot(examplePath("orbit.yaml"), work_ / "blocker" / "view.html");
  EXPECT_EQ(blocked.status, 1) << describe(blocked);
  EXPECT_TRUE(
      hasText(blocked.err, (work_ / "blocker" / "view.html").string() + ": error: cannot write"))
      << blocked.err;
  fs::remove(work_ / "blocker");
  EXPECT_TRUE(workFiles().empty());
  // A broken path or scene file: exit 2, located, and an earlier view is left as it was.
  ASSERT_EQ(plot(examplePath("orbit.yaml"), work_ / "view.html", {"-q"}).status, 0);
  const std::string before = readFile(work_ / "view.html");
  const fs::path badPath = work_ / "bad.yaml";
  writeFile(badPath, readFile(examplePath("orbit.yaml")) + "speeed: 3\n");
  const RunResult r1 = plot(badPath.string(), work_ / "view.html");
  EXPECT_EQ(r1.status, 2) << describe(r1);
  EXPECT_TRUE(hasText(r1.err, badPath.string() + ":")) << r1.err;
  EXPECT_TRUE(hasText(r1.err, "error: unknown key 'speeed'")) << r1.err;
  const fs::path badScene = work_ / "bad-scene.yaml";
  writeFile(badScene, "objects:\n  - {type: sphere, center: [0, 0, 0], radius: -1}\n");
  const RunResult r2 =
      plot(examplePath("orbit.yaml"), work_ / "view.html", {"--scene", badScene.string()});
  EXPECT_EQ(r2.status, 2) << describe(r2);
  EXPECT_TRUE(hasText(r2.err, badScene.string() + ":2:")) << r2.err;
  EXPECT_EQ(readFile(work_ / "view.html"), before);
  EXPECT_TRUE(leftoverTemporaryFiles(work_).empty());
}

TEST_F(PlotView, OptionsThatDoNotApplyAreErrors) {
  const RunResult size = plot(examplePath("orbit.yaml"), work_ / "v.html", {"--size", "1000x800"});
  EXPECT_EQ(size.status, 2) << describe(size);
  EXPECT_EQ(size.err,
            "--size: error: the 3D view fills the browser's window; --size is for .png, .svg and "
            ".pdf plots\n");
  const RunResult budget =
      plot(examplePath("orbit.yaml"), work_ / "p.png", {"--max-triangles", "1000"});
  EXPECT_EQ(budget.status, 2) << describe(budget);
  EXPECT_EQ(budget.err,
            "--max-triangles: error: the pictures draw every triangle; --max-triangles is for "
            "the .html view\n");
  for (const std::string bad : {"0", "-5", "many", "1.5"}) {
    const RunResult r = plot(examplePath("orbit.yaml"), work_ / "v.html", {"--max-triangles", bad});
    EXPECT_EQ(r.status, 2) << bad << "\n" << describe(r);
    EXPECT_TRUE(hasText(r.err, "--max-triangles")) << r.err;
  }
  const RunResult ext = plot(examplePath("orbit.yaml"), work_ / "v.jpg");
  EXPECT_EQ(ext.status, 2) << describe(ext);
  EXPECT_TRUE(hasText(ext.err,
                      "a plot is written as .png, .svg or .pdf, or as .html for the 3D "
                      "view"))
      << ext.err;
  EXPECT_TRUE(workFiles().empty());
  EXPECT_TRUE(leftoverTemporaryFiles(work_).empty());
}

TEST_F(PlotView, HelpDescribesTheView) {
  const RunResult r = run({"plot", "--help"});
  ASSERT_EQ(r.status, 0) << describe(r);
  const std::string help = r.out + r.err;
  EXPECT_TRUE(hasText(help, "--max-triangles")) << help;
  EXPECT_TRUE(hasText(help, ".html")) << help;
  EXPECT_TRUE(hasText(help, "view.html#frame=40&view=camera")) << help;
}

}  // namespace
