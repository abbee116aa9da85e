#include "geometry/primitives.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "core/error.h"
#include "spline/finite.h"

namespace flypath::geometry {

namespace {

std::string number(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.9g", x);
  return buffer;
}

// The radius of the circle through a, b, c: |a-b| |b-c| |c-a| / (2 |(b-a) x (c-a)|).
double circumradius(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  const double twiceArea = glm::length(glm::cross(b - a, c - a));
  return glm::length(a - b) * glm::length(b - c) * glm::length(c - a) / (2.0 * twiceArea);
}

// The unit-sphere point at longitude index i of nLon and latitude index j of nLat (j = 0 the
// south pole). The seam column i = nLon repeats i = 0 exactly.
glm::dvec3 unitSpherePoint(int i, int nLon, int j, int nLat) {
  if (j == 0) return glm::dvec3(0.0, 0.0, -1.0);
  if (j == nLat) return glm::dvec3(0.0, 0.0, 1.0);
  const double lon = 2.0 * std::numbers::pi * (i == nLon ? 0 : i) / nLon;
  const double lat = std::numbers::pi * j / nLat - std::numbers::pi / 2.0;
  return glm::dvec3(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat));
}

// The largest deviation bound of the unit sphere's triangles: by symmetry one column does.
double unitSphereDeviation(int nLon, int nLat) {
  double worst = 0.0;
  auto bound = [&](const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
    const double rho = std::min(1.0, circumradius(a, b, c));
    worst = std::max(worst, 1.0 - std::sqrt(1.0 - rho * rho));
  };
  for (int j = 0; j < nLat; ++j) {
    const glm::dvec3 p00 = unitSpherePoint(0, nLon, j, nLat);
    const glm::dvec3 p10 = unitSpherePoint(1, nLon, j, nLat);
    const glm::dvec3 p01 = unitSpherePoint(0, nLon, j + 1, nLat);
    const glm::dvec3 p11 = unitSpherePoint(1, nLon, j + 1, nLat);
    if (j == 0)
      bound(p00, p11, p01);
    else if (j == nLat - 1)
      bound(p00, p10, p01);
    else {
      bound(p00, p10, p11);
      bound(p00, p11, p01);
    }
  }
  return worst;
}

}  // namespace

void orthonormalBasis(const glm::dvec3& n, glm::dvec3& t1, glm::dvec3& t2) {
  const double sign = std::copysign(1.0, n.z);
  const double a = -1.0 / (sign + n.z);
  const double b = n.x * n.y * a;
  t1 = glm::dvec3(1.0 + sign * n.x * n.x * a, sign * b, -sign * n.x);
  t2 = glm::dvec3(b, sign + n.y * n.y * a, -n.y);
}

Tessellation sphereMesh(const glm::dvec3& center, double radius, const TessellationOptions& options,
                        const std::string& name, const SourceLoc& where) {
  if (auto problem = optionsProblem(options)) throw Error(where, *problem);
  if (!spline::isFinite(center) || !std::isfinite(radius) || !(radius > 0.0))
    throw Error(where, "the sphere's radius is " + number(radius) +
                           "; it must be finite and > 0 (and the centre finite)");
  // Grid size: around and from pole to pole.
  int nLon = 0, nLat = 0;
  if (options.resolution > 0) {
    nLon = std::max(3, options.resolution);
    nLat = std::max(2, options.resolution);
  } else {
    const double relative = options.tolerance / radius;
    if (relative < 1e-12)
      throw Error(where, "the tolerance " + number(options.tolerance) +
                             " is below what double precision resolves on a sphere of radius " +
                             number(radius) + "; it must be at least " + number(1e-12 * radius));
    // A cell of angle a has deviation about a^2 / 4; start there and grow until it holds.
    const double angle = std::sqrt(4.0 * std::min(relative, 1.0));
    double lat = std::max(2.0, std::ceil(std::numbers::pi / angle));
    for (;;) {
      if (2.0 * lat * 2.0 * lat > double(options.maxTriangles)) break;  // reported below
      nLat = int(lat);
      nLon = std::max(3, 2 * nLat);
      if (unitSphereDeviation(nLon, nLat) <= relative) break;
      lat = std::ceil(lat * 1.05 + 1.0);
    }
    nLat = int(lat);
    nLon = std::max(3, 2 * nLat);
  }
  const double triangles = 2.0 * nLon * (nLat - 1);
  if (triangles > double(options.maxTriangles))
    throw Error(where,
                "the sphere needs " + number(triangles) + " triangles, more than the limit of " +
                    std::to_string(options.maxTriangles) +
                    (options.resolution > 0 ? "; lower the resolution" : "; raise the tolerance"));

  Tessellation result;
  TriangleMesh& mesh = result.mesh;
  mesh.name = name;
  // Vertices: the poles once per column (own texture coordinate), the rings with a seam
  // column i = nLon.
  auto vertex = [&](int i, int j, double u) {
    const glm::dvec3 n = unitSpherePoint(i, nLon, j, nLat);
    mesh.positions.push_back(center + radius * n);
    mesh.normals.push_back(n);
    mesh.uvs.push_back(glm::dvec2(u, double(j) / nLat));
    return unsigned(mesh.positions.size() - 1);
  };
  std::vector<unsigned> south, north;
  for (int i = 0; i < nLon; ++i) south.push_back(vertex(i, 0, (i + 0.5) / nLon));
  std::vector<unsigned> ring((nLat - 1) * (nLon + 1));
  auto at = [&](int i, int j) -> unsigned& { return ring[(j - 1) * (nLon + 1) + i]; };
  for (int j = 1; j < nLat; ++j)
    for (int i = 0; i <= nLon; ++i) at(i, j) = vertex(i, j, double(i) / nLon);
  for (int i = 0; i < nLon; ++i) north.push_back(vertex(i, nLat, (i + 0.5) / nLon));

  for (int i = 0; i < nLon; ++i) {
    mesh.triangles.push_back(glm::uvec3(south[i], at(i + 1, 1), at(i, 1)));
    for (int j = 1; j + 1 < nLat; ++j) {
      mesh.triangles.push_back(glm::uvec3(at(i, j), at(i + 1, j), at(i + 1, j + 1)));
      mesh.triangles.push_back(glm::uvec3(at(i, j), at(i + 1, j + 1), at(i, j + 1)));
    }
    mesh.triangles.push_back(glm::uvec3(at(i, nLat - 1), at(i + 1, nLat - 1), north[i]));
  }
  result.maxDeviation = radius * unitSphereDeviation(nLon, nLat);
  return result;
}

Tessellation planeMesh(const glm::dvec3& center, const glm::dvec3& normal, double size,
                       int resolution, const std::string& name, const SourceLoc& where) {
  const double length = glm::length(normal);
  if (!spline::isFinite(center) || !spline::isFinite(normal) || !(length > 0.0))
    throw Error(where, "the plane's normal must be finite and not zero (and its centre finite)");
  if (!std::isfinite(size) || !(size > 0.0))
    throw Error(where, "the plane's size is " + number(size) + "; it must be finite and > 0");
  if (resolution < 1 || resolution > 4096)
    throw Error(where, "the plane's resolution is " + std::to_string(resolution) +
                           "; it must be 1 ... 4096");
  const glm::dvec3 n = normal / length;
  glm::dvec3 t1, t2;
  orthonormalBasis(n, t1, t2);

  Tessellation result;
  TriangleMesh& mesh = result.mesh;
  mesh.name = name;
  const int k = resolution;
  for (int j = 0; j <= k; ++j)
    for (int i = 0; i <= k; ++i) {
      const double u = double(i) / k;
      const double v = double(j) / k;
      mesh.positions.push_back(center + size * ((u - 0.5) * t1 + (v - 0.5) * t2));
      mesh.normals.push_back(n);
      mesh.uvs.push_back(glm::dvec2(u, v));
    }
  auto at = [&](int i, int j) { return unsigned(j * (k + 1) + i); };
  for (int j = 0; j < k; ++j)
    for (int i = 0; i < k; ++i) {
      mesh.triangles.push_back(glm::uvec3(at(i, j), at(i + 1, j), at(i + 1, j + 1)));
      mesh.triangles.push_back(glm::uvec3(at(i, j), at(i + 1, j + 1), at(i, j + 1)));
    }
  return result;
}

}  // namespace flypath::geometry
