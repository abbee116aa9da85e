#include "plot/path_plot.h"

#include <cmath>
#include <expat.h>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <optional>
#include <regex>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "core/error.h"
#include "plot/colormap.h"
#include "plot/plot_samples.h"
#include "plot_test_support.h"
#include "spline/interpolation.h"

namespace flypath::plot {
namespace {

using testing::Picture;
using testing::TempFolder;

// A plot of a path built in code: the path, its frames, and the plot's input and options
// pointing at them (so not copyable). Glyphs and ticks only at frame 0 unless a test says.
struct PlotCase {
  path::CameraPath path;
  path::SampledPath sampled;
  PathPlotInput input;
  PathPlotOptions options;

  PlotCase(path::CameraPath p, const std::string& name, int width = 1200, int height = 900)
      : path(std::move(p)), sampled(path::samplePath(path)) {
    input.pathFile = name;
    input.path = &path;
    input.sampled = &sampled;
    options.width = width;
    options.height = height;
    options.gazeEvery = 1000;
    options.tickEvery = 1000;
  }
  PlotCase(const PlotCase&) = delete;
  PlotCase& operator=(const PlotCase&) = delete;
};

// The bend (a flat quadratic Bezier in z = 0) with the camera easing in and out, so the speed
// runs over the whole colour scale.
struct BendPlot : PlotCase {
  BendPlot()
      : PlotCase(testing::makePath(testing::bendCurve(), 49, path::Easing::InOut), "bend.yaml") {}
};

// Distance from p to the polyline.
double distanceToPolyline(glm::dvec2 p, const std::vector<glm::dvec2>& line) {
  double best = 1e300;
  for (size_t k = 1; k < line.size(); ++k) {
    const glm::dvec2 a = line[k - 1], ab = line[k] - a;
    const double len2 = glm::dot(ab, ab);
    const double f = len2 > 0.0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, glm::length(p - (a + f * ab)));
  }
  return best;
}

TEST(PathPlot, PngHasTheRequestedSize) {
  BendPlot plot;
  TempFolder folder;
  writePathPlot(folder.file("bend.png"), plot.input, plot.options);
  const Picture picture = testing::readPicture(folder.file("bend.png"));
  EXPECT_EQ(picture.width, 1200);
  EXPECT_EQ(picture.height, 900);
  EXPECT_GE(picture.channels, 3);
  EXPECT_EQ(folder.entries(), std::vector<std::string>{"bend.png"}) << "no temporary file left";
}

// The test the issue names: curve-coloured pixels where the projection puts the curve, and
// nowhere else in the orthographic views.
TEST(PathPlot, CurveColouredPixelsExactlyWhereTheProjectionPutsTheCurve) {
  BendPlot plot;
  TempFolder folder;
  writePathPlot(folder.file("bend.png"), plot.input, plot.options);
  const Picture picture = testing::readPicture(folder.file("bend.png"));
  ASSERT_EQ(picture.width, 1200);
  const PathPlotLayout layout = pathPlotLayout(plot.input, plot.options);

  auto nearestCurveColour = [&](glm::dvec2 p) {
    double best = 1e300;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        best = std::min(best, distanceToViridis(picture.rgb(int(std::floor(p.x)) + dx,
                                                            int(std::floor(p.y)) + dy)));
    return best;
  };
  for (const OrthoMapping& m : layout.ortho) {
    // The curve, by the Bernstein form, projected by the panel's mapping.
    std::vector<glm::dvec2> line;
    for (int k = 0; k <= 400; ++k) line.push_back(m.toPixel(testing::bendPoint(k / 400.0)));
    const glm::dvec2 start = line.front(), end = line.back();
    int checked = 0;
    for (int k = 20; k <= 380; k += 4) {  // away from the start and end markers
      const glm::dvec2 at = line[size_t(k)];
      if (glm::length(at - start) < 14.0 || glm::length(at - end) < 14.0) continue;
      EXPECT_LT(nearestCurveColour(line[size_t(k)]), 6.0)
          << m.view.name << ": no curve colour at t = " << k / 400.0 << ", pixel "
          << line[size_t(k)].x << ", " << line[size_t(k)].y;
      ++checked;
    }
    EXPECT_GT(checked, 60);
    // Nowhere else: every pixel of the panel farther than 3 pixels from the curve and away
    // from the start and end markers (with frame 0's tick, gaze arrow and up glyph) is of
    // some other colour.
    int strays = 0, looked = 0;
    for (int y = int(m.panel.y) + 1; y < int(m.panel.bottom()) - 1; ++y) {
      for (int x = int(m.panel.x) + 1; x < int(m.panel.right()) - 1; ++x) {
        const glm::dvec2 c(x + 0.5, y + 0.5);
        if (glm::length(c - start) < 40.0 || glm::length(c - end) < 40.0) continue;
        if (distanceToPolyline(c, line) <= 3.0) continue;
        ++looked;
        if (distanceToViridis(picture.rgb(x, y)) < 6.0) ++strays;
      }
    }
    EXPECT_GT(looked, 10000) << m.view.name;
    EXPECT_EQ(strays, 0) << m.view.name << ": curve-coloured pixels away from the curve";
  }
}

TEST(PathPlot, SceneObjectsAppearBehindThePath) {
  BendPlot plot;
  // A square slab under the bend's inside, x and y from 4.3 to 6.7, z from -1 to 0.
  geometry::TriangleMesh slab;
  slab.positions = {{4.3, 4.3, -1.0}, {6.7, 4.3, -1.0}, {6.7, 6.7, -1.0}, {4.3, 6.7, -1.0}};
  slab.triangles = {{0, 1, 2}, {0, 2, 3}};
  TempFolder folder;
  writePathPlot(folder.file("empty.png"), plot.input, plot.options);
  plot.input.objects.push_back({"slab", &slab});
  writePathPlot(folder.file("slab.png"), plot.input, plot.options);
  const Picture empty = testing::readPicture(folder.file("empty.png"));
  const Picture withSlab = testing::readPicture(folder.file("slab.png"));
  const PathPlotLayout topLayout = pathPlotLayout(plot.input, plot.options);
  const OrthoMapping& top = topLayout.ortho[0];
  // Just inside the slab's corner (off the grid lines at whole units) it is grey, and white
  // without it; outside the slab the pictures agree.
  const glm::dvec2 inside = top.toPixel({4.45, 4.45, 0.0});
  const glm::dvec2 outside = top.toPixel({4.0, 4.15, 0.0});
  const glm::dvec3 before = empty.rgb(int(inside.x), int(inside.y));
  const glm::dvec3 after = withSlab.rgb(int(inside.x), int(inside.y));
  EXPECT_EQ(before, glm::dvec3(255.0));
  EXPECT_LT(after.x, 240.0);
  EXPECT_GT(after.x, 180.0);
  EXPECT_NEAR(after.x, after.y, 8.0) << "a neutral grey";
  EXPECT_EQ(empty.rgb(int(outside.x), int(outside.y)),
            withSlab.rgb(int(outside.x), int(outside.y)));
}

struct XmlCheck {
  int depth = 0;
  std::string root;
  std::string width, height;
};

TEST(PathPlot, SvgIsWellFormedXmlOfTheRequestedSize) {
  BendPlot plot;
  plot.options.width = 1000;
  plot.options.height = 800;
  TempFolder folder;
  writePathPlot(folder.file("bend.svg"), plot.input, plot.options);
  const std::string svg = testing::readBytes(folder.file("bend.svg"));
  XML_Parser parser = XML_ParserCreate(nullptr);
  XmlCheck check;
  XML_SetUserData(parser, &check);
  XML_SetElementHandler(
      parser,
      [](void* data, const XML_Char* name, const XML_Char** attributes) {
        auto* c = static_cast<XmlCheck*>(data);
        if (c->depth++ == 0) {
          c->root = name;
          for (int k = 0; attributes[k]; k += 2) {
            if (std::string(attributes[k]) == "width") c->width = attributes[k + 1];
            if (std::string(attributes[k]) == "height") c->height = attributes[k + 1];
          }
        }
      },
      [](void* data, const XML_Char*) { --static_cast<XmlCheck*>(data)->depth; });
  const XML_Status status = XML_Parse(parser, svg.data(), int(svg.size()), XML_TRUE);
  EXPECT_EQ(status, XML_STATUS_OK) << XML_ErrorString(XML_GetErrorCode(parser)) << " at line "
                                   << XML_GetCurrentLineNumber(parser);
  XML_ParserFree(parser);
  EXPECT_EQ(check.root, "svg");
  EXPECT_EQ(check.width, "1000px");
  EXPECT_EQ(check.height, "800px");
}

TEST(PathPlot, PdfIsACompleteDocumentOfTheRequestedSize) {
  BendPlot plot;
  plot.options.width = 1000;
  plot.options.height = 800;
  TempFolder folder;
  writePathPlot(folder.file("bend.pdf"), plot.input, plot.options);
  const std::string pdf = testing::readBytes(folder.file("bend.pdf"));
  ASSERT_GT(pdf.size(), 1000u);
  EXPECT_EQ(pdf.substr(0, 5), "%PDF-");
  EXPECT_NE(pdf.find("%%EOF", pdf.size() - 8), std::string::npos) << "the trailer ends it";
  EXPECT_NE(pdf.find("/MediaBox [ 0 0 1000 800 ]"), std::string::npos);
}

TEST(PathPlot, BadOutputsAreClearErrorsAndWriteNothing) {
  BendPlot plot;
  TempFolder folder;
  try {
    writePathPlot(folder.file("bend.jpg"), plot.input, plot.options);
    FAIL() << "a .jpg plot was written";
  } catch (const IoError&) {
    FAIL() << "an unknown extension is bad input, not a failure of the environment";
  } catch (const Error& e) {
    EXPECT_EQ(e.diagnostics().at(0).toString(),
              folder.file("bend.jpg") +
                  ": error: unknown extension '.jpg'; a plot is written as .png, .svg or .pdf");
  }
  try {
    writePathPlot(folder.file("missing/bend.png"), plot.input, plot.options);
    FAIL() << "a plot was written into a missing folder";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("does not exist"), std::string::npos) << e.what();
  }
  plot.options.width = 100;
  EXPECT_THROW(writePathPlot(folder.file("small.png"), plot.input, plot.options), Error);
  EXPECT_TRUE(folder.entries().empty()) << "nothing, not even a temporary file, is left";
}

TEST(PathPlot, AStraightPathOfConstantSpeedDrawsInOneColour) {
  // Arc-length timing without easing: one speed, the middle of the scale, and the bar says
  // "constant". The curve pixels are all that one colour (no gaze arrows along it but frame
  // 0's, which would hide it).
  PlotCase plot(testing::makePath(path::PathCurve(
                    spline::BezierCurve{{{0.0, 0.0, 0.0}, {5.0, 1.0, 0.5}, {10.0, 2.0, 1.0}}})),
                "line.yaml", 960, 720);
  const PathPlotInput& input = plot.input;
  const PathPlotOptions& options = plot.options;
  TempFolder folder;
  writePathPlot(folder.file("line.png"), input, options);
  const Picture picture = testing::readPicture(folder.file("line.png"));
  const PathPlotLayout topLayout = pathPlotLayout(input, options);
  const OrthoMapping& top = topLayout.ortho[0];
  const glm::dvec3 expected = viridis(0.5) * 255.0;
  const glm::dvec2 q = top.toPixel({5.0, 1.0, 0.5});
  EXPECT_LT(glm::length(picture.rgb(int(q.x), int(q.y)) - expected), 3.0)
      << picture.rgb(int(q.x), int(q.y)).x << " " << picture.rgb(int(q.x), int(q.y)).y << " "
      << picture.rgb(int(q.x), int(q.y)).z << " at " << q.x << ", " << q.y;
}

TEST(PathPlot, AutomaticStepsGiveAboutTheTargetCounts) {
  PathPlotOptions options;
  EXPECT_EQ(gazeStep(options, 145), 20);  // 144 / 12 = 12 -> 20
  EXPECT_EQ(tickStep(options, 145), 10);  // 144 / 16 = 9 -> 10
  EXPECT_EQ(gazeStep(options, 5), 1);
  options.gazeEvery = 7;
  options.tickEvery = 3;
  EXPECT_EQ(gazeStep(options, 145), 7);
  EXPECT_EQ(tickStep(options, 145), 3);
}

// Pixels of `picture` inside `r` within `tolerance` of `rgb255` (and, if given, within
// `radius` pixels of `around`).
int countColour(const Picture& picture, const PixelRect& r, glm::dvec3 rgb255, double tolerance,
                std::optional<glm::dvec2> around = std::nullopt, double radius = 0.0) {
  int count = 0;
  for (int y = int(r.y); y < int(r.bottom()); ++y)
    for (int x = int(r.x); x < int(r.right()); ++x) {
      if (around && glm::length(glm::dvec2(x + 0.5, y + 0.5) - *around) > radius) continue;
      if (glm::length(picture.rgb(x, y) - rgb255) <= tolerance) ++count;
    }
  return count;
}

const glm::dvec3 kOrange(255, 128, 13);
const glm::dvec3 kPinkBand(240, 181, 221);   // kNearVertical at 55% over white
const glm::dvec3 kPinkShade(245, 208, 234);  // at 35%, in the charts
const glm::dvec3 kBrown(140, 87, 74);

TEST(PathPlot, VanishingVelocityFramesAreRingedInOrange) {
  // P0 = P1: the velocity vanishes at the start, frame 0's gaze is the limit direction.
  PlotCase plot(testing::makePath(path::PathCurve(spline::BezierCurve{
                    {{0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, {10.0, 0.0, 0.0}, {10.0, 10.0, 0.0}}})),
                "cusp.yaml", 1000, 800);
  plot.options.gazeEvery = plot.options.tickEvery = 0;  // automatic
  const path::SampledPath& sampled = plot.sampled;
  const PathPlotInput& input = plot.input;
  const PathPlotOptions& options = plot.options;
  ASSERT_EQ(sampled.summary.velocityFallbackFrames, std::vector<int>{0});
  TempFolder folder;
  writePathPlot(folder.file("cusp.png"), input, options);
  const Picture picture = testing::readPicture(folder.file("cusp.png"));
  const PathPlotLayout topLayout = pathPlotLayout(input, options);
  const OrthoMapping& top = topLayout.ortho[0];
  const glm::dvec2 at = top.toPixel(sampled.frames[0].position);
  EXPECT_GT(countColour(picture, top.panel, kOrange, 40.0, at, 9.0), 20);
  EXPECT_EQ(countColour(picture, top.panel, kOrange, 40.0),
            countColour(picture, top.panel, kOrange, 40.0, at, 9.0))
      << "orange only at the fallback frame";

  // The bend has no such frame: no orange anywhere in its views.
  BendPlot bend;
  writePathPlot(folder.file("bend.png"), bend.input, bend.options);
  const Picture plain = testing::readPicture(folder.file("bend.png"));
  for (const OrthoMapping& m : pathPlotLayout(bend.input, bend.options).ortho)
    EXPECT_EQ(countColour(plain, m.panel, kOrange, 40.0), 0) << m.view.name;
}

TEST(PathPlot, NearVerticalStretchesAreUnderlaidInPinkInViewsAndCharts) {
  // Straight up: every frame looks (nearly) along the world's up.
  PlotCase plot(testing::makePath(path::PathCurve(
                    spline::BezierCurve{{{0.0, 0.0, 0.0}, {0.5, 0.0, 5.0}, {0.0, 0.0, 10.0}}})),
                "up.yaml", 1000, 800);
  const path::SampledPath& sampled = plot.sampled;
  const PathPlotInput& input = plot.input;
  const PathPlotOptions& options = plot.options;
  ASSERT_GT(sampled.summary.nearVerticalFrames.size(), 10u);
  TempFolder folder;
  writePathPlot(folder.file("up.png"), input, options);
  const Picture picture = testing::readPicture(folder.file("up.png"));
  const PathPlotLayout layout = pathPlotLayout(input, options);
  EXPECT_GT(countColour(picture, layout.ortho[1].panel, kPinkBand, 14.0), 100) << "front view";
  EXPECT_GT(countColour(picture, layout.speedChart, kPinkShade, 14.0), 100) << "speed chart";

  BendPlot bend;
  writePathPlot(folder.file("bend.png"), bend.input, bend.options);
  const Picture plain = testing::readPicture(folder.file("bend.png"));
  const PathPlotLayout plainLayout = pathPlotLayout(bend.input, bend.options);
  EXPECT_EQ(countColour(plain, plainLayout.ortho[1].panel, kPinkBand, 14.0), 0);
  EXPECT_EQ(countColour(plain, plainLayout.speedChart, kPinkShade, 14.0), 0);
}

TEST(PathPlot, TheLookAtPointIsMarked) {
  BendPlot plot;
  plot.path.camera.lookAt = glm::dvec3(3.0, 6.0, 0.0);
  plot.sampled = path::samplePath(plot.path);
  TempFolder folder;
  writePathPlot(folder.file("look.png"), plot.input, plot.options);
  const Picture picture = testing::readPicture(folder.file("look.png"));
  for (const OrthoMapping& m : pathPlotLayout(plot.input, plot.options).ortho)
    EXPECT_GT(countColour(picture, m.panel, kBrown, 30.0, m.toPixel({3.0, 6.0, 0.0}), 11.0), 20)
        << m.view.name;
}

TEST(PathPlot, StripChartsDrawSpeedInCurveColoursAndCurvatureInInk) {
  BendPlot plot;
  TempFolder folder;
  writePathPlot(folder.file("bend.png"), plot.input, plot.options);
  const Picture picture = testing::readPicture(folder.file("bend.png"));
  const PathPlotLayout layout = pathPlotLayout(plot.input, plot.options);
  int speedPixels = 0;
  const PixelRect& s = layout.speedChart;
  for (int y = int(s.y); y < int(s.bottom()); ++y)
    for (int x = int(s.x); x < int(s.right()); ++x)
      if (distanceToViridis(picture.rgb(x, y)) < 6.0) ++speedPixels;
  // A line across the chart, about 2 pixels thick.
  EXPECT_GT(speedPixels, int(s.width));
  EXPECT_GT(countColour(picture, layout.curvatureChart, glm::dvec3(31.0), 25.0), int(s.width / 2));
}

// A curve that climbs while it turns, so that no view sees it edge-on.
struct SpatialPlot : PlotCase {
  SpatialPlot()
      : PlotCase(testing::makePath(
                     path::PathCurve(spline::BezierCurve{
                         {{0.0, 0.0, 0.0}, {9.0, 0.0, 2.0}, {9.0, 9.0, 4.0}, {0.0, 9.0, 7.0}}}),
                     49, path::Easing::InOut),
                 "spatial.yaml") {}
  static glm::dvec3 point(double t) {  // Bernstein form
    const double s = 1.0 - t;
    return 3.0 * s * s * t * glm::dvec3(9.0, 0.0, 2.0) +
           3.0 * s * t * t * glm::dvec3(9.0, 9.0, 4.0) + t * t * t * glm::dvec3(0.0, 9.0, 7.0);
  }
};

TEST(PathPlot, SpatialCurveIsCurveColouredWhereEachViewPutsItAndNowhereElse) {
  SpatialPlot plot;
  TempFolder folder;
  writePathPlot(folder.file("spatial.png"), plot.input, plot.options);
  const Picture picture = testing::readPicture(folder.file("spatial.png"));
  const PathPlotLayout layout = pathPlotLayout(plot.input, plot.options);
  // Each view's projection, written out here rather than taken from the layout's mappings:
  // orthographic, a coordinate per axis at the shared scale about the panel centre;
  // perspective, the pinhole x = f (d . right) / (d . forward).
  std::vector<std::pair<PixelRect, std::function<glm::dvec2(const glm::dvec3&)>>> views;
  const double s = layout.ortho[0].pixelsPerUnit;
  const glm::dvec3 c = layout.viewBounds.centre();
  const auto orthoAt = [&](int k, int h, int v) {
    const PixelRect r = layout.ortho[size_t(k)].panel;
    views.push_back({r, [=](const glm::dvec3& p) {
                       return glm::dvec2(r.centre().x + s * (p[h] - c[h]),
                                         r.centre().y - s * (p[v] - c[v]));
                     }});
  };
  orthoAt(0, 0, 1);  // top: x across, y up
  orthoAt(1, 0, 2);  // front: x across, z up
  orthoAt(2, 1, 2);  // side: y across, z up
  const PerspectiveMapping& pm = layout.perspective;
  views.push_back({pm.panel, [pm](const glm::dvec3& p) {
                     const glm::dvec3 d = p - pm.eye;
                     const double z = glm::dot(d, pm.forward);
                     return glm::dvec2(
                         pm.panel.centre().x + pm.focalPixels * glm::dot(d, pm.right) / z,
                         pm.panel.centre().y - pm.focalPixels * glm::dot(d, pm.up) / z);
                   }});
  for (size_t view = 0; view < views.size(); ++view) {
    const auto& [panel, project] = views[view];
    std::vector<glm::dvec2> line;
    for (int k = 0; k <= 400; ++k) line.push_back(project(SpatialPlot::point(k / 400.0)));
    const glm::dvec2 start = line.front(), end = line.back();
    for (int k = 12; k <= 388; k += 4) {
      const glm::dvec2 at = line[size_t(k)];
      if (glm::length(at - start) < 14.0 || glm::length(at - end) < 14.0) continue;
      double best = 1e300;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
          best = std::min(best, distanceToViridis(picture.rgb(int(at.x) + dx, int(at.y) + dy)));
      EXPECT_LT(best, 6.0) << "view " << view << " t " << k / 400.0;
    }
    int strays = 0;
    for (int y = int(panel.y) + 1; y < int(panel.bottom()) - 1; ++y)
      for (int x = int(panel.x) + 1; x < int(panel.right()) - 1; ++x) {
        const glm::dvec2 p(x + 0.5, y + 0.5);
        if (glm::length(p - start) < 40.0 || glm::length(p - end) < 40.0) continue;
        if (distanceToPolyline(p, line) <= 3.0) continue;
        if (distanceToViridis(picture.rgb(x, y)) < 6.0) ++strays;
      }
    EXPECT_EQ(strays, 0) << "view " << view;
  }
}

TEST(PathPlot, KnotsAndFrameTicksAreWhereTheirPointsProject) {
  spline::BSplineCurve b;
  b.order = 4;
  b.points = {{0, 0, 0}, {4, 1, 1}, {8, 0, 2}, {10, 5, 2}, {6, 9, 3}, {1, 8, 3}};
  b.knots = spline::standardKnots(6, 4);
  PlotCase plot(testing::makePath(path::PathCurve(b), 61), "knots.yaml", 1200, 900);
  const path::SampledPath& sampled = plot.sampled;
  const PathPlotInput& input = plot.input;
  const PathPlotOptions& options = plot.options;
  plot.options.tickEvery = 10;
  TempFolder folder;
  writePathPlot(folder.file("knots.png"), input, options);
  const Picture picture = testing::readPicture(folder.file("knots.png"));
  const PathPlotLayout topLayout = pathPlotLayout(input, options);
  const OrthoMapping& top = topLayout.ortho[0];
  // Ink (a neutral grey or black, antialiased lines included) within `radius` pixels.
  const auto inkNear = [&](glm::dvec2 q, double radius) {
    for (int dy = -int(radius); dy <= int(radius); ++dy)
      for (int dx = -int(radius); dx <= int(radius); ++dx) {
        const glm::dvec3 c = picture.rgb(int(q.x) + dx, int(q.y) + dy);
        if (c.x < 170.0 && std::abs(c.x - c.y) < 12.0 && std::abs(c.y - c.z) < 12.0) return true;
      }
    return false;
  };
  const std::vector<glm::dvec3> knots = knotPositions(plot.path.curve);
  ASSERT_EQ(knots.size(), 2u);
  for (const glm::dvec3& k : knots) EXPECT_TRUE(inkNear(top.toPixel(k), 1.0)) << "knot diamond";
  const auto nearAKnot = [&](int f) {
    for (const glm::dvec3& k : knots)
      if (glm::length(top.toPixel(k) - top.toPixel(sampled.frames[size_t(f)].position)) < 9.0)
        return true;
    return false;
  };
  // A tick (a short line across the curve) at every 10th frame, and not half-way between.
  int ticks = 0, between = 0;
  for (int f = 10; f < 60; f += 10) {
    if (nearAKnot(f)) continue;
    EXPECT_TRUE(inkNear(top.toPixel(sampled.frames[size_t(f)].position), 3.0)) << "tick " << f;
    ++ticks;
  }
  for (int f = 15; f < 60; f += 10) {
    if (nearAKnot(f)) continue;
    EXPECT_FALSE(inkNear(top.toPixel(sampled.frames[size_t(f)].position), 3.0)) << "frame " << f;
    ++between;
  }
  EXPECT_GE(ticks, 3) << "too few ticks away from the knots to check";
  EXPECT_GE(between, 3) << "too few frames between ticks away from the knots to check";
}

TEST(PathPlot, SvgHoldsTheCurveInViridisStrokes) {
  BendPlot plot;
  TempFolder folder;
  writePathPlot(folder.file("bend.svg"), plot.input, plot.options);
  const std::string svg = testing::readBytes(folder.file("bend.svg"));
  // Cairo writes colours as rgb(r%, g%, b%).
  const std::regex colour(R"(stroke:rgb\(([0-9.]+)%,([0-9.]+)%,([0-9.]+)%\))");
  int curveStrokes = 0, strokes = 0;
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), colour); it != std::sregex_iterator();
       ++it) {
    ++strokes;
    const glm::dvec3 rgb(std::stod((*it)[1]), std::stod((*it)[2]), std::stod((*it)[3]));
    if (distanceToViridis(rgb * 2.55) < 2.0) ++curveStrokes;
  }
  EXPECT_GT(strokes, 100);
  EXPECT_GT(curveStrokes, 50) << "runs of the curve in the colours of its speed";
}

}  // namespace
}  // namespace flypath::plot

namespace flypath::plot {
namespace {

const glm::dvec3 kMagenta(217, 38, 140);  // kWaypoint in path_plot.cpp

// Waypoints are filled magenta dots where their points project (and only there); a moving
// target's track is drawn in the look-at brown where its frames' targets project.
TEST(PathPlot, WaypointsAndTheMovingTargetAreWhereTheyProject) {
  spline::InterpolationInput input;
  input.points = {{0.0, 0.0, 0.0}, {6.0, 1.0, 0.0}, {8.0, 7.0, 0.0}, {2.0, 9.0, 0.0}};
  const spline::Interpolant interpolant = spline::interpolate(input);
  path::CameraPath path = testing::makePath(path::PathCurve(interpolant.curve), 49);
  for (size_t k = 0; k < input.points.size(); ++k)
    path.travel.waypoints.push_back({input.points[k], interpolant.parameters[k], std::nullopt});
  path.camera.target = path::LookTarget{
      path::PathCurve(spline::BezierCurve{{{-3.0, 5.0, 0.0}, {-3.0, 12.0, 0.0}}}), {}, {}};
  PlotCase plot(std::move(path), "waypoints.yaml", 1000, 800);
  TempFolder folder;
  writePathPlot(folder.file("wp.png"), plot.input, plot.options);
  const Picture picture = testing::readPicture(folder.file("wp.png"));
  const PathPlotLayout topLayout = pathPlotLayout(plot.input, plot.options);
  const OrthoMapping& top = topLayout.ortho[0];
  int near = 0;
  for (const glm::dvec3& p : input.points) {
    const int count = countColour(picture, top.panel, kMagenta, 40.0, top.toPixel(p), 7.0);
    EXPECT_GT(count, 15) << "waypoint " << p.x << "," << p.y;
    near += count;
  }
  EXPECT_EQ(countColour(picture, top.panel, kMagenta, 40.0), near) << "magenta only at waypoints";
  // The target's track, halfway along it.
  EXPECT_GT(countColour(picture, top.panel, kBrown, 40.0, top.toPixel({-3.0, 8.5, 0.0}), 4.0), 3);
}

}  // namespace
}  // namespace flypath::plot
