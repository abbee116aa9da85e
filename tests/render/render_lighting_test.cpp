// Lighting against closed forms: a Lambertian plane under a sun, a point light and a polygonal
// area light (Lambert's polygon formula), with light sampling alone and with MIS; white
// furnaces (a white object under a uniform white sky must vanish into it) for exact and
// tessellated, convex and concave, matte, glossy and metal objects.

#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

#include <gtest/gtest.h>

#include "render/renderer.h"
#include "render_test_support.h"

namespace flypath::render {
namespace {

using testing::text;

constexpr double kPi = std::numbers::pi;

// The film point's ray in the test's own pinhole model.
glm::dvec3 pixelRay(const path::CameraFrame& f, double fovY, int width, int height, double fx,
                    double fy) {
  const double tanY = std::tan(0.5 * fovY * kPi / 180.0);
  const double tanX = tanY * width / height;
  return glm::normalize(f.gaze + (2.0 * fx / width - 1.0) * tanX * f.right +
                        (1.0 - 2.0 * fy / height) * tanY * f.up);
}

// Where the ray from the camera through the centre of pixel (x, y) meets the plane z = 0, or
// nothing when it does not go down.
std::optional<glm::dvec3> groundPoint(const path::CameraFrame& f, double fovY, int width,
                                      int height, int x, int y) {
  const glm::dvec3 d = pixelRay(f, fovY, width, height, x + 0.5, y + 0.5);
  if (!(d.z < 0.0)) return std::nullopt;
  return f.position + (-f.position.z / d.z) * d;
}

scene::Scene groundScene(const glm::dvec3& albedo, int spp, int maxBounces) {
  scene::Scene scene = testing::emptyScene(64, 48, spp, maxBounces);
  scene.materials.push_back(testing::material("ground", albedo, 1.0, 0.0));
  scene.objects.push_back(
      testing::meshObject("ground", testing::quad({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 40.0), 0));
  return scene;
}

TEST(RenderLighting, LambertianPlaneUnderASunMatchesTheClosedForm) {
  // L = albedo cos(theta) E / pi, for a hard sun and a soft one (the disc is wholly above
  // the horizon, so its mean cosine is the cosine of its centre).
  const glm::dvec3 albedo(0.7, 0.45, 0.2);
  const double irradiance = 3.0;
  for (double angle : {0.0, 0.5, 5.0})
    for (double thetaDegrees : {0.0, 35.0, 70.0})
      for (int maxBounces : {0, 2}) {
        const double theta = thetaDegrees * kPi / 180.0;
        scene::Scene scene = groundScene(albedo, 8, maxBounces);
        scene.lights.push_back(testing::sun(
            {std::sin(theta), 0.3 * std::sin(theta), -std::cos(theta)}, irradiance, angle));
        const double cosTheta =
            std::cos(theta) /
            glm::length(glm::dvec3(std::sin(theta), 0.3 * std::sin(theta), -std::cos(theta)));
        const path::CameraFrame f = testing::lookAt({1, -3, 4}, {0, 0, 0});
        const Film film = Renderer(scene, RenderOptions{}).renderFrame(f, 50.0, 0);
        // The soft sun's noise: over a disc of half-angle a the cosine varies by about
        // tan(theta) a / 2 + a^2 / 4 (relative), over 8 samples per pixel and 3072 pixels.
        const double halfAngle = 0.5 * angle * kPi / 180.0;
        const double noise =
            (std::tan(theta) * 0.5 * halfAngle + 0.25 * halfAngle * halfAngle) / std::sqrt(8.0);
        for (int c = 0; c < 3; ++c) {
          const double expected = albedo[c] * cosTheta * irradiance / kPi;
          const double mean = testing::meanChannel(film, c, 0, 0, 64, 48);
          EXPECT_NEAR(mean, expected, (1e-4 + 5.0 * noise / std::sqrt(3072.0)) * expected + 1e-6)
              << "angle=" << angle << " theta=" << thetaDegrees << " bounces=" << maxBounces
              << " c=" << c;
          // Every pixel, not just the mean: the sun reaches every point of the plane.
          for (int y = 0; y < 48; y += 7)
            for (int x = 0; x < 64; x += 9)
              EXPECT_NEAR(film.pixel(x, y)[c], expected, (1e-4 + 5.0 * noise) * expected + 1e-6)
                  << "pixel (" << x << ", " << y << ") angle=" << angle;
        }
      }
}

TEST(RenderLighting, LambertianPlaneUnderAPointLightMatchesTheClosedForm) {
  // L = albedo I cos(theta) / (pi d^2), pixel by pixel.
  const glm::dvec3 albedo(0.5, 0.5, 0.5);
  const glm::dvec3 light(0.5, -0.3, 2.0);
  const double intensity = 10.0;
  scene::Scene scene = groundScene(albedo, 64, 1);
  scene.lights.push_back(testing::pointLight(light, intensity));
  const path::CameraFrame f = testing::lookAt({0, -4, 3}, {0, 0, 0});
  const double fov = 30.0;
  const Film film = Renderer(scene, RenderOptions{}).renderFrame(f, fov, 0);
  double sumRendered = 0.0, sumExpected = 0.0;
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 64; ++x) {
      // The pixel's mean over a 4x4 grid of film points (the renderer jitters within it).
      double expected = 0.0;
      for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) {
          const glm::dvec3 d = pixelRay(f, fov, 64, 48, x + (i + 0.5) / 4.0, y + (j + 0.5) / 4.0);
          const glm::dvec3 p = f.position + (-f.position.z / d.z) * d;
          const glm::dvec3 toLight = light - p;
          const double d2 = glm::dot(toLight, toLight);
          expected += albedo.x * intensity * (toLight.z / std::sqrt(d2)) / (kPi * d2) / 16.0;
        }
      // Jittered samples and the grid estimate the pixel's mean differently, by a fraction of
      // the light's variation across the pixel.
      EXPECT_NEAR(film.pixel(x, y)[0], expected, 0.03 * expected) << "pixel " << x << "," << y;
      sumRendered += film.pixel(x, y)[0];
      sumExpected += expected;
    }
  EXPECT_NEAR(sumRendered, sumExpected, 2e-3 * sumExpected);
}

// Irradiance at p (normal +z) from a polygon of uniform radiance L (Lambert 1760):
// E = L / 2 sum_i angle(v_i, v_i+1) (n . unit((v_i - p) x (v_i+1 - p))).
double polygonIrradiance(const std::vector<glm::dvec3>& polygon, const glm::dvec3& p, double L) {
  double sum = 0.0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const glm::dvec3 a = glm::normalize(polygon[i] - p);
    const glm::dvec3 b = glm::normalize(polygon[(i + 1) % polygon.size()] - p);
    const glm::dvec3 c = glm::cross(a, b);
    sum += std::atan2(glm::length(c), glm::dot(a, b)) * glm::normalize(c).z;
  }
  return 0.5 * L * std::abs(sum);
}

TEST(RenderLighting, PlaneUnderAPolygonalAreaLightMatchesLambertsFormula) {
  // A hexagonal light facing down, black itself, over a white-ish plane; seen from the side
  // below the light. max_bounces 0 samples the light alone; 1 adds BSDF rays that find it,
  // weighted by MIS: both must give Lambert's irradiance.
  const double height = 1.5, radius = 0.8, emission = 4.0, albedo = 0.6;
  std::vector<glm::dvec3> polygon;
  geometry::TriangleMesh light;
  light.positions.push_back({0, 0, height});
  for (int k = 0; k < 6; ++k) {
    const double phi = 2.0 * kPi * k / 6;
    polygon.push_back({radius * std::cos(phi), radius * std::sin(phi), height});
    light.positions.push_back(polygon.back());
  }
  for (unsigned k = 0; k < 6; ++k) light.triangles.push_back({0, 1 + k, 1 + (k + 1) % 6});

  const path::CameraFrame f = testing::lookAt({0, -3.5, 1.0}, {0, 0, 0});
  const double fov = 40.0;
  for (int maxBounces : {0, 1}) {
    scene::Scene scene = groundScene(glm::dvec3(albedo), 256, maxBounces);
    scene.materials.push_back(
        testing::material("light", glm::dvec3(0.0), 1.0, 0.0, glm::dvec3(emission)));
    scene.objects.push_back(testing::meshObject("light", light, 1));
    const Film film = Renderer(scene, RenderOptions{}).renderFrame(f, fov, 0);
    double rendered = 0.0, expected = 0.0;
    int pixels = 0;
    for (int y = 0; y < 48; ++y)
      for (int x = 0; x < 64; ++x) {
        // The camera is below the light, so no pixel ray toward the ground passes it.
        const std::optional<glm::dvec3> p = groundPoint(f, fov, 64, 48, x, y);
        if (!p || glm::length(*p) > 1.2) continue;
        rendered += film.pixel(x, y)[0];
        expected += albedo / kPi * polygonIrradiance(polygon, *p, emission);
        ++pixels;
      }
    ASSERT_GT(pixels, 200);
    EXPECT_NEAR(rendered / pixels, expected / pixels, 0.01 * expected / pixels)
        << "max_bounces=" << maxBounces;
  }
}

TEST(RenderLighting, PlaneUnderAnEmissiveSphereMatchesTheClosedForm) {
  // A sphere of radiance L and radius R whose centre is at distance d and angle theta from the
  // normal gives E = pi L (R / d)^2 cos(theta), wherever it is wholly above the horizon. The
  // exact sphere is sampled within its cone; with max_bounces 1, MIS against BSDF rays.
  const double radius = 0.5, emission = 3.0, albedo = 0.5;
  const glm::dvec3 center(0.3, 0.2, 1.6);
  const path::CameraFrame f = testing::lookAt({0, -3.5, 1.0}, {0, 0, 0});
  const double fov = 40.0;
  for (int maxBounces : {0, 1}) {
    scene::Scene scene = groundScene(glm::dvec3(albedo), 64, maxBounces);
    scene.materials.push_back(
        testing::material("lamp", glm::dvec3(0.0), 1.0, 0.0, glm::dvec3(emission)));
    scene.objects.push_back(testing::sphereObject("lamp", center, radius, 1));
    const Film film = Renderer(scene, RenderOptions{}).renderFrame(f, fov, 0);
    double rendered = 0.0, expected = 0.0;
    int pixels = 0;
    for (int y = 0; y < 48; ++y)
      for (int x = 0; x < 64; ++x) {
        const std::optional<glm::dvec3> p = groundPoint(f, fov, 64, 48, x, y);
        if (!p || glm::length(*p) > 1.5) continue;
        const glm::dvec3 toCenter = center - *p;
        const double d = glm::length(toCenter);
        rendered += film.pixel(x, y)[0];
        expected += albedo / kPi * kPi * emission * (radius / d) * (radius / d) * toCenter.z / d;
        ++pixels;
      }
    ASSERT_GT(pixels, 200);
    EXPECT_NEAR(rendered / pixels, expected / pixels, 0.01 * expected / pixels)
        << "max_bounces=" << maxBounces;
  }
}

TEST(RenderLighting, MultipleImportanceSamplingKeepsTheExpectation) {
  // Glossy planes under a soft sun and under an area light: light sampling alone
  // (max_bounces 0) and light plus BSDF sampling weighted by MIS (max_bounces 1, nothing
  // else to hit) are two estimators of the same direct light and must agree. (Light sampling
  // alone is noisy for sharp highlights, hence the moderate roughness and 256 samples.)
  const path::CameraFrame f = testing::lookAt({0, -3, 1.2}, {0, 0, 0});
  for (const auto& [roughness, metallic] : {std::pair{0.15, 1.0}, {0.3, 0.0}, {0.25, 0.5}}) {
    for (bool areaLight : {false, true}) {
      double means[2];
      for (int maxBounces : {0, 1}) {
        scene::Scene scene = groundScene(glm::dvec3(0.8), 256, maxBounces);
        scene.materials[0] = testing::material("glossy", {0.9, 0.8, 0.7}, roughness, metallic);
        if (areaLight) {
          scene.materials.push_back(
              testing::material("light", glm::dvec3(0.0), 1.0, 0.0, glm::dvec3(20.0)));
          scene.objects.push_back(testing::meshObject(
              "panel", testing::quad({0, 3, 1.5}, {1, 0, 0}, {0, 0.6, -0.8}, 0.6), 1));
        } else {
          scene.lights.push_back(testing::sun({0, -0.9, -0.45}, 2.0, 3.0));
        }
        const Film film = Renderer(scene, RenderOptions{}).renderFrame(f, 50.0, 0);
        means[maxBounces] = testing::meanChannel(film, 1, 0, 0, 64, 48);
      }
      EXPECT_GT(means[0], 1e-3);
      EXPECT_NEAR(means[1], means[0], 0.03 * means[0])
          << "roughness=" << roughness << " metallic=" << metallic << " area=" << areaLight;
    }
  }
}

TEST(RenderLighting, EmissionSeenDirectlyIsTheEmittedRadiance) {
  scene::Scene scene = testing::emptyScene(32, 32, 4, 2);
  scene.materials.push_back(
      testing::material("lamp", glm::dvec3(0.0), 1.0, 0.0, glm::dvec3(1.5, 2.5, 3.5)));
  scene.objects.push_back(testing::sphereObject("lamp", {0, 0, 0}, 1.0, 0));
  const Film film =
      Renderer(scene, RenderOptions{}).renderFrame(testing::lookAt({0, -5, 0}, {0, 0, 0}), 30.0, 0);
  const float* centre = film.pixel(16, 16);
  EXPECT_FLOAT_EQ(centre[0], 1.5f);
  EXPECT_FLOAT_EQ(centre[1], 2.5f);
  EXPECT_FLOAT_EQ(centre[2], 3.5f);
  EXPECT_FLOAT_EQ(centre[3], 1.0f);
}

// Mean radiance and the range over the pixels the object covers fully.
struct FurnaceResult {
  double mean = 0.0, lowest = 1e30, highest = -1e30;
  int pixels = 0;
};

FurnaceResult furnace(scene::SceneObject object, const scene::Material& material,
                      const path::CameraFrame& f, int spp, int maxBounces = 16,
                      bool exactSpheres = true) {
  scene::Scene scene = testing::emptyScene(48, 48, spp, maxBounces, glm::dvec3(1.0));
  scene.materials.push_back(material);
  object.material = 0;
  scene.objects.push_back(std::move(object));
  RenderOptions options;
  options.exactSpheres = exactSpheres;
  options.transparentBackground = true;  // alpha tells which pixels the object covers
  const Film film = Renderer(scene, options).renderFrame(f, 40.0, 0);
  FurnaceResult r;
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 48; ++x) {
      const float* p = film.pixel(x, y);
      if (p[3] < 1.0f) continue;
      r.mean += p[0];
      r.lowest = std::min(r.lowest, double(p[0]));
      r.highest = std::max(r.highest, double(p[0]));
      ++r.pixels;
    }
  r.mean /= std::max(1, r.pixels);
  return r;
}

TEST(RenderLighting, WhiteFurnaceLambertianSphereVanishesExactly) {
  // Cosine sampling of a white Lambertian surface keeps the throughput at exactly 1 and a
  // convex sphere is left after one bounce: every sample returns the background, 1.
  const path::CameraFrame f = testing::lookAt({0, -4, 1}, {0, 0, 0});
  const FurnaceResult r = furnace(testing::sphereObject("ball", {0, 0, 0}, 1.0, 0),
                                  testing::material("white", glm::dvec3(1.0)), f, 4);
  ASSERT_GT(r.pixels, 300);
  EXPECT_NEAR(r.lowest, 1.0, 1e-5);
  EXPECT_NEAR(r.highest, 1.0, 1e-5);
}

TEST(RenderLighting, WhiteFurnaceGlossyAndMetalSpheresConvergeToTheBackground) {
  const path::CameraFrame f = testing::lookAt({0, -4, 1}, {0, 0, 0});
  for (const auto& [roughness, metallic] :
       {std::pair{0.3, 0.0}, {0.05, 0.0}, {0.6, 0.5}, {0.4, 1.0}, {0.9, 1.0}}) {
    const FurnaceResult r =
        furnace(testing::sphereObject("ball", {0, 0, 0}, 1.0, 0),
                testing::material("white", glm::dvec3(1.0), roughness, metallic), f, 64);
    ASSERT_GT(r.pixels, 300);
    EXPECT_NEAR(r.mean, 1.0, 0.015) << "roughness=" << roughness << " metallic=" << metallic;
  }
}

TEST(RenderLighting, WhiteFurnaceTessellatedSphereConverges) {
  // Interpolated normals: the few samples they bend under the geometric surface are lost.
  const path::CameraFrame f = testing::lookAt({0, -4, 1}, {0, 0, 0});
  scene::SceneObject ball = testing::sphereObject("ball", {0, 0, 0}, 1.0, 0);
  ball.mesh = testing::uvSphere({0, 0, 0}, 1.0, 32, 64);
  const FurnaceResult r = furnace(ball, testing::material("white", glm::dvec3(1.0)), f, 16, 16,
                                  /*exactSpheres=*/false);
  ASSERT_GT(r.pixels, 300);
  EXPECT_NEAR(r.mean, 1.0, 0.01);
}

TEST(RenderLighting, WhiteFurnaceConcaveBowlConvergesThroughManyBounces) {
  // The inside of a hemispherical bowl: light bounces inside several times before it leaves;
  // with a white Lambertian surface and enough bounces it still all comes out.
  geometry::TriangleMesh sphere = testing::uvSphere({0, 0, 0}, 1.0, 32, 64);
  geometry::TriangleMesh bowl;
  bowl.positions = sphere.positions;
  bowl.normals = sphere.normals;
  for (const glm::uvec3& t : sphere.triangles)
    if (sphere.positions[t.x].z + sphere.positions[t.y].z + sphere.positions[t.z].z < 0.0)
      bowl.triangles.push_back(t);
  const path::CameraFrame f = testing::lookAt({0.0, -0.4, 3.5}, {0, 0, -0.5});
  const FurnaceResult r = furnace(testing::meshObject("bowl", bowl, 0),
                                  testing::material("white", glm::dvec3(1.0)), f, 16, 64);
  ASSERT_GT(r.pixels, 300);
  EXPECT_NEAR(r.mean, 1.0, 0.01);
  // And with max_bounces 1 a visible part of the light stays inside.
  const FurnaceResult one = furnace(testing::meshObject("bowl", bowl, 0),
                                    testing::material("white", glm::dvec3(1.0)), f, 16, 1);
  EXPECT_LT(one.mean, 0.95);
}

}  // namespace
}  // namespace flypath::render
