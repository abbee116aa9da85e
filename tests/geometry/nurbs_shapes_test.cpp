#include "geometry/nurbs_shapes.h"

#include <cmath>
#include <random>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "core/error.h"

namespace flypath::geometry {
namespace {

// Random (u, v) over the surface's domain, the ends included now and then.
template <class Check>
void atRandomParameters(const spline::NurbsSurface& s, Check check) {
  std::mt19937 random(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int k = 0; k < 2000; ++k) {
    double a = unit(random), b = unit(random);
    if (k % 50 == 0) a = 0.0, b = 1.0;
    check(s.domainU().begin + a * s.domainU().length(),
          s.domainV().begin + b * s.domainV().length());
  }
}

TEST(NurbsShapes, SphereIsExact) {
  const glm::dvec3 c(1, -2, 3);
  const spline::NurbsSurface sphere = nurbsSphere(c, 2.0);
  EXPECT_FALSE(spline::surfaceProblem(sphere));
  EXPECT_EQ(sphere.countU, 9);
  EXPECT_EQ(sphere.countV, 5);
  EXPECT_EQ(sphere.knotsU, (spline::KnotVector{0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4}));
  EXPECT_EQ(sphere.knotsV, (spline::KnotVector{0, 0, 0, 1, 1, 2, 2, 2}));
  atRandomParameters(sphere, [&](double u, double v) {
    const spline::SurfaceSample s = spline::evaluateWithNormal(sphere, u, v);
    EXPECT_NEAR(glm::length(s.position - c), 2.0, 1e-14) << "u=" << u << " v=" << v;
    EXPECT_NEAR(glm::dot(s.normal, (s.position - c) / 2.0), 1.0, 1e-12) << "u=" << u << " v=" << v;
  });
  EXPECT_NEAR(glm::length(spline::evaluate(sphere, 0.0, 0.0) - (c - glm::dvec3(0, 0, 2))), 0.0,
              1e-15);
  EXPECT_NEAR(glm::length(spline::evaluate(sphere, 1.0, 1.0) - (c + glm::dvec3(0, 2, 0))), 0.0,
              1e-14);
}

TEST(NurbsShapes, TorusIsExact) {
  const spline::NurbsSurface torus = nurbsTorus(glm::dvec3(0.0), 3.0, 1.0);
  atRandomParameters(torus, [&](double u, double v) {
    const spline::SurfaceSample s = spline::evaluateWithNormal(torus, u, v);
    const glm::dvec3 ring = 3.0 * glm::normalize(glm::dvec3(s.position.x, s.position.y, 0.0));
    EXPECT_NEAR(glm::length(s.position - ring), 1.0, 1e-14) << "u=" << u << " v=" << v;
    EXPECT_NEAR(glm::dot(s.normal, s.position - ring), 1.0, 1e-12) << "u=" << u << " v=" << v;
  });
  EXPECT_THROW(nurbsTorus(glm::dvec3(0.0), 1.0, 2.0), Error);
}

TEST(NurbsShapes, RevolutionKeepsTheProfileRadius) {
  const spline::NurbsCurve profile = vaseProfile(2.0, 0.5);
  const glm::dvec3 origin(1, 1, 0);
  const glm::dvec3 axis = glm::normalize(glm::dvec3(0, 1, 1));
  // The profile carried into a plane through the tilted axis.
  spline::NurbsCurve tilted = profile;
  const glm::dvec3 side(1, 0, 0);
  for (glm::dvec3& p : tilted.points) p = origin + p.x * side + p.z * axis;
  const spline::NurbsSurface vase = revolve(tilted, origin, axis);
  atRandomParameters(vase, [&](double u, double v) {
    const glm::dvec3 p = spline::evaluate(vase, u, v);
    const glm::dvec3 q = spline::evaluate(profile, v);
    const double along = glm::dot(p - origin, axis);
    EXPECT_NEAR(along, q.z, 1e-13) << "u=" << u << " v=" << v;
    EXPECT_NEAR(glm::length(p - origin - along * axis), q.x, 1e-13) << "u=" << u << " v=" << v;
  });
  // A profile across the axis, or off its plane, is refused.
  spline::NurbsCurve across = profile;
  across.points[3].x = -0.3;
  EXPECT_THROW(revolve(across, glm::dvec3(0.0), glm::dvec3(0, 0, 1)), Error);
  spline::NurbsCurve off = profile;
  off.points[3].y = 0.2;
  EXPECT_THROW(revolve(off, glm::dvec3(0.0), glm::dvec3(0, 0, 1)), Error);
}

TEST(NurbsShapes, TerrainIsLinearInXYAndFollowsTheHeights) {
  const int nx = 6, ny = 5;
  const glm::dvec3 origin(10, 20, 1);
  const glm::dvec2 size(4.0, 2.0);
  // Heights that are a linear function of the control points' x and y (which sit at the
  // Greville abscissae) give exactly that plane: B-splines reproduce linear functions.
  auto plane = [&](double x, double y) { return 0.1 * (x - origin.x) - 0.2 * (y - origin.y); };
  const spline::NurbsSurface flat =
      bicubicTerrain(std::vector<double>(nx * ny, 0.0), nx, ny, origin, size);
  std::vector<double> heights(nx * ny);
  for (int i = 0; i < nx * ny; ++i) heights[i] = plane(flat.points[i].x, flat.points[i].y);
  const spline::NurbsSurface terrain = bicubicTerrain(heights, nx, ny, origin, size);
  EXPECT_FALSE(spline::surfaceProblem(terrain));
  atRandomParameters(terrain, [&](double u, double v) {
    const spline::SurfaceSample s = spline::evaluateWithNormal(terrain, u, v);
    const double a = (u - terrain.domainU().begin) / terrain.domainU().length();
    const double b = (v - terrain.domainV().begin) / terrain.domainV().length();
    EXPECT_NEAR(s.position.x, origin.x + size.x * a, 1e-12);
    EXPECT_NEAR(s.position.y, origin.y + size.y * b, 1e-12);
    EXPECT_NEAR(s.position.z, origin.z + plane(s.position.x, s.position.y), 1e-12);
    EXPECT_GT(s.normal.z, 0.0);  // up
  });
  EXPECT_THROW(bicubicTerrain(heights, nx, ny + 1, glm::dvec3(0.0), glm::dvec2(1.0, 1.0)), Error);
  std::vector<double> bad = heights;
  bad[4] = std::nan("");
  EXPECT_THROW(bicubicTerrain(bad, nx, ny, glm::dvec3(0.0), glm::dvec2(1.0, 1.0)), Error);
}

}  // namespace
}  // namespace flypath::geometry
