#pragma once

// Distances between triangle meshes: the closest point of a mesh to a point (through a
// bounding volume hierarchy), and the Hausdorff distance between two meshes, sampled.

#include <cstddef>
#include <vector>

#include <glm/vec3.hpp>

#include "geometry/triangle_mesh.h"

namespace flypath::geometry {

// The point of triangle (a, b, c) closest to p (Ericson, "Real-Time Collision Detection",
// 5.1.5: by the Voronoi region of p among the vertices, edges and face). Works for degenerate
// triangles too.
glm::dvec3 closestPointOnTriangle(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b,
                                  const glm::dvec3& c);

// A bounding volume hierarchy over a mesh's triangles (boxes split at the median of the
// longest axis, at most 4 triangles a leaf) for closest-point queries.
class TriangleBvh {
 public:
  explicit TriangleBvh(const TriangleMesh& mesh);

  // The distance from p to the nearest point of the mesh (infinity for a mesh without
  // triangles): branch and bound, nearest box first.
  double distance(const glm::dvec3& p) const;

 private:
  struct Node {
    glm::dvec3 lo{0.0};
    glm::dvec3 hi{0.0};
    unsigned first = 0;  // leaf: first triangle in order_; inner: index of the left child
    unsigned count = 0;  // leaf: number of triangles; inner: 0 (right child = left + 1)
  };
  void build(unsigned node, unsigned begin, unsigned end, std::vector<glm::dvec3>& centroids);

  const TriangleMesh& mesh_;
  std::vector<unsigned> order_;
  std::vector<Node> nodes_;
};

// The largest distance from the surface of `from` to the surface of `to`, sampled at every
// vertex, edge midpoint and triangle centroid of `from` (the one-sided Hausdorff distance, as
// Metro does it: Cignoni, Rocchini and Scopigno, 1998, with a fixed sample pattern). 0 for a
// mesh without triangles, infinity towards one.
double oneSidedHausdorff(const TriangleMesh& from, const TriangleMesh& to);

// The symmetric (two-sided) Hausdorff distance: the larger of the two one-sided distances.
double hausdorffDistance(const TriangleMesh& a, const TriangleMesh& b);

}  // namespace flypath::geometry
