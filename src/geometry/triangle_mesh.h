#pragma once

// The triangle mesh every shape becomes before rendering: indexed triangles with per-vertex
// normals and texture coordinates, plus the checks that keep NaN and degenerate triangles
// from reaching the renderer (Embree drops such primitives silently).

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace flypath::geometry {

struct TriangleMesh {
  std::string name;
  std::vector<glm::dvec3> positions;
  std::vector<glm::dvec3> normals;  // unit, one per position; or empty
  std::vector<glm::dvec2> uvs;      // texture coordinates, one per position; or empty
  // Vertex indices, counter-clockwise seen from the side the normals point to.
  std::vector<glm::uvec3> triangles;

  std::size_t vertexCount() const { return positions.size(); }
  std::size_t triangleCount() const { return triangles.size(); }
};

// A triangle counts as degenerate when twice its area, |(b-a) x (c-a)|, is at most this
// fraction of its longest edge squared: its height is a 1e-12th of its length or less.
inline constexpr double kDegenerateRatio = 1e-12;

// True when the triangle with these corners is degenerate (see kDegenerateRatio) or has a
// non-finite corner.
bool isDegenerate(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c);

// Why `mesh` must not be rendered, or nothing: attribute arrays of the wrong length, an index
// out of range, a non-finite position, normal or texture coordinate, a normal that is not of
// unit length (within 1e-6), a repeated index or a degenerate triangle. Indices in messages
// are 0-based.
std::optional<std::string> meshProblem(const TriangleMesh& mesh);

// What removeDegenerateTriangles dropped and repaired.
struct MeshRepair {
  std::size_t removedTriangles = 0;  // with a non-finite corner, a repeated index or no area
  std::size_t repairedNormals = 0;   // non-finite or zero normals replaced
  std::size_t repairedUvs = 0;       // non-finite texture coordinates set to (0, 0)
  std::size_t removedVertices = 0;   // no longer used by any triangle
};

// Makes `mesh` pass meshProblem (unless its arrays have the wrong length or an index is out
// of range, which is a programming error and throws flypath::Error): drops triangles that
// have a non-finite corner, a repeated index or are degenerate; replaces normals that are
// non-finite or zero by the area-weighted normal of the vertex's triangles (or +z if it has
// none) and renormalizes the rest; sets non-finite texture coordinates to (0, 0); removes
// vertices no triangle uses.
MeshRepair removeDegenerateTriangles(TriangleMesh& mesh);

// Removes vertices that no triangle uses, keeping the order of the rest; returns how many.
std::size_t removeUnusedVertices(TriangleMesh& mesh);

// Area-weighted vertex normals from the triangles, replacing mesh.normals. A vertex of no
// (non-degenerate) triangle gets +z.
void computeVertexNormals(TriangleMesh& mesh);

// Applies worldFromObject to the mesh: positions as points, normals by the inverse transpose
// of the linear part (renormalized). A transform that mirrors (negative determinant) also
// reverses each triangle's winding so that it stays counter-clockwise about its normals.
// Throws flypath::Error if the matrix is not finite or its linear part is singular.
void transformMesh(TriangleMesh& mesh, const glm::dmat4& worldFromObject);

// The largest factor by which worldFromObject stretches a length (the spectral norm of its
// linear part): a deviation d in object space is at most d times this in world space.
double maxStretch(const glm::dmat4& worldFromObject);

// Appends `part` to `mesh` (indices shifted). An attribute that only one of them has is
// completed for the other: computed vertex normals, texture coordinates (0, 0).
void appendMesh(TriangleMesh& mesh, const TriangleMesh& part);

}  // namespace flypath::geometry
