#pragma once

// Decimation of a scene's meshes to a triangle budget, for previews that must stay light (the
// browser view of `flypath plot ... -o view.html`): meshoptimizer's quadric edge collapse,
// with a vertex-clustering fallback where the surface's topology stops it short.

#include <cstddef>
#include <span>
#include <vector>

#include "geometry/triangle_mesh.h"

namespace flypath::geometry {

struct SimplifiedMeshes {
  std::vector<TriangleMesh> meshes;  // one per input mesh, in order (possibly empty)
  std::size_t inputTriangles = 0;
  std::size_t outputTriangles = 0;  // at most the budget
  // meshoptimizer's own estimate of the largest geometric error, in the meshes' units (0 when
  // nothing was removed). hausdorffDistance (mesh_distance.h) measures it.
  double errorEstimate = 0.0;
  // Meshes (by index) whose topology stopped edge collapse above their share of the budget and
  // that were reduced by vertex clustering instead (coarser; may change the topology).
  std::vector<std::size_t> clusteredMeshes;
};

// Reduces `meshes` to at most `maxTriangles` triangles in all, unchanged if they have no more.
// The meshes are simplified together by meshoptimizer's meshopt_simplify (Garland and
// Heckbert's quadric error metric, "Surface Simplification Using Quadric Error Metrics",
// SIGGRAPH 1997, collapsing edges in order of error and keeping the topology), so the budget
// goes where the surfaces need it (a flat ground gives up its triangles first, a curved object
// keeps more), with the error measured on one scale for all. Where topology stops it above the
// budget, the meshes' triangles are shared out in proportion to what is left and those over
// their share are clustered (meshopt_simplifySloppy). Vertices at one position with one normal
// are welded first (texture seams, the pole vertices of a sphere), creases stay sharp. Kept
// vertices keep their exact positions and normals (texture coordinates: those of the first of
// the vertices welded into one); degenerate triangles are dropped. `maxTriangles` 0 gives empty
// meshes.
SimplifiedMeshes simplifyMeshes(std::span<const TriangleMesh* const> meshes,
                                std::size_t maxTriangles);

}  // namespace flypath::geometry
