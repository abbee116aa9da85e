#include "geometry/triangle_mesh.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "core/error.h"
#include "spline/finite.h"

namespace flypath::geometry {

namespace {

std::string vectorText(const glm::dvec3& p) {
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "(%.9g, %.9g, %.9g)", p.x, p.y, p.z);
  return buffer;
}

// Array lengths and index ranges: the structure every other check relies on.
std::optional<std::string> structureProblem(const TriangleMesh& mesh) {
  const std::size_t n = mesh.positions.size();
  if (!mesh.normals.empty() && mesh.normals.size() != n)
    return "the mesh has " + std::to_string(mesh.normals.size()) + " normals for " +
           std::to_string(n) + " vertices; one per vertex or none";
  if (!mesh.uvs.empty() && mesh.uvs.size() != n)
    return "the mesh has " + std::to_string(mesh.uvs.size()) + " texture coordinates for " +
           std::to_string(n) + " vertices; one per vertex or none";
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k)
      if (mesh.triangles[t][k] >= n)
        return "triangle " + std::to_string(t) + " refers to vertex " +
               std::to_string(mesh.triangles[t][k]) + "; the mesh has " + std::to_string(n) +
               " vertices";
  return std::nullopt;
}

glm::dvec3 faceNormalTimesTwoArea(const TriangleMesh& mesh, const glm::uvec3& t) {
  const glm::dvec3& a = mesh.positions[t.x];
  return glm::cross(mesh.positions[t.y] - a, mesh.positions[t.z] - a);
}

glm::dmat3 linearPart(const glm::dmat4& m) {
  return glm::dmat3(glm::dvec3(m[0]), glm::dvec3(m[1]), glm::dvec3(m[2]));
}

// The largest eigenvalue of a symmetric 3x3 matrix (the trigonometric closed form for the
// roots of its characteristic polynomial; O. K. Smith, CACM 4(4), 1961).
double largestEigenvalue(const glm::dmat3& a) {
  const double p1 = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
  if (p1 == 0.0) return std::max({a[0][0], a[1][1], a[2][2]});
  const double q = (a[0][0] + a[1][1] + a[2][2]) / 3.0;
  const double p2 = (a[0][0] - q) * (a[0][0] - q) + (a[1][1] - q) * (a[1][1] - q) +
                    (a[2][2] - q) * (a[2][2] - q) + 2.0 * p1;
  const double p = std::sqrt(p2 / 6.0);
  const glm::dmat3 b = (1.0 / p) * (a - q * glm::dmat3(1.0));
  const double r = std::clamp(glm::determinant(b) / 2.0, -1.0, 1.0);
  return q + 2.0 * p * std::cos(std::acos(r) / 3.0);
}

}  // namespace

bool isDegenerate(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  if (!spline::isFinite(a) || !spline::isFinite(b) || !spline::isFinite(c)) return true;
  const glm::dvec3 ab = b - a;
  const glm::dvec3 ac = c - a;
  const glm::dvec3 bc = c - b;
  const double longest2 = std::max({glm::dot(ab, ab), glm::dot(ac, ac), glm::dot(bc, bc)});
  const double twiceArea = glm::length(glm::cross(ab, ac));
  // Written so that NaN (an overflowed cross product) also counts as degenerate.
  return !(twiceArea > kDegenerateRatio * longest2);
}

std::optional<std::string> meshProblem(const TriangleMesh& mesh) {
  if (auto problem = structureProblem(mesh)) return problem;
  for (std::size_t i = 0; i < mesh.positions.size(); ++i)
    if (!spline::isFinite(mesh.positions[i]))
      return "vertex " + std::to_string(i) + " has the non-finite position " +
             vectorText(mesh.positions[i]) + "; positions must be finite";
  for (std::size_t i = 0; i < mesh.normals.size(); ++i) {
    const glm::dvec3& n = mesh.normals[i];
    if (!spline::isFinite(n) || !(std::abs(glm::length(n) - 1.0) <= 1e-6))
      return "vertex " + std::to_string(i) + " has the normal " + vectorText(n) +
             "; normals must be finite and of unit length";
  }
  for (std::size_t i = 0; i < mesh.uvs.size(); ++i)
    if (!spline::isFinite(mesh.uvs[i]))
      return "vertex " + std::to_string(i) +
             " has non-finite texture coordinates; they must be finite";
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const glm::uvec3& tri = mesh.triangles[t];
    if (tri.x == tri.y || tri.y == tri.z || tri.x == tri.z)
      return "triangle " + std::to_string(t) +
             " uses one vertex twice; a triangle needs three distinct vertices";
    if (isDegenerate(mesh.positions[tri.x], mesh.positions[tri.y], mesh.positions[tri.z]))
      return "triangle " + std::to_string(t) + " (vertices " + std::to_string(tri.x) + ", " +
             std::to_string(tri.y) + ", " + std::to_string(tri.z) +
             ") has no area; triangles must not be degenerate";
  }
  return std::nullopt;
}

std::size_t removeUnusedVertices(TriangleMesh& mesh) {
  constexpr unsigned kUnused = ~0u;
  std::vector<unsigned> newIndex(mesh.positions.size(), kUnused);
  for (const glm::uvec3& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) newIndex[t[k]] = 0;
  unsigned next = 0;
  for (std::size_t i = 0; i < newIndex.size(); ++i) {
    if (newIndex[i] == kUnused) continue;
    newIndex[i] = next;
    mesh.positions[next] = mesh.positions[i];
    if (!mesh.normals.empty()) mesh.normals[next] = mesh.normals[i];
    if (!mesh.uvs.empty()) mesh.uvs[next] = mesh.uvs[i];
    ++next;
  }
  const std::size_t removed = mesh.positions.size() - next;
  mesh.positions.resize(next);
  if (!mesh.normals.empty()) mesh.normals.resize(next);
  if (!mesh.uvs.empty()) mesh.uvs.resize(next);
  for (glm::uvec3& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) t[k] = newIndex[t[k]];
  return removed;
}

void computeVertexNormals(TriangleMesh& mesh) {
  std::vector<glm::dvec3> sums(mesh.positions.size(), glm::dvec3(0.0));
  for (const glm::uvec3& t : mesh.triangles) {
    const glm::dvec3 n = faceNormalTimesTwoArea(mesh, t);
    if (!spline::isFinite(n)) continue;
    for (int k = 0; k < 3; ++k) sums[t[k]] += n;
  }
  for (glm::dvec3& n : sums) {
    const double length = glm::length(n);
    n = length > 0.0 && std::isfinite(length) ? n / length : glm::dvec3(0.0, 0.0, 1.0);
  }
  mesh.normals = std::move(sums);
}

MeshRepair removeDegenerateTriangles(TriangleMesh& mesh) {
  if (auto problem = structureProblem(mesh)) throw Error(SourceLoc{mesh.name, 0, 0}, *problem);
  MeshRepair repair;

  // Drop the triangles that cannot be rendered.
  std::erase_if(mesh.triangles, [&](const glm::uvec3& t) {
    const bool bad = t.x == t.y || t.y == t.z || t.x == t.z ||
                     isDegenerate(mesh.positions[t.x], mesh.positions[t.y], mesh.positions[t.z]);
    repair.removedTriangles += bad;
    return bad;
  });
  repair.removedVertices = removeUnusedVertices(mesh);

  // Repair the attributes of the vertices that remain.
  if (!mesh.normals.empty()) {
    std::vector<std::size_t> broken;
    for (std::size_t i = 0; i < mesh.normals.size(); ++i) {
      const glm::dvec3& n = mesh.normals[i];
      const double length = glm::length(n);
      if (spline::isFinite(n) && length > 1e-30 && std::isfinite(length))
        mesh.normals[i] = n / length;
      else
        broken.push_back(i);
    }
    if (!broken.empty()) {
      std::vector<glm::dvec3> keep = mesh.normals;
      computeVertexNormals(mesh);
      for (std::size_t i = 0, b = 0; i < keep.size(); ++i) {
        if (b < broken.size() && broken[b] == i)
          ++b;
        else
          mesh.normals[i] = keep[i];
      }
      repair.repairedNormals = broken.size();
    }
  }
  for (glm::dvec2& uv : mesh.uvs)
    if (!spline::isFinite(uv)) {
      uv = glm::dvec2(0.0);
      ++repair.repairedUvs;
    }
  return repair;
}

void transformMesh(TriangleMesh& mesh, const glm::dmat4& worldFromObject) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (!std::isfinite(worldFromObject[c][r]))
        throw Error(SourceLoc{mesh.name, 0, 0},
                    "the transform has a non-finite entry; transforms must be finite");
  const glm::dmat3 linear = linearPart(worldFromObject);
  const double det = glm::determinant(linear);
  const double stretch = maxStretch(worldFromObject);
  if (!(std::abs(det) > 1e-12 * stretch * stretch * stretch))
    throw Error(SourceLoc{mesh.name, 0, 0},
                "the transform is singular (it flattens the object); scales must not be 0");
  const glm::dmat3 normalFromObject = glm::transpose(glm::inverse(linear));
  for (glm::dvec3& p : mesh.positions) p = glm::dvec3(worldFromObject * glm::dvec4(p, 1.0));
  for (glm::dvec3& n : mesh.normals) n = glm::normalize(normalFromObject * n);
  if (det < 0.0)
    for (glm::uvec3& t : mesh.triangles) std::swap(t.y, t.z);
}

double maxStretch(const glm::dmat4& worldFromObject) {
  const glm::dmat3 a = linearPart(worldFromObject);
  return std::sqrt(std::max(0.0, largestEigenvalue(glm::transpose(a) * a)));
}

void appendMesh(TriangleMesh& mesh, const TriangleMesh& part) {
  if (mesh.positions.empty() && mesh.triangles.empty()) {
    std::string name = mesh.name;
    mesh = part;
    if (!name.empty()) mesh.name = std::move(name);
    return;
  }
  TriangleMesh added = part;
  if (mesh.normals.empty() != added.normals.empty()) {
    if (mesh.normals.empty())
      computeVertexNormals(mesh);
    else
      computeVertexNormals(added);
  }
  if (mesh.uvs.empty() != added.uvs.empty()) {
    if (mesh.uvs.empty())
      mesh.uvs.assign(mesh.positions.size(), glm::dvec2(0.0));
    else
      added.uvs.assign(added.positions.size(), glm::dvec2(0.0));
  }
  const unsigned offset = static_cast<unsigned>(mesh.positions.size());
  mesh.positions.insert(mesh.positions.end(), added.positions.begin(), added.positions.end());
  mesh.normals.insert(mesh.normals.end(), added.normals.begin(), added.normals.end());
  mesh.uvs.insert(mesh.uvs.end(), added.uvs.begin(), added.uvs.end());
  for (const glm::uvec3& t : added.triangles) mesh.triangles.push_back(t + glm::uvec3(offset));
}

}  // namespace flypath::geometry
