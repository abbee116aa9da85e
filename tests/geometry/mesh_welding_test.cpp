#include "geometry/mesh_welding.h"

#include <cmath>

#include <gtest/gtest.h>

namespace flypath::geometry {
namespace {

// Two triangles sharing the edge (1,0,0)-(0,1,0), stored separately with the shared
// corners a rounding error apart.
TriangleMesh twoTriangles(const glm::dvec2& uvOfSecond) {
  TriangleMesh m;
  const double e = 1e-15;
  m.positions = {glm::dvec3(0, 0, 0),     glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0),
                 glm::dvec3(1 + e, 0, 0), glm::dvec3(1, 1, 0), glm::dvec3(0, 1 - e, 0)};
  m.normals.assign(6, glm::dvec3(0, 0, 1));
  m.uvs = {glm::dvec2(0, 0), glm::dvec2(1, 0),
           glm::dvec2(0, 1), glm::dvec2(1, 0) + uvOfSecond,
           glm::dvec2(1, 1), glm::dvec2(0, 1) + uvOfSecond};
  m.triangles = {glm::uvec3(0, 1, 2), glm::uvec3(3, 4, 5)};
  return m;
}

TEST(MeshWelding, CoincidentVerticesWithEqualAttributesMerge) {
  TriangleMesh m = twoTriangles(glm::dvec2(0.0));
  EXPECT_EQ(edgeTopology(m).boundaryEdges.size(), 6u);  // not yet joined
  const WeldResult result = weldVertices(m, defaultWeldEpsilon(m));
  EXPECT_EQ(result.snappedVertices, 2u);
  EXPECT_EQ(result.mergedVertices, 2u);
  EXPECT_EQ(m.vertexCount(), 4u);
  const EdgeTopology topology = edgeTopology(m);
  EXPECT_EQ(topology.edgeCount, 5u);
  EXPECT_EQ(topology.boundaryEdges.size(), 4u);
  EXPECT_EQ(topology.misorientedEdges, 0u);
}

TEST(MeshWelding, SeamVerticesShareThePositionButStaySeparate) {
  TriangleMesh m = twoTriangles(glm::dvec2(0.5, 0.0));  // a texture seam along the edge
  const WeldResult result = weldVertices(m, defaultWeldEpsilon(m));
  EXPECT_EQ(result.snappedVertices, 2u);
  EXPECT_EQ(result.mergedVertices, 0u);
  EXPECT_EQ(m.vertexCount(), 6u);
  EXPECT_EQ(m.positions[3], m.positions[1]);  // bitwise, as a watertight ray tracer needs
  EXPECT_EQ(m.positions[5], m.positions[2]);
  EXPECT_EQ(edgeTopology(m).boundaryEdges.size(), 4u);  // joined by position
}

TEST(MeshWelding, FarVerticesStayApart) {
  TriangleMesh m = twoTriangles(glm::dvec2(0.0));
  m.positions[3].x = 1.0 + 1e-6;
  weldVertices(m, defaultWeldEpsilon(m));
  EXPECT_EQ(m.vertexCount(), 5u);
  EXPECT_EQ(edgeTopology(m).boundaryEdges.size(), 6u);
}

TEST(MeshWelding, TopologyFindsNonManifoldAndMisorientedEdges) {
  // A closed tetrahedron, consistently oriented.
  TriangleMesh m;
  m.positions = {glm::dvec3(0, 0, 0), glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0),
                 glm::dvec3(0, 0, 1)};
  m.triangles = {glm::uvec3(0, 2, 1), glm::uvec3(0, 1, 3), glm::uvec3(1, 2, 3),
                 glm::uvec3(0, 3, 2)};
  EdgeTopology topology = edgeTopology(m);
  EXPECT_EQ(topology.edgeCount, 6u);
  EXPECT_TRUE(topology.boundaryEdges.empty());
  EXPECT_EQ(topology.misorientedEdges, 0u);
  std::swap(m.triangles[3].y, m.triangles[3].z);  // one face flipped
  EXPECT_EQ(edgeTopology(m).misorientedEdges, 3u);
  m.triangles.push_back(glm::uvec3(0, 1, 2));  // a third face on edges 0-1, 1-2, 0-2
  EXPECT_EQ(edgeTopology(m).nonManifoldEdges, 3u);
}

}  // namespace
}  // namespace flypath::geometry
