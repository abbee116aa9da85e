#include "geometry/triangle_mesh.h"

#include <cmath>
#include <limits>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "core/error.h"

namespace flypath::geometry {
namespace {

// A unit square in the xy-plane as two triangles, facing +z.
TriangleMesh square() {
  TriangleMesh m;
  m.name = "square";
  m.positions = {glm::dvec3(0, 0, 0), glm::dvec3(1, 0, 0), glm::dvec3(1, 1, 0),
                 glm::dvec3(0, 1, 0)};
  m.normals.assign(4, glm::dvec3(0, 0, 1));
  m.uvs = {glm::dvec2(0, 0), glm::dvec2(1, 0), glm::dvec2(1, 1), glm::dvec2(0, 1)};
  m.triangles = {glm::uvec3(0, 1, 2), glm::uvec3(0, 2, 3)};
  return m;
}

TEST(TriangleMesh, MeshProblemNamesWhatMustNotReachTheRenderer) {
  EXPECT_FALSE(meshProblem(square()));
  TriangleMesh m = square();
  m.positions[2].x = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(meshProblem(m),
            "vertex 2 has the non-finite position (nan, 1, 0); positions must be finite");
  m = square();
  m.triangles.push_back(glm::uvec3(0, 1, 7));
  EXPECT_EQ(meshProblem(m), "triangle 2 refers to vertex 7; the mesh has 4 vertices");
  m = square();
  m.positions.push_back(glm::dvec3(2, 0, 0));
  m.normals.push_back(glm::dvec3(0, 0, 1));
  m.uvs.push_back(glm::dvec2(0));
  m.triangles.push_back(glm::uvec3(0, 1, 4));  // collinear: no area
  EXPECT_EQ(meshProblem(m),
            "triangle 2 (vertices 0, 1, 4) has no area; triangles must not be degenerate");
  m = square();
  m.normals[1] = glm::dvec3(0, 0, 2);
  EXPECT_EQ(meshProblem(m),
            "vertex 1 has the normal (0, 0, 2); normals must be finite and of unit length");
  m = square();
  m.uvs.pop_back();
  EXPECT_EQ(meshProblem(m),
            "the mesh has 3 texture coordinates for 4 vertices; one per vertex or none");
  m = square();
  m.triangles[0] = glm::uvec3(1, 1, 2);
  EXPECT_EQ(meshProblem(m),
            "triangle 0 uses one vertex twice; a triangle needs three distinct vertices");
}

TEST(TriangleMesh, RemoveDegenerateTrianglesDropsNanAndZeroArea) {
  TriangleMesh m = square();
  const double inf = std::numeric_limits<double>::infinity();
  m.positions.push_back(glm::dvec3(inf, 0, 0));    // 4: infinite
  m.positions.push_back(glm::dvec3(0.5, 0.5, 0));  // 5: on the diagonal 0-2
  m.positions.push_back(glm::dvec3(0, 0, 1e-20));  // 6: a hair from vertex 0
  m.normals.resize(7, glm::dvec3(0, 0, 1));
  m.normals[3] = glm::dvec3(std::nan(""));  // repaired from the faces
  m.uvs.resize(7, glm::dvec2(std::nan("")));
  m.triangles.push_back(glm::uvec3(0, 1, 4));
  m.triangles.push_back(glm::uvec3(0, 5, 2));
  m.triangles.push_back(glm::uvec3(0, 6, 1));
  m.triangles.push_back(glm::uvec3(3, 3, 1));
  const MeshRepair repair = removeDegenerateTriangles(m);
  EXPECT_EQ(repair.removedTriangles, 4u);
  EXPECT_EQ(repair.removedVertices, 3u);
  EXPECT_EQ(repair.repairedNormals, 1u);
  EXPECT_EQ(repair.repairedUvs, 0u);  // the vertices with NaN texture coordinates went
  EXPECT_EQ(m.triangleCount(), 2u);
  EXPECT_EQ(m.vertexCount(), 4u);
  EXPECT_EQ(m.normals[3], glm::dvec3(0, 0, 1));
  EXPECT_FALSE(meshProblem(m)) << *meshProblem(m);
}

TEST(TriangleMesh, TransformMovesPointsAndNormalsByTheInverseTranspose) {
  TriangleMesh m;
  // A triangle in the plane x + y = 1 with its normal.
  m.positions = {glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(1, 0, 1)};
  const glm::dvec3 n = glm::normalize(glm::dvec3(1, 1, 0));
  m.normals.assign(3, n);
  m.triangles = {glm::uvec3(0, 1, 2)};
  glm::dmat4 worldFromObject = glm::translate(glm::dmat4(1.0), glm::dvec3(5, -1, 2));
  worldFromObject = glm::scale(worldFromObject, glm::dvec3(3.0, 0.5, 2.0));
  TriangleMesh t = m;
  transformMesh(t, worldFromObject);
  EXPECT_EQ(t.positions[0], glm::dvec3(8, -1, 2));
  // The normal stays perpendicular to the transformed triangle and on the same side.
  const glm::dvec3 face =
      glm::cross(t.positions[1] - t.positions[0], t.positions[2] - t.positions[0]);
  EXPECT_NEAR(glm::dot(t.normals[0], glm::normalize(face)), 1.0, 1e-12);
  EXPECT_NEAR(glm::length(t.normals[0]), 1.0, 1e-12);
  // A mirror reverses the winding so that it still agrees with the normals.
  TriangleMesh mirrored = m;
  transformMesh(mirrored, glm::scale(glm::dmat4(1.0), glm::dvec3(-1, 1, 1)));
  const glm::dvec3 mirroredFace = glm::cross(
      mirrored.positions[mirrored.triangles[0].y] - mirrored.positions[mirrored.triangles[0].x],
      mirrored.positions[mirrored.triangles[0].z] - mirrored.positions[mirrored.triangles[0].x]);
  EXPECT_GT(glm::dot(mirroredFace, mirrored.normals[0]), 0.0);
  EXPECT_THROW(transformMesh(m, glm::scale(glm::dmat4(1.0), glm::dvec3(1, 0, 1))), Error);
}

TEST(TriangleMesh, MaxStretchIsTheLargestSingularValue) {
  const glm::dmat4 rotation =
      glm::rotate(glm::dmat4(1.0), 0.7, glm::normalize(glm::dvec3(1, 2, 3)));
  const glm::dmat4 m =
      rotation * glm::scale(glm::dmat4(1.0), glm::dvec3(2, -5, 3)) * glm::transpose(rotation);
  EXPECT_NEAR(maxStretch(m), 5.0, 1e-12);
  EXPECT_NEAR(maxStretch(glm::translate(glm::dmat4(1.0), glm::dvec3(7, 8, 9))), 1.0, 1e-12);
  // A shear [[1, 1], [0, 1]] stretches by the golden ratio.
  glm::dmat4 shear(1.0);
  shear[1][0] = 1.0;
  EXPECT_NEAR(maxStretch(shear), (1.0 + std::sqrt(5.0)) / 2.0, 1e-12);
}

TEST(TriangleMesh, AppendCompletesMissingAttributes) {
  TriangleMesh all = square();
  TriangleMesh bare = square();
  bare.normals.clear();
  bare.uvs.clear();
  appendMesh(all, bare);
  EXPECT_EQ(all.vertexCount(), 8u);
  EXPECT_EQ(all.triangles[3], glm::uvec3(4, 6, 7));
  EXPECT_EQ(all.normals[5], glm::dvec3(0, 0, 1));  // computed from the faces
  EXPECT_EQ(all.uvs[5], glm::dvec2(0, 0));
  EXPECT_FALSE(meshProblem(all));
}

}  // namespace
}  // namespace flypath::geometry
