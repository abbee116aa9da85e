#include "geometry/mesh_welding.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace flypath::geometry {

namespace {

struct CellKey {
  std::int64_t x, y, z;
  bool operator==(const CellKey&) const = default;
};

struct CellKeyHash {
  std::size_t operator()(const CellKey& k) const {
    std::uint64_t h = static_cast<std::uint64_t>(k.x) * 0x9E3779B97F4A7C15ull;
    h ^= static_cast<std::uint64_t>(k.y) * 0xC2B2AE3D27D4EB4Full + (h << 6) + (h >> 2);
    h ^= static_cast<std::uint64_t>(k.z) * 0x165667B19E3779F9ull + (h << 6) + (h >> 2);
    return static_cast<std::size_t>(h);
  }
};

std::int64_t cellCoordinate(double x, double cellSize) {
  const double c = std::floor(x / cellSize);
  return static_cast<std::int64_t>(std::clamp(c, -4.0e18, 4.0e18));
}

struct PositionHash {
  std::size_t operator()(const glm::dvec3& p) const {
    return std::hash<double>()(p.x) ^ (std::hash<double>()(p.y) * 31) ^
           (std::hash<double>()(p.z) * 1000003);
  }
};

struct PositionEqual {
  bool operator()(const glm::dvec3& a, const glm::dvec3& b) const {
    return a.x == b.x && a.y == b.y && a.z == b.z;
  }
};

bool sameAttributes(const TriangleMesh& mesh, unsigned i, unsigned j) {
  if (!mesh.normals.empty() && glm::length(mesh.normals[i] - mesh.normals[j]) > 1e-9) return false;
  if (!mesh.uvs.empty() && glm::length(mesh.uvs[i] - mesh.uvs[j]) > 1e-12) return false;
  return true;
}

}  // namespace

double defaultWeldEpsilon(const TriangleMesh& mesh) {
  if (mesh.positions.empty()) return 0.0;
  glm::dvec3 lo = mesh.positions.front();
  glm::dvec3 hi = lo;
  for (const glm::dvec3& p : mesh.positions) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  return 1e-10 * glm::length(hi - lo);
}

WeldResult weldVertices(TriangleMesh& mesh, double epsilon, std::span<const unsigned> candidates) {
  WeldResult result;
  const std::size_t n = mesh.positions.size();
  if (n == 0) return result;
  std::vector<unsigned> all;
  if (candidates.empty()) {
    all.resize(n);
    for (unsigned i = 0; i < n; ++i) all[i] = i;
    candidates = all;
  }

  // Snap: each vertex takes the position of the first earlier representative within epsilon.
  if (epsilon > 0.0 && std::isfinite(epsilon)) {
    std::unordered_multimap<CellKey, unsigned, CellKeyHash> grid;
    grid.reserve(candidates.size());
    const double epsilon2 = epsilon * epsilon;
    for (unsigned i : candidates) {
      glm::dvec3& p = mesh.positions[i];
      const CellKey key{cellCoordinate(p.x, epsilon), cellCoordinate(p.y, epsilon),
                        cellCoordinate(p.z, epsilon)};
      bool snapped = false;
      for (int dx = -1; dx <= 1 && !snapped; ++dx)
        for (int dy = -1; dy <= 1 && !snapped; ++dy)
          for (int dz = -1; dz <= 1 && !snapped; ++dz) {
            auto [first, last] = grid.equal_range(CellKey{key.x + dx, key.y + dy, key.z + dz});
            for (auto it = first; it != last; ++it) {
              const glm::dvec3& q = mesh.positions[it->second];
              const glm::dvec3 d = q - p;
              if (glm::dot(d, d) <= epsilon2) {
                if (!PositionEqual()(p, q)) ++result.snappedVertices;
                p = q;
                snapped = true;
                break;
              }
            }
          }
      if (!snapped) grid.emplace(key, i);
    }
  }

  // Merge: vertices with identical positions and equal attributes become one.
  std::unordered_multimap<glm::dvec3, unsigned, PositionHash, PositionEqual> byPosition;
  byPosition.reserve(candidates.size());
  std::vector<unsigned> remap(n);
  for (unsigned i = 0; i < n; ++i) remap[i] = i;
  for (unsigned i : candidates) {
    auto [first, last] = byPosition.equal_range(mesh.positions[i]);
    for (auto it = first; it != last; ++it)
      if (sameAttributes(mesh, it->second, i)) {
        remap[i] = it->second;
        break;
      }
    if (remap[i] == i) byPosition.emplace(mesh.positions[i], i);
  }
  for (glm::uvec3& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) t[k] = remap[t[k]];
  result.mergedVertices = removeUnusedVertices(mesh);
  return result;
}

std::vector<unsigned> positionClasses(const TriangleMesh& mesh) {
  std::unordered_map<glm::dvec3, unsigned, PositionHash, PositionEqual> first;
  first.reserve(mesh.positions.size());
  std::vector<unsigned> classes(mesh.positions.size());
  for (unsigned i = 0; i < mesh.positions.size(); ++i)
    classes[i] = first.emplace(mesh.positions[i], i).first->second;
  return classes;
}

EdgeTopology edgeTopology(const TriangleMesh& mesh) {
  const std::vector<unsigned> classes = positionClasses(mesh);
  struct Use {
    int forward = 0;  // a -> b
    int backward = 0;
  };
  std::unordered_map<std::uint64_t, Use> edges;
  edges.reserve(mesh.triangles.size() * 2);
  for (const glm::uvec3& t : mesh.triangles) {
    const unsigned c[3] = {classes[t.x], classes[t.y], classes[t.z]};
    if (c[0] == c[1] || c[1] == c[2] || c[0] == c[2]) continue;
    for (int k = 0; k < 3; ++k) {
      const unsigned from = c[k];
      const unsigned to = c[(k + 1) % 3];
      const std::uint64_t key = (std::uint64_t(std::min(from, to)) << 32) | std::max(from, to);
      Use& use = edges[key];
      (from < to ? use.forward : use.backward)++;
    }
  }
  EdgeTopology topology;
  topology.edgeCount = edges.size();
  for (const auto& [key, use] : edges) {
    const int uses = use.forward + use.backward;
    if (uses == 1)
      topology.boundaryEdges.push_back(MeshEdge{unsigned(key >> 32), unsigned(key & 0xffffffffu)});
    else if (uses > 2)
      ++topology.nonManifoldEdges;
    else if (use.forward != 1)
      ++topology.misorientedEdges;
  }
  std::sort(
      topology.boundaryEdges.begin(), topology.boundaryEdges.end(),
      [](const MeshEdge& x, const MeshEdge& y) { return x.a != y.a ? x.a < y.a : x.b < y.b; });
  return topology;
}

}  // namespace flypath::geometry
