#include "geometry/mesh_simplify.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <meshoptimizer.h>

#include <glm/common.hpp>

namespace flypath::geometry {

namespace {

// A mesh with its vertices welded for simplification: vertices at one position with one
// normal become one (a texture seam, the many pole vertices of a latitude-longitude sphere),
// while a crease, where the normals differ, stays split. `original` names for each welded
// vertex the first original vertex it stands for.
struct WeldedMesh {
  std::vector<unsigned> indices;   // 3 per triangle, into `original`
  std::vector<unsigned> original;  // welded vertex -> original vertex
};

WeldedMesh weldForSimplification(const TriangleMesh& mesh) {
  struct Key {
    float position[3];
    std::int16_t normal[3];
    std::int16_t pad;
  };
  std::vector<Key> keys(mesh.positions.size());
  std::memset(keys.data(), 0, keys.size() * sizeof(Key));  // the padding is hashed too
  for (std::size_t i = 0; i < keys.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      keys[i].position[k] = static_cast<float>(mesh.positions[i][k]);
      if (!mesh.normals.empty())
        keys[i].normal[k] = static_cast<std::int16_t>(std::lround(mesh.normals[i][k] * 1000.0));
    }
  std::vector<unsigned> indices;
  indices.reserve(3 * mesh.triangles.size());
  for (const glm::uvec3& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) indices.push_back(t[k]);
  std::vector<unsigned> remap(keys.size());
  const std::size_t unique = meshopt_generateVertexRemap(
      remap.data(), indices.data(), indices.size(), keys.data(), keys.size(), sizeof(Key));
  WeldedMesh welded;
  welded.original.assign(unique, 0);
  std::vector<char> seen(unique, 0);
  for (std::size_t i = 0; i < keys.size(); ++i)
    if (remap[i] != ~0u && !seen[remap[i]]) {
      seen[remap[i]] = 1;
      welded.original[remap[i]] = static_cast<unsigned>(i);
    }
  welded.indices.resize(indices.size());
  meshopt_remapIndexBuffer(welded.indices.data(), indices.data(), indices.size(), remap.data());
  return welded;
}

// The mesh made of `triangles` (indices into `source`), its unused vertices removed and its
// degenerate triangles dropped.
TriangleMesh meshFromTriangles(const TriangleMesh& source, std::vector<glm::uvec3> triangles) {
  TriangleMesh mesh;
  mesh.name = source.name;
  std::vector<unsigned> newIndex(source.positions.size(), std::numeric_limits<unsigned>::max());
  for (glm::uvec3& t : triangles)
    for (int k = 0; k < 3; ++k) {
      unsigned& slot = newIndex[t[k]];
      if (slot == std::numeric_limits<unsigned>::max()) {
        slot = static_cast<unsigned>(mesh.positions.size());
        mesh.positions.push_back(source.positions[t[k]]);
        if (!source.normals.empty()) mesh.normals.push_back(source.normals[t[k]]);
        if (!source.uvs.empty()) mesh.uvs.push_back(source.uvs[t[k]]);
      }
      t[k] = slot;
    }
  mesh.triangles = std::move(triangles);
  removeDegenerateTriangles(mesh);
  return mesh;
}

// Shares `budget` out in proportion to `counts` (rounded down, so the sum stays within it).
std::vector<std::size_t> proportionalShares(const std::vector<std::size_t>& counts,
                                            std::size_t budget) {
  std::size_t total = 0;
  for (std::size_t c : counts) total += c;
  std::vector<std::size_t> shares(counts.size());
  for (std::size_t i = 0; i < counts.size(); ++i)
    shares[i] =
        total <= budget
            ? counts[i]
            : static_cast<std::size_t>(static_cast<long double>(budget) * counts[i] / total);
  return shares;
}

}  // namespace

SimplifiedMeshes simplifyMeshes(std::span<const TriangleMesh* const> meshes,
                                std::size_t maxTriangles) {
  SimplifiedMeshes result;
  for (const TriangleMesh* mesh : meshes) result.inputTriangles += mesh->triangles.size();
  if (result.inputTriangles <= maxTriangles) {
    for (const TriangleMesh* mesh : meshes) result.meshes.push_back(*mesh);
    result.outputTriangles = result.inputTriangles;
    return result;
  }

  // All meshes, welded, in one index buffer, so the collapses go wherever the error is
  // smallest. Positions as meshoptimizer takes them (float), relative to the common centre so
  // that a scene far from the origin keeps its precision.
  std::vector<WeldedMesh> welded;
  glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const TriangleMesh* mesh : meshes) {
    welded.push_back(weldForSimplification(*mesh));
    for (const glm::dvec3& p : mesh->positions) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
  }
  const glm::dvec3 centre = 0.5 * (lo + hi);
  std::vector<unsigned> firstVertex;  // of each mesh in the merged buffer
  std::vector<unsigned> indices;
  std::vector<float> xyz;
  unsigned vertexCount = 0;
  for (std::size_t m = 0; m < meshes.size(); ++m) {
    firstVertex.push_back(vertexCount);
    for (unsigned i : welded[m].indices) indices.push_back(vertexCount + i);
    for (unsigned v : welded[m].original)
      for (int k = 0; k < 3; ++k)
        xyz.push_back(static_cast<float>(meshes[m]->positions[v][k] - centre[k]));
    vertexCount += static_cast<unsigned>(welded[m].original.size());
  }
  firstVertex.push_back(vertexCount);
  const float scale = meshopt_simplifyScale(xyz.data(), vertexCount, 3 * sizeof(float));

  // Quadric edge collapse down to the budget; no error limit (1 = the whole extent).
  std::vector<unsigned> kept(indices.size());
  float relativeError = 0.0f;
  kept.resize(meshopt_simplify(kept.data(), indices.data(), indices.size(), xyz.data(), vertexCount,
                               3 * sizeof(float), 3 * maxTriangles, 1.0f, 0, &relativeError));
  result.errorEstimate = static_cast<double>(relativeError) * scale;

  // Back to the meshes: a collapse never joins two meshes' vertices (they share no edge).
  std::vector<std::vector<glm::uvec3>> triangles(meshes.size());
  for (std::size_t i = 0; i < kept.size(); i += 3) {
    const std::size_t m =
        std::upper_bound(firstVertex.begin(), firstVertex.end(), kept[i]) - firstVertex.begin() - 1;
    const unsigned base = firstVertex[m], end = firstVertex[m + 1];
    // meshoptimizer moves a seam vertex together with its twin on the same side, so a
    // triangle's corners stay in one mesh; a triangle that did not is dropped, not misread.
    if (kept[i + 1] < base || kept[i + 1] >= end || kept[i + 2] < base || kept[i + 2] >= end)
      continue;
    triangles[m].push_back(glm::uvec3(kept[i] - base, kept[i + 1] - base, kept[i + 2] - base));
  }

  // Topology (creases at every corner, many small locked parts) can stop the collapse above
  // the budget, after it took what it could from the meshes that do collapse. Then each mesh
  // gets a share of the budget in proportion to its triangles and is collapsed alone to it,
  // and a mesh that still does not fit is clustered down to its share.
  std::size_t kept3 = kept.size();
  if (kept3 > 3 * maxTriangles) {
    std::vector<std::size_t> counts(meshes.size());
    for (std::size_t m = 0; m < meshes.size(); ++m) counts[m] = meshes[m]->triangles.size();
    const std::vector<std::size_t> shares = proportionalShares(counts, maxTriangles);
    result.errorEstimate = 0.0;
    for (std::size_t m = 0; m < meshes.size(); ++m) {
      const float* meshXyz = xyz.data() + 3 * std::size_t(firstVertex[m]);
      const std::size_t meshVertices = firstVertex[m + 1] - firstVertex[m];
      const float meshScale = meshopt_simplifyScale(meshXyz, meshVertices, 3 * sizeof(float));
      const std::vector<unsigned>& own = welded[m].indices;
      std::vector<unsigned> out(own.size());
      float error = 0.0f;
      std::size_t count =
          meshopt_simplify(out.data(), own.data(), own.size(), meshXyz, meshVertices,
                           3 * sizeof(float), 3 * shares[m], 1.0f, 0, &error);
      if (count > 3 * shares[m]) {
        result.clusteredMeshes.push_back(m);
        const std::vector<unsigned> collapsed(out.begin(), out.begin() + count);
        // Clustering aims at the target from below; a few tries with a lower aim catch the
        // rare overshoot, and a mesh is dropped rather than the budget broken.
        std::size_t target = 3 * shares[m];
        for (int attempt = 0; attempt < 8 && count > 3 * shares[m]; ++attempt) {
          count = meshopt_simplifySloppy(out.data(), collapsed.data(), collapsed.size(), meshXyz,
                                         meshVertices, 3 * sizeof(float), target, 1.0f, &error);
          target = target * 3 / 4;
        }
        if (count > 3 * shares[m]) count = 0;
      }
      triangles[m].clear();
      for (std::size_t i = 0; i < count; i += 3)
        triangles[m].push_back(glm::uvec3(out[i], out[i + 1], out[i + 2]));
      result.errorEstimate = std::max(result.errorEstimate, static_cast<double>(error) * meshScale);
    }
  }

  for (std::size_t m = 0; m < meshes.size(); ++m) {
    for (glm::uvec3& t : triangles[m])
      for (int k = 0; k < 3; ++k) t[k] = welded[m].original[t[k]];
    result.meshes.push_back(meshFromTriangles(*meshes[m], std::move(triangles[m])));
    result.outputTriangles += result.meshes.back().triangles.size();
  }
  return result;
}

}  // namespace flypath::geometry
