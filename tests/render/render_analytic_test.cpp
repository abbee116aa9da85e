// Geometry of the image: a sphere seen from a straight camera path covers exactly the pixels
// the pinhole model predicts, frame by frame, and a sphere on the gaze line sits at the image
// centre. The prediction is computed here from the camera frame alone (its own pinhole
// formula and ray-sphere test, in double), independently of render::PinholeCamera.

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "path/camera_path.h"
#include "path/frame_sampler.h"
#include "render/renderer.h"
#include "render_test_support.h"
#include "spline/bezier.h"

namespace flypath::render {
namespace {

using testing::text;

constexpr int kWidth = 160, kHeight = 120;
constexpr double kFovY = 40.0;

// The frames of a straight path from a to b, as flypath samples them.
std::vector<path::CameraFrame> straightPath(const glm::dvec3& a, const glm::dvec3& b, int frames) {
  path::CameraPath cameraPath{path::PathCurve(spline::BezierCurve{{a, b}}),
                              24.0,
                              frames,
                              path::Timing::ArcLength,
                              path::Easing::None,
                              {},
                              {},
                              {}};
  cameraPath.camera.fovYDegrees = kFovY;
  cameraPath.camera.worldUp = glm::dvec3(0.0, 0.0, 1.0);
  return path::samplePath(cameraPath).frames;
}

// The fraction of pixel (x, y) whose pinhole rays hit the sphere, from an n x n grid.
double predictedCoverage(const path::CameraFrame& f, const glm::dvec3& center, double radius, int x,
                         int y, int n = 8) {
  const double tanY = std::tan(0.5 * kFovY * std::numbers::pi / 180.0);
  const double tanX = tanY * kWidth / kHeight;
  int hits = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double fx = x + (i + 0.5) / n, fy = y + (j + 0.5) / n;
      const glm::dvec3 d = glm::normalize(f.gaze + (2.0 * fx / kWidth - 1.0) * tanX * f.right +
                                          (1.0 - 2.0 * fy / kHeight) * tanY * f.up);
      const glm::dvec3 oc = center - f.position;
      const double along = glm::dot(oc, d);
      const double miss2 = glm::dot(oc, oc) - along * along;
      hits += along > 0.0 && miss2 <= radius * radius;
    }
  return double(hits) / (n * n);
}

struct Moments {
  double area = 0.0, cx = 0.0, cy = 0.0;
};

template <class Coverage>
Moments moments(Coverage coverage) {
  Moments m;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const double c = coverage(x, y);
      m.area += c;
      m.cx += c * (x + 0.5);
      m.cy += c * (y + 0.5);
    }
  if (m.area > 0.0) {
    m.cx /= m.area;
    m.cy /= m.area;
  }
  return m;
}

// A transparent film: its alpha is the coverage the tests measure.
RenderOptions coverageOptions() {
  RenderOptions options;
  options.transparentBackground = true;
  return options;
}

scene::Scene sphereScene(const glm::dvec3& center, double radius) {
  scene::Scene scene = testing::emptyScene(kWidth, kHeight, 16, 0, glm::dvec3(0.1));
  scene.materials.push_back(testing::material("grey", glm::dvec3(0.5)));
  scene.objects.push_back(testing::sphereObject("ball", center, radius, 0));
  scene.lights.push_back(testing::sun({0.3, 0.2, -1.0}, 2.0, 0.5));
  return scene;
}

TEST(RenderAnalytic, SphereSilhouetteFollowsThePinholeModelAlongAStraightPath) {
  const glm::dvec3 center(0.0, 0.0, 0.0);
  const double radius = 1.0;
  // Passing the sphere on its left and slightly above, so that it drifts across the image
  // and its outline is an off-centre ellipse.
  const std::vector<path::CameraFrame> frames =
      straightPath({-2.5, -14.0, 0.6}, {-1.5, -5.0, 0.9}, 6);
  Renderer renderer(sphereScene(center, radius), coverageOptions());

  for (const path::CameraFrame& f : frames) {
    const Film film = renderer.renderFrame(f, kFovY, f.frame);
    const Moments rendered = moments([&](int x, int y) { return film.pixel(x, y)[3]; });
    std::vector<double> predicted(kWidth * kHeight);
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x)
        predicted[y * kWidth + x] = predictedCoverage(f, center, radius, x, y);
    const Moments expected = moments([&](int x, int y) { return predicted[y * kWidth + x]; });
    ASSERT_GT(expected.area, 200.0) << "the sphere must be well inside frame " << f.frame;

    // Every pixel: those a pixel or more from the outline fully covered or empty, edge pixels
    // partly (the coverage estimate has 16 samples, so it may differ by a few sixteenths).
    const auto farFromOutline = [&](int x, int y) {
      const double p = predicted[y * kWidth + x];
      if (p != 0.0 && p != 1.0) return false;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int nx = std::clamp(x + dx, 0, kWidth - 1), ny = std::clamp(y + dy, 0, kHeight - 1);
          if (predicted[ny * kWidth + nx] != p) return false;
        }
      return true;
    };
    int wrong = 0;
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x) {
        const double p = predicted[y * kWidth + x], a = film.pixel(x, y)[3];
        const bool interior = farFromOutline(x, y);
        if (interior ? std::abs(a - p) > 0.07 : std::abs(a - p) > 0.5) {
          ++wrong;
          ADD_FAILURE() << "frame " << f.frame << " pixel (" << x << ", " << y << "): alpha " << a
                        << ", predicted coverage " << p;
        }
        if (wrong > 10) return;
      }
    // Position and size: the centroid within a tenth of a pixel, the area within 1 %.
    EXPECT_NEAR(rendered.cx, expected.cx, 0.1) << "frame " << f.frame << " " << text(f.position);
    EXPECT_NEAR(rendered.cy, expected.cy, 0.1) << "frame " << f.frame;
    EXPECT_NEAR(rendered.area, expected.area, 0.01 * expected.area) << "frame " << f.frame;
  }
}

TEST(RenderAnalytic, SphereOnTheGazeLineSitsAtTheImageCentre) {
  // A straight path toward the sphere: the gaze line passes through its centre in every
  // frame, so its image is a disc centred on the image while it grows.
  const glm::dvec3 a(-6.0, -9.0, 2.0), b(-2.0, -3.0, 0.5);
  const glm::dvec3 center = a + 1.6 * (b - a);
  const std::vector<path::CameraFrame> frames = straightPath(a, b, 5);
  RenderOptions options = coverageOptions();
  options.samplesPerPixel = 64;  // edge coverage to a few per cent, for the area check
  Renderer renderer(sphereScene(center, 0.5), options);
  for (const path::CameraFrame& f : frames) {
    const Film film = renderer.renderFrame(f, kFovY, f.frame);
    const Moments m = moments([&](int x, int y) { return film.pixel(x, y)[3]; });
    ASSERT_GT(m.area, 50.0) << "frame " << f.frame;
    EXPECT_NEAR(m.cx, 0.5 * kWidth, 0.05) << "frame " << f.frame;
    EXPECT_NEAR(m.cy, 0.5 * kHeight, 0.05) << "frame " << f.frame;
    // A disc: its area is pi r'^2 with tan(r' angle) from the sphere's angular radius.
    const double distance = glm::length(center - f.position);
    const double angularRadius = std::asin(0.5 / distance);
    const double pixelsPerTan = 0.5 * kHeight / std::tan(0.5 * kFovY * std::numbers::pi / 180.0);
    const double discRadius = std::tan(angularRadius) * pixelsPerTan;
    EXPECT_NEAR(m.area, std::numbers::pi * discRadius * discRadius, 0.01 * m.area)
        << "frame " << f.frame;
  }
}

TEST(RenderAnalytic, ImageXIsRightAndYIsDown) {
  const path::CameraFrame f = testing::lookAt({0, -10, 0}, {0, 0, 0});  // right = +x, up = +z
  for (const auto& [offset, right, down] : {std::tuple{glm::dvec3(2, 0, 0), 1, 0},
                                            {glm::dvec3(-2, 0, 0), -1, 0},
                                            {glm::dvec3(0, 0, 1.5), 0, -1},
                                            {glm::dvec3(0, 0, -1.5), 0, 1}}) {
    Renderer renderer(sphereScene(offset, 0.4), coverageOptions());
    const Film film = renderer.renderFrame(f, kFovY, 0);
    const Moments m = moments([&](int x, int y) { return film.pixel(x, y)[3]; });
    ASSERT_GT(m.area, 10.0);
    if (right != 0) {
      EXPECT_EQ(m.cx > 0.5 * kWidth, right > 0) << text(offset);
      EXPECT_GT(std::abs(m.cx - 0.5 * kWidth), 10.0) << text(offset);
    }
    if (down != 0) {
      EXPECT_EQ(m.cy > 0.5 * kHeight, down > 0) << text(offset);
      EXPECT_GT(std::abs(m.cy - 0.5 * kHeight), 10.0) << text(offset);
    }
  }
}

TEST(RenderAnalytic, TessellatedSphereStaysWithinItsDeviation) {
  // The same sphere traced exactly and as a fine tessellation covers the same pixels up to
  // the tessellation's deviation (here well under a tenth of a pixel).
  const path::CameraFrame f = testing::lookAt({0.3, -6, 0.2}, {0, 0, 0});
  scene::Scene scene = sphereScene({0, 0, 0}, 1.0);
  scene.objects[0].mesh = testing::uvSphere({0, 0, 0}, 1.0, 128, 256);
  const Film exact = Renderer(scene, coverageOptions()).renderFrame(f, kFovY, 0);
  RenderOptions meshOptions = coverageOptions();
  meshOptions.exactSpheres = false;
  const Film mesh = Renderer(scene, meshOptions).renderFrame(f, kFovY, 0);
  const Moments a = moments([&](int x, int y) { return exact.pixel(x, y)[3]; });
  const Moments b = moments([&](int x, int y) { return mesh.pixel(x, y)[3]; });
  EXPECT_NEAR(a.area, b.area, 0.005 * a.area);
  EXPECT_NEAR(a.cx, b.cx, 0.05);
  EXPECT_NEAR(a.cy, b.cy, 0.05);
}

}  // namespace
}  // namespace flypath::render
