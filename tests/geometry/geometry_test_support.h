#pragma once

// Shared helpers of the geometry tests and benchmark: random bicubic patches, multi-patch
// models whose patches share boundary curves (in mixed orientations), and an independent
// deviation check.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include <glm/geometric.hpp>

#include "geometry/triangle_mesh.h"
#include "spline/knots.h"
#include "spline/nurbs_surface.h"

namespace flypath::geometry::test {

// Reverses the u direction (flips the normal).
inline spline::NurbsSurface reversedU(const spline::NurbsSurface& s) {
  spline::NurbsSurface r = s;
  const double a = s.knotsU.front(), b = s.knotsU.back();
  for (std::size_t k = 0; k < s.knotsU.size(); ++k)
    r.knotsU[k] = a + b - s.knotsU[s.knotsU.size() - 1 - k];
  for (int i = 0; i < s.countU; ++i)
    for (int k = 0; k < s.countV; ++k) {
      r.points[std::size_t(i) * s.countV + k] = s.point(s.countU - 1 - i, k);
      if (!s.weights.empty())
        r.weights[std::size_t(i) * s.countV + k] = s.weight(s.countU - 1 - i, k);
    }
  return r;
}

// Swaps u and v (flips the normal).
inline spline::NurbsSurface transposed(const spline::NurbsSurface& s) {
  spline::NurbsSurface r;
  r.orderU = s.orderV;
  r.orderV = s.orderU;
  r.knotsU = s.knotsV;
  r.knotsV = s.knotsU;
  r.countU = s.countV;
  r.countV = s.countU;
  r.points.resize(s.points.size());
  if (!s.weights.empty()) r.weights.resize(s.weights.size());
  for (int i = 0; i < s.countU; ++i)
    for (int k = 0; k < s.countV; ++k) {
      r.points[std::size_t(k) * r.countV + i] = s.point(i, k);
      if (!s.weights.empty()) r.weights[std::size_t(k) * r.countV + i] = s.weight(i, k);
    }
  return r;
}

// The same surface with the same normal side, re-parameterized in one of four ways chosen by
// `variant`: as it is, both directions reversed, transposed and u reversed, transposed and v
// reversed (that is: reversed u of the transpose).
inline spline::NurbsSurface reoriented(const spline::NurbsSurface& s, int variant) {
  switch (variant % 4) {
    case 1:
      return transposed(reversedU(transposed(reversedU(s))));
    case 2:
      return reversedU(transposed(s));
    case 3:
      return transposed(reversedU(s));
    default:
      return s;
  }
}

// A C0 quilt of nx x ny bicubic Bezier patches over [0, 1]^2 with random heights (up to
// `amplitude`) and, optionally, random weights: patches share their boundary control points
// exactly, and each patch is reoriented at random (mixedOrientation).
inline std::vector<spline::NurbsSurface> randomQuilt(int nx, int ny, std::uint32_t seed,
                                                     double amplitude, bool rational,
                                                     bool mixedOrientation) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> height(-amplitude, amplitude);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  std::uniform_real_distribution<double> weight(0.5, 2.0);
  std::uniform_int_distribution<int> variant(0, 3);
  const int cx = 3 * nx + 1, cy = 3 * ny + 1;
  std::vector<glm::dvec3> net(std::size_t(cx) * cy);
  std::vector<double> weights(net.size(), 1.0);
  for (int i = 0; i < cx; ++i)
    for (int k = 0; k < cy; ++k) {
      const double x = (i + (i % 3 && i < cx - 1 ? jitter(random) : 0.0)) / (cx - 1);
      const double y = (k + (k % 3 && k < cy - 1 ? jitter(random) : 0.0)) / (cy - 1);
      net[std::size_t(i) * cy + k] = glm::dvec3(x, y, height(random));
      if (rational) weights[std::size_t(i) * cy + k] = weight(random);
    }
  std::vector<spline::NurbsSurface> patches;
  for (int a = 0; a < nx; ++a)
    for (int b = 0; b < ny; ++b) {
      spline::NurbsSurface s;
      s.orderU = s.orderV = 4;
      s.countU = s.countV = 4;
      s.knotsU = s.knotsV = {0, 0, 0, 0, 1, 1, 1, 1};
      for (int i = 0; i < 4; ++i)
        for (int k = 0; k < 4; ++k) {
          s.points.push_back(net[std::size_t(3 * a + i) * cy + 3 * b + k]);
          if (rational) s.weights.push_back(weights[std::size_t(3 * a + i) * cy + 3 * b + k]);
        }
      patches.push_back(mixedOrientation ? reoriented(s, variant(random)) : s);
    }
  return patches;
}

// A random B-spline patch of `order` with `count` x `count` control points over random
// (clamped, increasing) knots: a wavy sheet over [0, 1]^2.
inline spline::NurbsSurface randomPatch(std::uint32_t seed, int order, int count, bool rational) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> height(-0.3, 0.3);
  std::uniform_real_distribution<double> gap(0.5, 1.5);
  std::uniform_real_distribution<double> weight(0.5, 2.0);
  auto knots = [&] {
    spline::KnotVector k(order, 0.0);
    double t = 0.0;
    for (int i = 0; i < count - order; ++i) k.push_back(t += gap(random));
    t += gap(random);
    for (int i = 0; i < order; ++i) k.push_back(t);
    return k;
  };
  spline::NurbsSurface s;
  s.orderU = s.orderV = order;
  s.countU = s.countV = count;
  s.knotsU = knots();
  s.knotsV = knots();
  for (int i = 0; i < count; ++i)
    for (int k = 0; k < count; ++k) {
      s.points.push_back(
          glm::dvec3(double(i) / (count - 1), double(k) / (count - 1), height(random)));
      if (rational) s.weights.push_back(weight(random));
    }
  return s;
}

// The 8 Bezier patches of the NURBS sphere (its double knots make each 3 x 3 block of the
// 9 x 5 control grid a patch), each reoriented at random.
inline std::vector<spline::NurbsSurface> splitSphere(const spline::NurbsSurface& sphere,
                                                     std::uint32_t seed) {
  std::mt19937 random(seed);
  std::uniform_int_distribution<int> variant(0, 3);
  std::vector<spline::NurbsSurface> patches;
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < 2; ++b) {
      spline::NurbsSurface s;
      s.orderU = s.orderV = 3;
      s.countU = s.countV = 3;
      s.knotsU = s.knotsV = {0, 0, 0, 1, 1, 1};
      for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k) {
          s.points.push_back(sphere.point(2 * a + i, 2 * b + k));
          s.weights.push_back(sphere.weight(2 * a + i, 2 * b + k));
        }
      patches.push_back(reoriented(s, variant(random)));
    }
  return patches;
}

// The largest distance, over the edge midpoints and centroids of the mesh's triangles,
// between the triangle point and the surface at the corresponding (u, v) (mesh texture
// coordinates are (u, v) normalized to the domain). Written apart from the tessellator's
// own measure.
inline double measuredDeviation(const spline::NurbsSurface& s, const TriangleMesh& mesh) {
  const spline::ParamRange du = s.domainU(), dv = s.domainV();
  double worst = 0.0;
  for (const glm::uvec3& t : mesh.triangles) {
    glm::dvec3 p[3];
    glm::dvec2 q[3];
    for (int k = 0; k < 3; ++k) {
      p[k] = mesh.positions[t[k]];
      q[k] = glm::dvec2(du.begin + mesh.uvs[t[k]].x * du.length(),
                        dv.begin + mesh.uvs[t[k]].y * dv.length());
    }
    const glm::dvec3 centroid = (p[0] + p[1] + p[2]) / 3.0;
    const glm::dvec2 centroidParam = (q[0] + q[1] + q[2]) / 3.0;
    worst = std::max(worst,
                     glm::length(spline::evaluate(s, centroidParam.x, centroidParam.y) - centroid));
    for (int k = 0; k < 3; ++k) {
      const glm::dvec3 mid = 0.5 * (p[k] + p[(k + 1) % 3]);
      const glm::dvec2 midParam = 0.5 * (q[k] + q[(k + 1) % 3]);
      worst = std::max(worst, glm::length(spline::evaluate(s, midParam.x, midParam.y) - mid));
    }
  }
  return worst;
}

}  // namespace flypath::geometry::test
