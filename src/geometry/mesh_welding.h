#pragma once

// Welding: vertices of separately tessellated patches that meet on a shared boundary are
// made to coincide exactly, and the edge topology that says whether a model came out
// watertight.

#include <cstddef>
#include <span>
#include <vector>

#include "geometry/triangle_mesh.h"

namespace flypath::geometry {

struct WeldResult {
  std::size_t snappedVertices = 0;  // moved onto another vertex's position
  std::size_t mergedVertices = 0;   // removed as a duplicate of another vertex
};

// A welding distance for `mesh`: 1e-10 times the diagonal of its bounding box, far below
// any tessellation tolerance and far above the rounding of positions computed two ways.
double defaultWeldEpsilon(const TriangleMesh& mesh);

// Welds the vertices of `mesh`: a vertex within `epsilon` of an earlier one (in vertex order)
// takes that vertex's position exactly, so shared boundaries become bitwise identical
// (what a watertight ray tracer needs). Vertices that then agree in position, normal (to
// 1e-9) and texture coordinates (to 1e-12) are merged into one. Vertices that only share a
// position, such as the two sides of a crease or a texture seam, stay separate. Triangles
// that collapse are left for removeDegenerateTriangles. With `candidates` only those vertices
// take part (the tessellator passes the patch boundaries); unused vertices are removed
// either way. O(n) expected (a hash grid).
WeldResult weldVertices(TriangleMesh& mesh, double epsilon,
                        std::span<const unsigned> candidates = {});

// For each vertex the smallest index of a vertex with the bitwise identical position.
std::vector<unsigned> positionClasses(const TriangleMesh& mesh);

// An edge between two positions, by their position classes (a < b).
struct MeshEdge {
  unsigned a = 0;
  unsigned b = 0;
};

// The edges of `mesh` taken by position (so seams and creases count as joined).
struct EdgeTopology {
  std::size_t edgeCount = 0;
  std::vector<MeshEdge> boundaryEdges;  // used by one triangle
  std::size_t nonManifoldEdges = 0;     // used by three or more triangles
  std::size_t misorientedEdges = 0;     // used twice in the same direction
};

// The edge topology of `mesh`; a closed, consistently oriented surface has no boundary,
// non-manifold or misoriented edges. Collapsed triangles (two corners at one position) are
// skipped.
EdgeTopology edgeTopology(const TriangleMesh& mesh);

}  // namespace flypath::geometry
