// The browser view opened in a real browser: Debian's chromium, headless, WebGL on the CPU
// (SwiftShader). Skips with a message where chromium is not installed.
//
// - The orbit view at a frame: the page draws (its "ready" line on the console), logs no
//   error, and the path's curve is where the logged camera projects the sampled positions,
//   the scene where it projects the objects.
// - Looking through the camera at a frame (#frame=F&view=camera) against `flypath render
//   --preview` of that frame: the objects' silhouettes agree within a few pixels.
//
// The scene is made of emitters on black, so both pictures are plain masks: white objects,
// black background, whatever the lighting model of each.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <regex>

#include <OpenImageIO/imageio.h>
#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/mat4x4.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_test_support.h"
#include "plot/colormap.h"
#include "view_test_support.h"

namespace {

using namespace flypath::testing;
using Json = nlohmann::json;

// $FLYPATH_CHROMIUM, else chromium (Debian), chromium-browser or google-chrome on PATH.
std::optional<std::string> findChromium() {
  if (const char* given = std::getenv("FLYPATH_CHROMIUM"); given && *given) return given;
  const char* pathEnv = std::getenv("PATH");
  if (!pathEnv) return std::nullopt;
  for (const std::string name : {"chromium", "chromium-browser", "google-chrome"})
    for (const std::string& dir : split(pathEnv, ':')) {
      const fs::path candidate = fs::path(dir.empty() ? "." : dir) / name;
      if (::access(candidate.c_str(), X_OK) == 0) return candidate.string();
    }
  return std::nullopt;
}

struct Image {
  int width = 0;
  int height = 0;
  std::vector<unsigned char> rgb;  // 3 bytes a pixel, top row first
  glm::dvec3 at(int x, int y) const {
    const std::size_t i = 3 * (std::size_t(y) * width + x);
    return glm::dvec3(rgb[i], rgb[i + 1], rgb[i + 2]);
  }
};

Image readPng(const fs::path& file, int rows = -1) {
  Image image;
  auto in = OIIO::ImageInput::open(file.string());
  if (!in) return image;
  const OIIO::ImageSpec& spec = in->spec();
  std::vector<unsigned char> pixels(std::size_t(spec.width) * spec.height * spec.nchannels);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, pixels.data())) return image;
  image.width = spec.width;
  image.height = rows < 0 ? spec.height : std::min(rows, spec.height);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      for (int k = 0; k < 3; ++k)
        image.rgb.push_back(pixels[(std::size_t(y) * spec.width + x) * spec.nchannels +
                                   std::min(k, spec.nchannels - 1)]);
  return image;
}

struct Rect {
  double left = 0, top = 0, right = 0, bottom = 0;
  bool contains(double x, double y, double margin) const {
    return x >= left - margin && x <= right + margin && y >= top - margin && y <= bottom + margin;
  }
};

struct PageRun {
  int status = -1;
  std::string log;                    // chromium's stderr
  std::optional<Json> ready;          // the page's "flypath-view ready" report
  std::vector<std::string> problems;  // console lines that are not the page's own reports
  Image screenshot;                   // the page's viewport only
};

class PlotViewBrowser : public FlypathCli {
 protected:
  void SetUp() override {
    FlypathCli::SetUp();
    chromium_ = findChromium();
    if (!chromium_)
      GTEST_SKIP() << "chromium is not installed (apt-get install chromium), or set "
                      "FLYPATH_CHROMIUM: the browser view is not opened in a browser";
    writeFile(work_ / "scene.yaml", R"(# Emitters on black: the renders are masks.
render: {width: 1280, height: 720, background: [0, 0, 0]}
materials:
  glow: {color: [0, 0, 0], emission: [1, 1, 1]}
lights:
  - {type: sun, direction: [-1, -0.5, -1], intensity: 1}
objects:
  - {type: sphere, name: ball, center: [0, 0, 1], radius: 2, material: glow}
  - {type: nurbs_torus, name: ring, center: [0, 0, 0.2], major_radius: 5, minor_radius: 0.6,
     material: glow}
  - {type: nurbs_sphere, name: moon, center: [6, 4, 2.5], radius: 1, material: glow}
)");
  }

  // Opens `html#fragment` in a width x height viewport and takes a screenshot.
  PageRun open(const fs::path& html, const std::string& fragment, int width, int height) const {
    const fs::path png = root_ / "io" / "screenshot.png";
    fs::remove(png);
    // Headless chromium lays a page out first in a smaller viewport (window chrome taken off
    // --window-size), then in the whole window; the page reports every size it drew at, and
    // the last report is what the screenshot shows.
    const std::string command =
        shellQuote(*chromium_) +
        " --headless --no-sandbox --disable-gpu --use-gl=angle --use-angle=swiftshader"
        " --enable-unsafe-swiftshader --hide-scrollbars --force-device-scale-factor=1"
        " --no-first-run --enable-logging=stderr --v=0 --user-data-dir=" +
        shellQuote((root_ / "io" / "profile").string()) +
        " --window-size=" + std::to_string(width) + "," + std::to_string(height) +
        " --virtual-time-budget=10000 --screenshot=" + shellQuote(png.string()) + " " +
        shellQuote("file://" + fs::absolute(html).string() + "#" + fragment) + " 2>" +
        shellQuote((root_ / "io" / "chromium.log").string()) + " >/dev/null";
    PageRun run;
    const int raw = std::system(command.c_str());
    run.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    run.log = readFile(root_ / "io" / "chromium.log");
    for (const std::string& line : lines(run.log)) {
      const bool console = line.find(":CONSOLE") != std::string::npos;
      if (!console && line.find("Uncaught") == std::string::npos) continue;
      const std::size_t ready = line.find("flypath-view ready ");
      // Chromium's own note on reading the picture back for the screenshot is no error.
      if (line.find("GL Driver Message (OpenGL, Performance") != std::string::npos) continue;
      if (ready != std::string::npos) {  // the last one says what the screenshot shows
        std::string text = line.substr(ready + 19);
        text = text.substr(0, text.rfind("\", source:"));
        // Chromium prints the console message as a quoted string.
        run.ready = Json::parse(std::regex_replace(text, std::regex(R"(\\")"), "\""));
      } else if (line.find("flypath-view fps") == std::string::npos) {
        run.problems.push_back(line);
      }
    }
    const int rows = run.ready ? int((*run.ready)["height"]) : height;
    run.screenshot = readPng(png, rows);
    return run;
  }

  static std::string describe(const PageRun& run) {
    std::string text = "chromium exit " + std::to_string(run.status) + "\n";
    for (const std::string& line : lines(run.log))
      if (line.find("CONSOLE") != std::string::npos || line.find("rror") != std::string::npos)
        text += line + "\n";
    return text;
  }

  std::optional<std::string> chromium_;
};

// The page's overlay panels, as it reported them.
std::vector<Rect> overlayRects(const Json& ready) {
  std::vector<Rect> rects;
  for (const Json& r : ready["overlays"])
    rects.push_back({double(r[0]), double(r[1]), double(r[2]), double(r[3])});
  return rects;
}

bool underOverlay(const std::vector<Rect>& rects, double x, double y, double margin) {
  return std::any_of(rects.begin(), rects.end(),
                     [&](const Rect& r) { return r.contains(x, y, margin); });
}

double luminance(const glm::dvec3& rgb) {
  return 0.2126 * rgb.x + 0.7152 * rgb.y + 0.0722 * rgb.z;
}

TEST_F(PlotViewBrowser, OrbitViewDrawsThePathAndTheSceneWhereTheyProject) {
  const fs::path html = work_ / "view.html";
  ASSERT_EQ(run({"plot", examplePath("orbit.yaml"), "--scene", (work_ / "scene.yaml").string(),
                 "-o", html.string(), "-q"})
                .status,
            0);
  const PageRun page = open(html, "frame=40", 960, 540);
  ASSERT_TRUE(page.ready) << "the page never drew\n" << describe(page);
  EXPECT_TRUE(page.problems.empty()) << "console:\n" << describe(page);
  ASSERT_EQ(page.screenshot.width, 960) << describe(page);
  ASSERT_EQ(page.screenshot.height, 540);
  const Json& ready = *page.ready;
  EXPECT_EQ(ready["frame"], 40);
  EXPECT_EQ(ready["view"], "orbit");
  EXPECT_EQ(ready["width"], 960);
  EXPECT_EQ(ready["height"], 540);

  // The camera the page reports, as a projection of our own.
  const Json& orbit = ready["orbit"];
  const auto v3 = [](const Json& a) {
    return glm::dvec3(double(a[0]), double(a[1]), double(a[2]));
  };
  const glm::dmat4 view = glm::lookAt(v3(orbit["eye"]), v3(orbit["target"]), v3(orbit["up"]));
  const glm::dmat4 projection = glm::perspective(glm::radians(double(orbit["fov"])), 960.0 / 540.0,
                                                 double(orbit["near"]), double(orbit["far"]));
  const auto toPixel = [&](const glm::dvec3& p) {
    const glm::dvec4 clip = projection * view * glm::dvec4(p, 1.0);
    return glm::dvec2((clip.x / clip.w + 1.0) / 2.0 * 960.0, (1.0 - clip.y / clip.w) / 2.0 * 540.0);
  };
  const std::vector<Rect> overlays = overlayRects(ready);
  const Image& shot = page.screenshot;

  // The curve (viridis) within two pixels of every frame's position that is not under a panel
  // nor hidden by an object (the scene's signed distance along the line of sight).
  const auto sceneDistance = [](const glm::dvec3& p) {
    const double ball = glm::length(p - glm::dvec3(0, 0, 1)) - 2.0;
    const double moon = glm::length(p - glm::dvec3(6, 4, 2.5)) - 1.0;
    const double ring =
        glm::length(glm::dvec2(glm::length(glm::dvec2(p.x, p.y)) - 5.0, p.z - 0.2)) - 0.6;
    return std::min({ball, moon, ring});
  };
  const glm::dvec3 eye = v3(orbit["eye"]);
  const auto hidden = [&](const glm::dvec3& p) {
    for (int i = 1; i < 2000; ++i)
      if (sceneDistance(eye + (i / 2000.0) * (p - eye)) < 0.0) return true;
    return false;
  };
  const Json data = viewData(readFile(html));
  int checked = 0, drawn = 0;
  for (const Json& frame : data["frames"]) {
    const glm::dvec2 q = toPixel(v3(frame["position"]));
    if (q.x < 3 || q.y < 3 || q.x > 956 || q.y > 536 || underOverlay(overlays, q.x, q.y, 4))
      continue;
    if (hidden(v3(frame["position"]))) continue;
    // The camera marker (frame 40) and the numbers of the ticks are drawn over the curve.
    const int f = frame["frame"], ticks = data["tickEvery"];
    if (std::abs(f - 40) <= 2 || std::min(f % ticks, ticks - f % ticks) <= 4) continue;
    ++checked;
    double best = 1e9;
    for (int dy = -2; dy <= 2; ++dy)
      for (int dx = -2; dx <= 2; ++dx)
        best = std::min(best, flypath::plot::distanceToViridis(
                                  shot.at(int(std::lround(q.x)) + dx, int(std::lround(q.y)) + dy)));
    if (best < 25)
      ++drawn;
    else
      std::printf("no curve at frame %d (%.1f, %.1f): %.1f from viridis\n", int(frame["frame"]),
                  q.x, q.y, best);
  }
  std::printf("curve found at %d of the %d frame positions checked\n", drawn, checked);
  EXPECT_GT(checked, 80);
  // A frustum's edge may still cross the curve at a frame or two.
  EXPECT_GE(drawn, checked * 97 / 100);

  // The scene: the objects' centres are white (emitters), the empty corners of the window
  // black (the scene's background).
  for (const glm::dvec3& centre : {glm::dvec3(0, 0, 1), glm::dvec3(6, 4, 2.5),
                                   glm::dvec3(5, 0, 0.2), glm::dvec3(0, -5, 0.2)}) {
    const glm::dvec2 q = toPixel(centre);
    ASSERT_TRUE(q.x > 0 && q.y > 0 && q.x < 960 && q.y < 540) << centre.x << "," << centre.y;
    EXPECT_GT(luminance(shot.at(int(q.x), int(q.y))), 200.0)
        << "no object at " << q.x << "," << q.y << " where (" << centre.x << ", " << centre.y
        << ", " << centre.z << ") projects";
  }
  std::size_t background = 0, total = 0;
  for (int y = 0; y < 540; y += 4)
    for (int x = 0; x < 960; x += 4) {
      if (underOverlay(overlays, x, y, 2)) continue;
      ++total;
      if (luminance(shot.at(x, y)) < 8) ++background;
    }
  EXPECT_GT(background, total / 3) << "the background is the scene's (black)";
}

TEST_F(PlotViewBrowser, LookingThroughTheCameraMatchesTheRender) {
  const fs::path html = work_ / "view.html";
  ASSERT_EQ(run({"plot", examplePath("orbit.yaml"), "--scene", (work_ / "scene.yaml").string(),
                 "-o", html.string(), "-q"})
                .status,
            0);
  const int frame = 40;
  const PageRun page = open(html, "frame=" + std::to_string(frame) + "&view=camera", 640, 360);
  ASSERT_TRUE(page.ready) << "the page never drew\n" << describe(page);
  EXPECT_TRUE(page.problems.empty()) << "console:\n" << describe(page);
  EXPECT_EQ((*page.ready)["view"], "camera");
  EXPECT_EQ((*page.ready)["frame"], frame);
  ASSERT_EQ(page.screenshot.width, 640) << describe(page);
  ASSERT_EQ(page.screenshot.height, 360);

  // The same frame rendered: --preview is a quarter of --size each way, 1 sample a pixel.
  const RunResult render =
      run({"render", (work_ / "scene.yaml").string(), examplePath("orbit.yaml"), "-o",
           (work_ / "frame_####.png").string(), "--frames", std::to_string(frame), "--preview",
           "--size", "2560x1440", "--quiet"});
  ASSERT_EQ(render.status, 0) << flypath::testing::describe(render);
  const Image rendered = readPng(work_ / "frame_0040.png");
  ASSERT_EQ(rendered.width, 640);
  ASSERT_EQ(rendered.height, 360);

  // Masks of the objects, and their outlines, away from the page's frame label.
  const std::vector<Rect> overlays = overlayRects(*page.ready);
  ASSERT_EQ(overlays.size(), 1u) << "only the frame label is shown";
  const auto mask = [](const Image& image) {
    std::vector<char> m(std::size_t(image.width) * image.height);
    for (int y = 0; y < image.height; ++y)
      for (int x = 0; x < image.width; ++x)
        m[std::size_t(y) * image.width + x] = luminance(image.at(x, y)) > 100;
    return m;
  };
  const std::vector<char> a = mask(page.screenshot), b = mask(rendered);
  const auto inside = [&](int x, int y) {
    return x >= 1 && y >= 1 && x < 639 && y < 359 && !underOverlay(overlays, x, y, 3);
  };
  const auto outline = [&](const std::vector<char>& m) {
    std::vector<glm::ivec2> points;
    for (int y = 1; y < 359; ++y)
      for (int x = 1; x < 639; ++x) {
        if (!inside(x, y)) continue;
        const char c = m[std::size_t(y) * 640 + x];
        if (c != m[std::size_t(y) * 640 + x + 1] || c != m[std::size_t(y + 1) * 640 + x])
          points.push_back(glm::ivec2(x, y));
      }
    return points;
  };
  std::size_t both = 0, either = 0;
  for (int y = 0; y < 360; ++y)
    for (int x = 0; x < 640; ++x) {
      if (!inside(x, y)) continue;
      const std::size_t i = std::size_t(y) * 640 + x;
      both += a[i] && b[i];
      either += a[i] || b[i];
    }
  ASSERT_GT(either, 5000u) << "the objects are in view";
  const double iou = double(both) / double(either);
  // The farthest an outline pixel of one picture is from the other's outline.
  const std::vector<glm::ivec2> edgeA = outline(a), edgeB = outline(b);
  const auto farthest = [](const std::vector<glm::ivec2>& from, const std::vector<glm::ivec2>& to) {
    double worst = 0, sum = 0;
    for (const glm::ivec2& p : from) {
      double best = 1e9;
      for (const glm::ivec2& q : to)
        best = std::min(best, double((p.x - q.x) * (p.x - q.x) + (p.y - q.y) * (p.y - q.y)));
      worst = std::max(worst, std::sqrt(best));
      sum += std::sqrt(best);
    }
    return std::make_pair(worst, from.empty() ? 0.0 : sum / from.size());
  };
  const auto [worstAB, meanAB] = farthest(edgeA, edgeB);
  const auto [worstBA, meanBA] = farthest(edgeB, edgeA);
  std::printf(
      "camera view vs render of frame %d: overlap (IoU) %.4f; outline distance "
      "page->render max %.2f mean %.3f px, render->page max %.2f mean %.3f px\n",
      frame, iou, worstAB, meanAB, worstBA, meanBA);
  EXPECT_GT(iou, 0.97);
  EXPECT_LE(std::max(worstAB, worstBA), 3.0);
  EXPECT_LT(std::max(meanAB, meanBA), 0.75);
}

TEST_F(PlotViewBrowser, ThePagesOfTheBundledExamplesLoadWithoutErrors) {
  const fs::path html = work_ / "demo.html";
  ASSERT_EQ(run({"plot", examplePath("flythrough.yaml"), "--scene",
                 std::string(FLYPATH_SOURCE_DIR) + "/scenes/demo.yaml", "-o", html.string(), "-q"})
                .status,
            0);
  for (const std::string fragment : {"", "frame=120", "frame=120&view=camera", "frame=99999"}) {
    const PageRun page = open(html, fragment, 800, 450);
    ASSERT_TRUE(page.ready) << fragment << ": the page never drew\n" << describe(page);
    EXPECT_TRUE(page.problems.empty()) << fragment << ": console:\n" << describe(page);
    // An out-of-range frame is clamped to the last.
    if (fragment == "frame=99999") {
      EXPECT_EQ((*page.ready)["frame"], 144);
    }
  }
}

}  // namespace
