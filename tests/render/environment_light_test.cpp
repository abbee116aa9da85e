// The environment light: its mapping convention (Blender's equirectangular world texture),
// its sampling densities against numerical integrals, white furnaces under a uniform
// environment with and without importance sampling, and a map with one bright texel lighting
// a Lambertian plane by the cosine law from that texel's direction.

#include "render/environment_light.h"

#include <cmath>
#include <numbers>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "core/error.h"
#include "render/renderer.h"
#include "render_test_support.h"

namespace flypath::render {
namespace {

using testing::text;

constexpr double kPi = std::numbers::pi;

scene::Environment colorEnvironment(const glm::dvec3& color, double intensity = 1.0) {
  scene::Environment e;
  e.kind = scene::Environment::Kind::Color;
  e.color = color;
  e.intensity = intensity;
  e.source = SourceLoc{"test.yaml", 3, 14};
  return e;
}

// A width x height map, every texel `value`.
scene::Environment mapEnvironment(int width, int height, const glm::vec3& value,
                                  double intensity = 1.0, double rotationDegrees = 0.0) {
  scene::Environment e;
  e.kind = scene::Environment::Kind::Map;
  e.file = "sky.exr";
  e.width = width;
  e.height = height;
  e.intensity = intensity;
  e.rotationDegrees = rotationDegrees;
  for (int i = 0; i < width * height; ++i) e.rgb.insert(e.rgb.end(), {value.x, value.y, value.z});
  e.source = SourceLoc{"test.yaml", 3, 14};
  return e;
}

void setTexel(scene::Environment& e, int x, int y, const glm::vec3& value) {
  float* p = &e.rgb[3 * (std::size_t(y) * std::size_t(e.width) + std::size_t(x))];
  p[0] = value.x;
  p[1] = value.y;
  p[2] = value.z;
}

// The convention written out independently: theta from +z, phi = atan2(y, x), the map turned
// by `rotation` about z; u = 0.5 - (phi - rotation) / (2 pi), v = theta / pi.
glm::dvec3 conventionDirection(double u, double v, double rotationDegrees = 0.0) {
  const double phi = 2.0 * kPi * (0.5 - u) + rotationDegrees * kPi / 180.0;
  const double theta = kPi * v;
  return {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
}

TEST(EnvironmentMapping, FollowsTheEquirectangularConvention) {
  const EnvironmentLight light(mapEnvironment(8, 4, {1, 1, 1}), true);
  // The image centre faces +x, u = 0.25 faces +y, u = 0.75 faces -y, the top row is the zenith.
  EXPECT_NEAR(light.uvOf({1, 0, 0}).x, 0.5, 1e-6);
  EXPECT_NEAR(light.uvOf({1, 0, 0}).y, 0.5, 1e-6);
  EXPECT_NEAR(light.uvOf({0, 1, 0}).x, 0.25, 1e-6);
  EXPECT_NEAR(light.uvOf({0, -1, 0}).x, 0.75, 1e-6);
  EXPECT_NEAR(light.uvOf({0, 0, 1}).y, 0.0, 1e-6);
  EXPECT_NEAR(light.uvOf({0, 0, -1}).y, 1.0, 1e-6);
  for (double rotation : {0.0, 90.0, -30.0}) {
    const EnvironmentLight turned(mapEnvironment(8, 4, {1, 1, 1}, 1.0, rotation), true);
    for (double u = 0.05; u < 1.0; u += 0.1)
      for (double v = 0.05; v < 1.0; v += 0.1) {
        const glm::dvec3 expected = conventionDirection(u, v, rotation);
        const glm::dvec3 got(turned.directionOf(float(u), float(v)));
        EXPECT_LT(glm::length(got - expected), 1e-5) << "u=" << u << " v=" << v;
        const glm::vec2 back = turned.uvOf(glm::vec3(expected));
        EXPECT_NEAR(back.x, u, 1e-5) << "rotation=" << rotation;
        EXPECT_NEAR(back.y, v, 1e-5);
      }
  }
  // Rotation 90: what the map holds at +x appears at +y.
  const EnvironmentLight turned(mapEnvironment(8, 4, {1, 1, 1}, 1.0, 90.0), true);
  EXPECT_NEAR(turned.uvOf({0, 1, 0}).x, 0.5, 1e-6);
}

TEST(EnvironmentMapping, RadianceIsTheNearestTexelTimesIntensity) {
  scene::Environment e = mapEnvironment(8, 4, {0, 0, 0}, 2.5);
  setTexel(e, 2, 1, {1, 2, 3});  // u in [0.25, 0.375), v in [0.25, 0.5)
  const EnvironmentLight light(e, true);
  const glm::vec3 inside(conventionDirection(0.3, 0.4));
  EXPECT_EQ(light.radiance(inside), glm::vec3(2.5f, 5.0f, 7.5f)) << text(glm::dvec3(inside));
  EXPECT_EQ(light.radiance(glm::vec3(conventionDirection(0.4, 0.4))), glm::vec3(0.0f));
  EXPECT_EQ(light.radiance(glm::vec3(conventionDirection(0.3, 0.6))), glm::vec3(0.0f));
}

// The density integrates to 1 over the sphere, and every sample's density is pdf() of its
// direction; sampled directions fall in texels in proportion to luminance x solid angle.
TEST(EnvironmentSampling, DensityIsNormalizedAndMatchesTheSamples) {
  scene::Environment e = mapEnvironment(16, 8, {0.1f, 0.1f, 0.1f});
  setTexel(e, 3, 1, {30, 20, 10});
  setTexel(e, 11, 6, {0, 0, 5});
  for (double rotation : {0.0, 45.0}) {
    e.rotationDegrees = rotation;
    const EnvironmentLight light(e, true);
    // Midpoint rule in (theta, phi), fine enough for piecewise-constant texels.
    const int n = 512;
    double integral = 0.0;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < 2 * n; ++j) {
        const double theta = kPi * (i + 0.5) / n, phi = kPi * (j + 0.5) / n;
        const glm::vec3 d(float(std::sin(theta) * std::cos(phi)),
                          float(std::sin(theta) * std::sin(phi)), float(std::cos(theta)));
        integral += light.pdf(d) * std::sin(theta) * (kPi / n) * (kPi / n);
      }
    EXPECT_NEAR(integral, 1.0, 2e-3) << "rotation=" << rotation;

    // Sample counts per texel against luminance x solid angle / total.
    std::vector<double> counts(16 * 8, 0.0);
    const int side = 400;
    for (int a = 0; a < side; ++a)
      for (int b = 0; b < side; ++b) {
        LightSample s;
        ASSERT_TRUE(light.sample((a + 0.5f) / side, (b + 0.5f) / side, s));
        EXPECT_NEAR(s.pdf, light.pdf(s.wi), 1e-3 * s.pdf);
        EXPECT_NEAR(glm::length(s.wi), 1.0f, 1e-5f);
        const glm::vec2 uv = light.uvOf(s.wi);
        counts[std::size_t(std::min(7, int(uv.y * 8)) * 16 + std::min(15, int(uv.x * 16)))] += 1;
      }
    double total = 0.0;
    std::vector<double> expected(16 * 8);
    for (int y = 0; y < 8; ++y)
      for (int x = 0; x < 16; ++x) {
        const float* p = &e.rgb[3 * std::size_t(y * 16 + x)];
        const double lum = 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
        const double solidAngle =
            (2.0 * kPi / 16) * (std::cos(kPi * y / 8) - std::cos(kPi * (y + 1) / 8));
        expected[std::size_t(y * 16 + x)] = lum * solidAngle;
        total += lum * solidAngle;
      }
    // The sampler's density is constant in (u, v) over a texel, so a texel's share is its
    // luminance x sin(theta at the row centre) x its (u, v) area: for 8 rows within a few
    // per cent of its luminance x solid-angle share.
    const int bright = 1 * 16 + 3;
    const int blue = 6 * 16 + 11;
    EXPECT_NEAR(counts[bright] / (side * side), expected[bright] / total,
                0.03 * expected[bright] / total)
        << "rotation=" << rotation;
    EXPECT_NEAR(counts[blue] / (side * side), expected[blue] / total, 0.05 * expected[blue] / total)
        << "rotation=" << rotation;
  }
}

// The tracer asks an escaping ray for both at once: the same values as asking twice.
TEST(EnvironmentSampling, RadianceWithPdfIsRadianceAndPdf) {
  scene::Environment map = mapEnvironment(16, 8, {0.1f, 0.2f, 0.3f});
  setTexel(map, 3, 1, {30, 20, 10});
  setTexel(map, 11, 0, {0, 0, 0});
  map.rotationDegrees = 30.0;
  const EnvironmentLight lights[] = {EnvironmentLight(map, true), EnvironmentLight(map, false),
                                     EnvironmentLight(colorEnvironment({1, 2, 3}), true),
                                     EnvironmentLight(colorEnvironment({1, 2, 3}), false),
                                     EnvironmentLight()};
  std::vector<glm::vec3> directions = {{0, 0, 1}, {0, 0, -1}, {1, 0, 0}, {-1, 0, 0}, {0, -1, 0}};
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 80; ++j)
      directions.push_back(glm::vec3(conventionDirection((j + 0.37) / 80, (i + 0.61) / 40)));
  for (std::size_t l = 0; l < std::size(lights); ++l)
    for (const glm::vec3& d : directions) {
      float pdf = -1.0f;
      EXPECT_EQ(lights[l].radiance(d, pdf), lights[l].radiance(d)) << "light " << l;
      EXPECT_EQ(pdf, lights[l].pdf(d)) << "light " << l << " " << text(glm::dvec3(d));
    }
}

TEST(EnvironmentSampling, ABlackMapDrawsNoSamples) {
  const EnvironmentLight light(mapEnvironment(4, 2, {0, 0, 0}), true);
  LightSample s;
  EXPECT_FALSE(light.sampled());
  EXPECT_FALSE(light.sample(0.5f, 0.5f, s));
  EXPECT_EQ(light.pdf({1, 0, 0}), 0.0f);
}

TEST(EnvironmentErrors, BadTexelsAndIntensityAreLocated) {
  scene::Environment e = mapEnvironment(4, 2, {1, 1, 1});
  setTexel(e, 3, 1, {1, -1, 1});
  try {
    EnvironmentLight light(e, true);
    ADD_FAILURE() << "no error";
  } catch (const Error& error) {
    EXPECT_EQ(std::string(error.what()),
              "test.yaml:3:14: error: the environment map 'sky.exr' has a texel (x 3, y 1) that "
              "is negative or not finite; radiance must be >= 0");
  }
  scene::Environment c = colorEnvironment({1, 1, 1}, -1.0);
  try {
    EnvironmentLight light(c, true);
    ADD_FAILURE() << "no error";
  } catch (const Error& error) {
    EXPECT_EQ(std::string(error.what()),
              "test.yaml:3:14: error: the environment's intensity is -1.000000; it must be "
              "finite and >= 0");
  }
}

// --- Rendering ------------------------------------------------------------------------------

// A convex object of albedo a under a uniform environment of radiance L has radiance a L
// (every ray it scatters escapes to the same L): the white furnace.
TEST(EnvironmentRendering, WhiteFurnaceWithAndWithoutImportanceSampling) {
  const glm::dvec3 albedo(0.5, 0.7, 0.9);
  struct Case {
    const char* name;
    scene::Environment environment;
    double radiance;
  };
  const Case cases[] = {
      {"colour", colorEnvironment({2, 2, 2}), 2.0},
      {"colour x intensity", colorEnvironment({1, 1, 1}, 1.5), 1.5},
      {"map", mapEnvironment(16, 8, {2, 2, 2}), 2.0},
      {"map x intensity, turned", mapEnvironment(16, 8, {1, 1, 1}, 0.75, 33.0), 0.75},
  };
  for (const Case& c : cases)
    for (bool sampled : {true, false})
      for (bool exactSphere : {true, false}) {
        scene::Scene scene = testing::emptyScene(32, 32, 32, 3, {5, 0, 0});
        scene.environment = c.environment;
        scene.materials.push_back(testing::material("matte", albedo, 1.0, 0.0));
        scene.objects.push_back(
            exactSphere ? testing::sphereObject("ball", {0, 0, 0}, 1.0, 0)
                        : testing::meshObject(
                              "plane", testing::quad({0, 0, 0}, {1, 0, 0}, {0, 0, 1}, 1.0), 0));
        RenderOptions options;
        options.sampleEnvironment = sampled;
        const path::CameraFrame f = testing::lookAt({0, -4, 0}, {0, 0, 0});
        const Film film = Renderer(scene, options).renderFrame(f, 40.0, 0);
        for (int ch = 0; ch < 3; ++ch) {
          const double mean = testing::meanChannel(film, ch, 12, 12, 20, 20);
          EXPECT_NEAR(mean, albedo[ch] * c.radiance, 0.01 * albedo[ch] * c.radiance)
              << c.name << " sampled=" << sampled << " sphere=" << exactSphere << " ch=" << ch;
          // Camera rays that miss see the environment, not render.background.
          EXPECT_NEAR(film.pixel(0, 0)[ch], c.radiance, 1e-6 * c.radiance) << c.name;
        }
      }
}

// One bright texel in a black map: a Lambertian plane of albedo a facing n receives
// E = L * integral over the texel of max(0, n . w) dw, and shows a E / pi, for planes facing
// the texel, tilted from it, edge-on and away; with the map turned, the light turns with it.
TEST(EnvironmentRendering, OneBrightTexelLightsAPlaneByTheCosineLaw) {
  const int width = 16, height = 8, tx = 4, ty = 2;
  const double texelRadiance = 50.0, albedo = 0.8;
  for (double rotation : {0.0, 90.0, -140.0}) {
    scene::Environment e = mapEnvironment(width, height, {0, 0, 0}, 1.0, rotation);
    setTexel(e, tx, ty, {float(texelRadiance), float(texelRadiance), float(texelRadiance)});
    const glm::dvec3 centre =
        conventionDirection((tx + 0.5) / width, (ty + 0.5) / height, rotation);
    glm::dvec3 side = glm::normalize(glm::cross(centre, glm::dvec3(0, 0, 1)));
    const glm::dvec3 normals[] = {centre, glm::normalize(centre + 0.7 * side),
                                  glm::normalize(centre + 2.0 * glm::dvec3(0, 0, 1)), side,
                                  -centre};
    for (const glm::dvec3& n : normals) {
      // The texel's irradiance, by the midpoint rule over its (theta, phi) rectangle.
      double irradiance = 0.0;
      const int q = 200;
      for (int i = 0; i < q; ++i)
        for (int j = 0; j < q; ++j) {
          const double u = (tx + (j + 0.5) / q) / width, v = (ty + (i + 0.5) / q) / height;
          const glm::dvec3 w = conventionDirection(u, v, rotation);
          const double dOmega = (2.0 * kPi / width / q) * (kPi / height / q) * std::sin(kPi * v);
          irradiance += texelRadiance * std::max(0.0, glm::dot(n, w)) * dOmega;
        }
      const double expected = albedo * irradiance / kPi;

      scene::Scene scene = testing::emptyScene(32, 32, 128, 2);
      scene.environment = e;
      scene.materials.push_back(testing::material("matte", glm::dvec3(albedo), 1.0, 0.0));
      glm::dvec3 a = glm::normalize(
          glm::cross(n, std::abs(n.z) < 0.9 ? glm::dvec3(0, 0, 1) : glm::dvec3(1, 0, 0)));
      scene.objects.push_back(
          testing::meshObject("plane", testing::quad({0, 0, 0}, a, glm::cross(n, a), 1.0), 0));
      const glm::dvec3 up = std::abs(n.z) < 0.9 ? glm::dvec3(0, 0, 1) : glm::dvec3(1, 0, 0);
      const path::CameraFrame f = testing::lookAt(3.0 * n, {0, 0, 0}, up);
      const Film film = Renderer(scene, RenderOptions{}).renderFrame(f, 12.0, 0);
      const double mean = testing::meanChannel(film, 0, 12, 12, 20, 20);
      EXPECT_NEAR(mean, expected, 0.01 * expected + 1e-4)
          << "rotation=" << rotation << " n=" << text(n) << " centre=" << text(centre);
    }
  }
}

TEST(EnvironmentRendering, FramesAreIdenticalForAnyThreadCount) {
  scene::Environment e = mapEnvironment(32, 16, {0.2f, 0.3f, 0.5f}, 1.0, 20.0);
  setTexel(e, 9, 4, {200, 180, 150});
  scene::Scene scene = testing::emptyScene(48, 32, 4, 3);
  scene.environment = e;
  scene.materials.push_back(testing::material("glossy", {0.7, 0.6, 0.5}, 0.3, 0.0));
  scene.objects.push_back(testing::sphereObject("ball", {0, 0, 1}, 1.0, 0));
  scene.objects.push_back(
      testing::meshObject("ground", testing::quad({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 20.0), 0));
  const path::CameraFrame f = testing::lookAt({0, -5, 2}, {0, 0, 1});
  RenderOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const Film a = Renderer(scene, one).renderFrame(f, 50.0, 3);
  const Film b = Renderer(scene, two).renderFrame(f, 50.0, 3);
  EXPECT_TRUE(testing::identical(a, b));
}

}  // namespace
}  // namespace flypath::render
