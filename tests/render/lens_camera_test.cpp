// Depth of field and camera motion blur, measured on the rendered film against closed forms.
//
// Measurements use the film's alpha on a transparent background: the fraction of a pixel's
// camera rays that hit the sphere. A thin lens spreads the sphere's image (a disc of radius
// rho) over a blur disc of radius R, and a moving camera over a streak of length L; second
// moments add under that convolution, so R^2 = 2 (E[r^2] - E0[r^2]) against the pinhole image
// (E0[r^2] = rho^2 / 2) and L^2 = 12 (var x - var y) (a box of length L along x; the disc's
// variance is the same along x and y).

#include "render/lens_camera.h"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "path/camera_path.h"
#include "path/path_cameras.h"
#include "render/renderer.h"
#include "render_test_support.h"
#include "spline/bezier.h"

namespace flypath::render {
namespace {

using testing::text;

constexpr int kSize = 160;
constexpr double kFovY = 20.0;

double tanHalfFov() {
  return std::tan(0.5 * kFovY * std::numbers::pi / 180.0);
}

// A sphere seen on a transparent film, so alpha is its coverage.
scene::Scene sphereScene(const glm::dvec3& center, double radius, int spp) {
  scene::Scene scene = testing::emptyScene(kSize, kSize, spp, 0);
  scene.materials.push_back(testing::material("grey", glm::dvec3(0.5)));
  scene.objects.push_back(testing::sphereObject("ball", center, radius, 0));
  return scene;
}

RenderOptions coverageOptions(int threads = 2) {
  RenderOptions options;
  options.transparentBackground = true;
  options.threads = threads;
  return options;
}

// Alpha-weighted moments of the film: centroid, E[r^2] about it, variances along x and y.
struct Moments {
  double area = 0.0, cx = 0.0, cy = 0.0, varX = 0.0, varY = 0.0;
  double r2() const { return varX + varY; }
};
Moments moments(const Film& film) {
  Moments m;
  double sx = 0.0, sy = 0.0, sxx = 0.0, syy = 0.0;
  for (int y = 0; y < film.height; ++y)
    for (int x = 0; x < film.width; ++x) {
      const double a = film.pixel(x, y)[3];
      const double px = x + 0.5, py = y + 0.5;
      m.area += a;
      sx += a * px;
      sy += a * py;
      sxx += a * px * px;
      syy += a * py * py;
    }
  m.cx = sx / m.area;
  m.cy = sy / m.area;
  m.varX = sxx / m.area - m.cx * m.cx;
  m.varY = syy / m.area - m.cy * m.cy;
  return m;
}

// The thin lens's blur disc diameter in pixels for depth d, focus f, aperture a.
double blurDiscPixels(double aperture, double depth, double focus) {
  const double diameterOnFocusPlane = 2.0 * aperture * std::abs(depth - focus) / depth;
  const double pixelOnFocusPlane = focus * 2.0 * tanHalfFov() / kSize;
  return diameterOnFocusPlane / pixelOnFocusPlane;
}

path::CameraFrame camera(double aperture, double focus) {
  path::CameraFrame frame = testing::lookAt({0, 0, 0}, {0, 1, 0});
  frame.fovYDegrees = kFovY;
  frame.apertureRadius = aperture;
  frame.focusDistance = focus;
  return frame;
}

// The blur disc's radius in pixels: from the lens render against the pinhole render.
double measuredBlurRadius(Renderer& renderer, double aperture, double focus) {
  const Moments pinhole = moments(renderer.renderFrame(camera(0.0, 0.0), kFovY, 0));
  const Moments lens = moments(renderer.renderFrame(camera(aperture, focus), kFovY, 0));
  EXPECT_NEAR(lens.area, pinhole.area, 0.01 * pinhole.area) << "the lens must keep the light";
  EXPECT_NEAR(lens.cx, pinhole.cx, 0.1);
  EXPECT_NEAR(lens.cy, pinhole.cy, 0.1);
  return std::sqrt(std::max(0.0, 2.0 * (lens.r2() - pinhole.r2())));
}

TEST(ThinLens, BlurDiscBehindTheFocusPlaneMatchesTheFormula) {
  // Depth 10, focus 5, aperture 0.2: a disc of 2 * 0.2 * 5 / 10 = 0.2 units on the focus plane.
  Renderer renderer(sphereScene({0, 10, 0}, 0.25, 128), coverageOptions());
  const double expected = 0.5 * blurDiscPixels(0.2, 10.0, 5.0);
  const double measured = measuredBlurRadius(renderer, 0.2, 5.0);
  std::printf("blur disc radius behind the focus plane: %.3f px, formula %.3f px\n", measured,
              expected);
  EXPECT_NEAR(measured, expected, 0.02 * expected);
  EXPECT_GT(expected, 8.0);
}

TEST(ThinLens, BlurDiscInFrontOfTheFocusPlaneMatchesTheFormula) {
  // Depth 2.5, focus 5, aperture 0.2: 2 * 0.2 * 2.5 / 2.5 = 0.4 units on the focus plane.
  Renderer renderer(sphereScene({0, 2.5, 0}, 0.0625, 128), coverageOptions());
  const double expected = 0.5 * blurDiscPixels(0.2, 2.5, 5.0);
  const double measured = measuredBlurRadius(renderer, 0.2, 5.0);
  std::printf("blur disc radius in front of the focus plane: %.3f px, formula %.3f px\n", measured,
              expected);
  EXPECT_NEAR(measured, expected, 0.02 * expected);
  EXPECT_GT(expected, 15.0);
}

TEST(ThinLens, TheFocusPlaneStaysSharp) {
  Renderer renderer(sphereScene({0, 10, 0}, 0.25, 64), coverageOptions());
  EXPECT_LT(measuredBlurRadius(renderer, 0.2, 10.0), 1.0);
}

TEST(ThinLens, ApertureZeroIsThePinholeBitForBit) {
  Renderer renderer(sphereScene({0, 10, 0}, 0.25, 8), coverageOptions());
  path::CameraFrame pinhole = camera(0.0, 0.0);
  path::CameraFrame closedLens = camera(0.0, 7.0);
  EXPECT_TRUE(testing::identical(renderer.renderFrame(pinhole, kFovY, 3),
                                 renderer.renderFrame(closedLens, kFovY, 3)));
}

// A path 0.02 long along +y (looking along it) over 2 s, with focus keys 5 -> 10.
path::CameraPath focusPullPath() {
  path::CameraPath cameraPath{
      path::PathCurve(spline::BezierCurve{{{0.0, -0.01, 0.0}, {0.0, 0.01, 0.0}}}),
      24.0,
      49,
      path::Timing::ArcLength,
      path::Easing::None,
      {},
      {},
      {}};
  cameraPath.camera.fovYDegrees = kFovY;
  cameraPath.camera.apertureRadius = 0.2;
  cameraPath.camera.focusDistance = path::Track({{0.0, 5.0}, {2.0, 10.0, path::KeyEase::Linear}});
  return cameraPath;
}

TEST(ThinLens, FocusKeysAreHonouredFrameByFrame) {
  const path::CameraPath cameraPath = focusPullPath();
  const path::PathCameras cameras(cameraPath);
  Renderer renderer(sphereScene({0, 10, 0}, 0.25, 128), coverageOptions());
  const Moments pinhole = moments(renderer.renderFrame(camera(0.0, 0.0), kFovY, 0));
  for (const int f : {0, 24, 48}) {
    const path::CameraFrame& frame = cameras.sampled().frames[std::size_t(f)];
    EXPECT_DOUBLE_EQ(frame.focusDistance, 5.0 + 5.0 * f / 48.0);
    Film film;
    renderer.renderFrame(cameras.shutterCameras(f, 0.0, kShutterInstants), f, film);
    const Moments lens = moments(film);
    const double measured = std::sqrt(std::max(0.0, 2.0 * (lens.r2() - pinhole.r2())));
    const double depth = 10.0 - frame.position.y;
    const double expected = 0.5 * blurDiscPixels(0.2, depth, frame.focusDistance);
    EXPECT_NEAR(measured, expected, std::max(0.02 * expected, 1.0))
        << "frame " << f << " focus " << frame.focusDistance;
  }
}

// A camera flying along +x at `speed` units per second for 1 s, its gaze held on +y by a
// target moving beside it (so the view only translates).
path::CameraPath sidewaysPath(double speed) {
  const double h = 0.5 * speed;
  path::CameraPath cameraPath{path::PathCurve(spline::BezierCurve{{{-h, 0.0, 0.0}, {h, 0.0, 0.0}}}),
                              24.0,
                              25,
                              path::Timing::ArcLength,
                              path::Easing::None,
                              {},
                              {},
                              {}};
  cameraPath.camera.fovYDegrees = kFovY;
  cameraPath.camera.target = path::LookTarget{
      path::PathCurve(spline::BezierCurve{{{-h, 10.0, 0.0}, {h, 10.0, 0.0}}}), {}, {}};
  return cameraPath;
}

TEST(MotionBlur, StreakOfASmallSphereIsTheCameraMotionOverTheShutter) {
  const double speed = 24.0, shutter = 0.5, depth = 10.0;
  const path::CameraPath cameraPath = sidewaysPath(speed);
  const path::PathCameras cameras(cameraPath);
  Renderer renderer(sphereScene({0, depth, 0}, 0.1, 64), coverageOptions());
  Film film;
  renderer.renderFrame(cameras.shutterCameras(12, shutter, kShutterInstants), 12, film);
  const Moments streak = moments(film);
  // The camera moves speed * shutter / fps during the exposure; a pixel at the sphere's
  // depth is depth * 2 tan(fovY / 2) / height wide.
  const double expected = speed * shutter / 24.0 / (depth * 2.0 * tanHalfFov() / kSize);
  const double measured = std::sqrt(12.0 * (streak.varX - streak.varY));
  std::printf("motion blur streak: %.3f px, camera motion over the shutter %.3f px\n", measured,
              expected);
  EXPECT_NEAR(measured, expected, 0.05 * expected) << "expected " << expected << " px";
  EXPECT_NEAR(measured, expected, 0.02 * expected) << "(tighter than the issue's 5 %)";
  EXPECT_NEAR(streak.cx, 0.5 * kSize, 0.2);
  EXPECT_NEAR(streak.cy, 0.5 * kSize, 0.2);
  EXPECT_GT(expected, 20.0);
  // The gaze stayed +y over the shutter: the streak is horizontal (no vertical spread).
  const Moments still = moments(renderer.renderFrame(cameras.sampled().frames[12], kFovY, 12));
  EXPECT_NEAR(streak.varY, still.varY, 0.05 * still.varY);
}

TEST(MotionBlur, ShutterZeroIsTheFrameBitForBit) {
  const path::CameraPath cameraPath = sidewaysPath(24.0);
  const path::PathCameras cameras(cameraPath);
  Renderer renderer(sphereScene({0, 10, 0}, 0.1, 4), coverageOptions());
  const path::CameraFrame& frame = cameras.sampled().frames[7];
  Film closed;
  renderer.renderFrame(cameras.shutterCameras(7, 0.0, kShutterInstants), 7, closed);
  EXPECT_TRUE(testing::identical(closed, renderer.renderFrame(frame, frame.fovYDegrees, 7)));
}

TEST(MotionBlur, DepthOfFieldAndBlurAreTheSameWhateverTheThreads) {
  path::CameraPath cameraPath = sidewaysPath(24.0);
  cameraPath.camera.apertureRadius = 0.3;
  const path::PathCameras cameras(cameraPath);
  scene::Scene scene = sphereScene({0, 10, 0}, 0.1, 4);
  scene.objects.push_back(testing::sphereObject("near", {0.5, 4, 0.2}, 0.3, 0));
  Film one, two;
  Renderer single(scene, coverageOptions(1));
  Renderer dual(scene, coverageOptions(2));
  single.renderFrame(cameras.shutterCameras(5, 0.75, kShutterInstants), 5, one);
  dual.renderFrame(cameras.shutterCameras(5, 0.75, kShutterInstants), 5, two);
  EXPECT_TRUE(testing::identical(one, two));
}

}  // namespace
}  // namespace flypath::render
