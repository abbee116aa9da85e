#include "geometry/triangle_mesh.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "core/error.h"
#include "geometry/worker_threads.h"
#include "spline/finite.h"

namespace flypath::geometry {

namespace {

// Items per parallel range: big meshes (a million triangles) are checked and repaired on
// every thread; small ones stay on the caller's.
constexpr std::size_t kGrain = 1 << 14;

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
  const std::size_t t =
      parallelFindFirst(mesh.triangles.size(), kGrain, [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) {
          const glm::uvec3& tri = mesh.triangles[i];
          if (tri.x >= n || tri.y >= n || tri.z >= n) return i;
        }
        return end;
      });
  if (t < mesh.triangles.size())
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
  // Each check finds the first offender (in parallel, the same one whatever the threads).
  const auto first = [](std::size_t count, const auto& bad) {
    return parallelFindFirst(count, kGrain, [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i)
        if (bad(i)) return i;
      return end;
    });
  };
  if (const std::size_t i =
          first(mesh.positions.size(),
                [&](std::size_t i) { return !spline::isFinite(mesh.positions[i]); });
      i < mesh.positions.size())
    return "vertex " + std::to_string(i) + " has the non-finite position " +
           vectorText(mesh.positions[i]) + "; positions must be finite";
  if (const std::size_t i = first(mesh.normals.size(),
                                  [&](std::size_t i) {
                                    const glm::dvec3& n = mesh.normals[i];
                                    return !spline::isFinite(n) ||
                                           !(std::abs(glm::length(n) - 1.0) <= 1e-6);
                                  });
      i < mesh.normals.size())
    return "vertex " + std::to_string(i) + " has the normal " + vectorText(mesh.normals[i]) +
           "; normals must be finite and of unit length";
  if (const std::size_t i =
          first(mesh.uvs.size(), [&](std::size_t i) { return !spline::isFinite(mesh.uvs[i]); });
      i < mesh.uvs.size())
    return "vertex " + std::to_string(i) +
           " has non-finite texture coordinates; they must be finite";
  const auto repeated = [](const glm::uvec3& tri) {
    return tri.x == tri.y || tri.y == tri.z || tri.x == tri.z;
  };
  const std::size_t t = first(mesh.triangles.size(), [&](std::size_t t) {
    const glm::uvec3& tri = mesh.triangles[t];
    return repeated(tri) ||
           isDegenerate(mesh.positions[tri.x], mesh.positions[tri.y], mesh.positions[tri.z]);
  });
  if (t < mesh.triangles.size()) {
    const glm::uvec3& tri = mesh.triangles[t];
    if (repeated(tri))
      return "triangle " + std::to_string(t) +
             " uses one vertex twice; a triangle needs three distinct vertices";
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
  // Nothing unused (a mesh read or repaired once already): nothing to move.
  if (std::find(newIndex.begin(), newIndex.end(), kUnused) == newIndex.end()) return 0;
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
  if (removed > 0)
    parallelRanges(mesh.triangles.size(), kGrain, [&](std::size_t begin, std::size_t end) {
      for (std::size_t t = begin; t < end; ++t)
        for (int k = 0; k < 3; ++k) mesh.triangles[t][k] = newIndex[mesh.triangles[t][k]];
    });
  return removed;
}

void computeVertexNormals(TriangleMesh& mesh) {
  std::vector<glm::dvec3> sums(mesh.positions.size(), glm::dvec3(0.0));
  for (const glm::uvec3& t : mesh.triangles) {
    const glm::dvec3 n = faceNormalTimesTwoArea(mesh, t);
    if (!spline::isFinite(n)) continue;
    for (int k = 0; k < 3; ++k) sums[t[k]] += n;
  }
  parallelRanges(sums.size(), kGrain, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      glm::dvec3& n = sums[i];
      const double length = glm::length(n);
      n = length > 0.0 && std::isfinite(length) ? n / length : glm::dvec3(0.0, 0.0, 1.0);
    }
  });
  mesh.normals = std::move(sums);
}

MeshRepair removeDegenerateTriangles(TriangleMesh& mesh) {
  if (auto problem = structureProblem(mesh)) throw Error(SourceLoc{mesh.name, 0, 0}, *problem);
  MeshRepair repair;

  // Drop the triangles that cannot be rendered (judged in parallel, removed in order).
  std::vector<unsigned char> bad(mesh.triangles.size());
  parallelRanges(mesh.triangles.size(), kGrain, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      const glm::uvec3& t = mesh.triangles[i];
      bad[i] = t.x == t.y || t.y == t.z || t.x == t.z ||
               isDegenerate(mesh.positions[t.x], mesh.positions[t.y], mesh.positions[t.z]);
    }
  });
  std::size_t kept = 0;
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i)
    if (!bad[i]) mesh.triangles[kept++] = mesh.triangles[i];
  repair.removedTriangles = mesh.triangles.size() - kept;
  mesh.triangles.resize(kept);
  std::vector<unsigned char>().swap(bad);
  repair.removedVertices = removeUnusedVertices(mesh);

  // Repair the attributes of the vertices that remain.
  if (!mesh.normals.empty()) {
    std::vector<unsigned char> brokenNormal(mesh.normals.size());
    parallelRanges(mesh.normals.size(), kGrain, [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i) {
        const glm::dvec3& n = mesh.normals[i];
        const double length = glm::length(n);
        if (spline::isFinite(n) && length > 1e-30 && std::isfinite(length))
          mesh.normals[i] = n / length;
        else
          brokenNormal[i] = 1;
      }
    });
    std::vector<std::size_t> broken;
    for (std::size_t i = 0; i < brokenNormal.size(); ++i)
      if (brokenNormal[i]) broken.push_back(i);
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
  parallelRanges(mesh.positions.size(), kGrain, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      glm::dvec3& p = mesh.positions[i];
      p = glm::dvec3(worldFromObject * glm::dvec4(p, 1.0));
    }
  });
  parallelRanges(mesh.normals.size(), kGrain, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
      mesh.normals[i] = glm::normalize(normalFromObject * mesh.normals[i]);
  });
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
