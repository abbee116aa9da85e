// render::PinholeCamera: the pinhole model at the path's position, image x right and y down,
// and project() as the exact inverse of direction().

#include "render/pinhole_camera.h"

#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "core/error.h"
#include "render_test_support.h"

namespace flypath::render {
namespace {

using testing::lookAt;
using testing::text;

TEST(PinholeCamera, CentreOfTheFilmLooksAlongTheGaze) {
  const path::CameraFrame frame = lookAt({1, 2, 3}, {4, -2, 5});
  const PinholeCamera camera(frame, 50.0, 640, 480);
  const glm::dvec3 d = camera.direction(320.0, 240.0);
  EXPECT_NEAR(glm::length(d - frame.gaze), 0.0, 1e-12) << text(d) << " vs " << text(frame.gaze);
}

TEST(PinholeCamera, ImageXRunsRightAndYRunsDown) {
  const path::CameraFrame frame = lookAt({0, 0, 0}, {1, 0, 0});  // right = -y, up = +z
  const PinholeCamera camera(frame, 60.0, 200, 100);
  const glm::dvec3 topLeft = camera.direction(0.0, 0.0);
  EXPECT_GT(glm::dot(topLeft, frame.up), 0.0);
  EXPECT_LT(glm::dot(topLeft, frame.right), 0.0);
  const glm::dvec3 bottomRight = camera.direction(200.0, 100.0);
  EXPECT_LT(glm::dot(bottomRight, frame.up), 0.0);
  EXPECT_GT(glm::dot(bottomRight, frame.right), 0.0);
}

TEST(PinholeCamera, VerticalFieldOfViewSpansTheImageHeight) {
  for (double fov : {10.0, 45.0, 90.0, 150.0}) {
    const path::CameraFrame frame = lookAt({0, 0, 0}, {0, 1, 0});
    const PinholeCamera camera(frame, fov, 300, 100);
    const glm::dvec3 top = camera.direction(150.0, 0.0);
    const glm::dvec3 bottom = camera.direction(150.0, 100.0);
    const double angle = std::acos(glm::dot(top, bottom)) * 180.0 / std::numbers::pi;
    EXPECT_NEAR(angle, fov, 1e-9) << "fov=" << fov;
    // Square pixels: the horizontal half-extent is aspect times the vertical one (tangents).
    const glm::dvec3 right = camera.direction(300.0, 50.0);
    const double tanX = glm::dot(right, frame.right) / glm::dot(right, frame.gaze);
    EXPECT_NEAR(tanX, 3.0 * std::tan(0.5 * fov * std::numbers::pi / 180.0), 1e-9);
  }
}

TEST(PinholeCamera, ProjectInvertsDirection) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 1000; ++i) {
    const glm::dvec3 position(u(rng) * 10 - 5, u(rng) * 10 - 5, u(rng) * 10 - 5);
    const glm::dvec3 target(u(rng) * 10 - 5, u(rng) * 10 - 5, u(rng) * 10 - 5);
    if (glm::length(target - position) < 0.1) continue;
    const path::CameraFrame frame = lookAt(position, target, {0, 1, 0});
    if (!std::isfinite(frame.right.x)) continue;
    const PinholeCamera camera(frame, 20.0 + 100.0 * u(rng), 1280, 720);
    const double fx = u(rng) * 1280, fy = u(rng) * 720, depth = 0.1 + 100.0 * u(rng);
    const auto film = camera.project(position + depth * camera.direction(fx, fy));
    ASSERT_TRUE(film.has_value());
    EXPECT_NEAR(film->x, fx, 1e-7) << "i=" << i;
    EXPECT_NEAR(film->y, fy, 1e-7) << "i=" << i;
  }
}

TEST(PinholeCamera, PointsBehindTheCameraDoNotProject) {
  const path::CameraFrame frame = lookAt({0, 0, 0}, {1, 0, 0});
  const PinholeCamera camera(frame, 45.0, 64, 64);
  EXPECT_FALSE(camera.project({-1, 0.2, 0.1}).has_value());
  EXPECT_FALSE(camera.project({0, 1, 0}).has_value());
}

TEST(PinholeCamera, RayBasisMatchesDirection) {
  const path::CameraFrame frame = lookAt({3, 1, 2}, {-1, 4, 0});
  const PinholeCamera camera(frame, 45.0, 1280, 720);
  const PinholeCamera::RayBasis basis = camera.rayBasis();
  for (const auto& [fx, fy] : {std::pair{0.5, 0.5}, {640.0, 360.0}, {1279.5, 719.5}}) {
    const glm::dvec3 fromBasis = glm::normalize(
        glm::dvec3(basis.topLeft + float(fx) * basis.stepX + float(fy) * basis.stepY));
    EXPECT_NEAR(glm::length(fromBasis - camera.direction(fx, fy)), 0.0, 1e-6)
        << "fx=" << fx << " fy=" << fy;
  }
}

TEST(PinholeCamera, RejectsBadFieldsOfViewAndDegenerateFrames) {
  const path::CameraFrame frame = lookAt({0, 0, 0}, {1, 0, 0});
  EXPECT_THROW(PinholeCamera(frame, 0.0, 10, 10), Error);
  EXPECT_THROW(PinholeCamera(frame, 180.0, 10, 10), Error);
  EXPECT_THROW(PinholeCamera(frame, 45.0, 0, 10), Error);
  path::CameraFrame parallel = frame;
  parallel.up = parallel.gaze;
  try {
    PinholeCamera(parallel, 45.0, 10, 10);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "camera: error: frame 0 has an up vector parallel to the gaze; they must differ");
  }
}

}  // namespace
}  // namespace flypath::render
