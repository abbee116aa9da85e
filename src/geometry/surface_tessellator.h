#pragma once

// Tessellation of NURBS surface patches into triangles: adaptive to a tolerance, or a fixed
// grid; crack-free where patches share a boundary curve.
//
// Deviation. The deviation of a triangle is measured at its three edge midpoints and its
// centroid: at each, the distance from the point of the triangle to the surface, found by
// Gauss-Newton steps from the surface point at the same barycentric blend of the corners'
// (u, v) towards the closest one (distanceToSurface). It is the distance to a point of the
// surface, so never below the true distance: "deviation <= tolerance" is conservative. It is
// geometric: the parameterization's uneven speed (a rational patch's, a non-uniform one's)
// slides the blended point along the surface but does not count.
//
// Design. Each patch is cut along its knot lines into cells, one polynomial (or rational)
// piece each. Every cell side is subdivided from the curve it lies on alone: a side on the
// patch boundary from the boundary curve, put into a canonical form first (orientation and
// parameter range normalized), so that two patches whose boundaries are the same NURBS curve
// (same control points and weights, proportional knots, either direction) produce the same
// vertices there; a side inside the patch from its iso-parameter curve, once, for both
// cells. A side is split within its knot span where its curvature (the sampled second derivative
// across the curve) needs it, equidistributed, for 0.1 of the tolerance (the strips next to
// it inherit about its chord error), then its chords are checked against the curve at their
// midpoints and quarter points and split further if needed. Each cell's interior is a set of
// inner rows (of constant v, or of constant u, whichever needs fewer triangles) placed where
// the surface's normal curvature across them needs them, each row split along its length
// where the surface needs it, so a row near a pole or on a flatter stretch gets fewer
// vertices; rows are joined quad by quad where they have as many vertices, by a strip
// otherwise, and to the cell's sides by strips that use every side vertex, so no triangle
// edge ends in the middle of another (no T-junctions). Where both pairs of opposite sides
// have as many vertices and the surface needs no more, the cell is a plain grid through
// them. Every triangle is then measured; a cell whose triangles exceed the tolerance is
// rebuilt finer (at most 8 times, and not once refining stops helping: then the measured
// excess shows in maxDeviation rather than being hidden). A fixed resolution gives uniform
// grids. At a collapsed side (a
// pole) the strip is a fan whose triangles each get their own copy of the pole vertex, at
// the (u, v) under the middle of the opposite edge, so texture coordinates and the measured
// deviation stay sound there.
//
// Creases. A knot line inside a patch across which the patch is only C0 (a knot of
// multiplicity order - 1; every interior knot of order 2) gets split vertices: each side's
// triangles use vertices of their own, at the same positions, with the normals of their own
// side's span (spline::KnotSide), so shading is right on both sides of the crease.
//
// Limits. Shared boundaries must be the same NURBS curve (weights equal, not merely
// proportional). The patches are finally welded
// (defaultWeldEpsilon) so shared boundaries have bitwise identical positions, and degenerate
// triangles (the collapsed ones at poles) are removed.

#include <cstddef>
#include <optional>
#include <span>
#include <string>

#include "geometry/triangle_mesh.h"
#include "spline/nurbs_surface.h"

namespace flypath::geometry {

struct TessellationOptions {
  // > 0: adaptive; the largest deviation allowed, in the surface's units.
  double tolerance = 0.0;
  // > 0: a fixed grid of this many segments along u and along v over each patch's domain,
  // shared out among the knot spans by their parameter length (at least one each).
  int resolution = 0;
  // More triangles than this (over all patches) is an error rather than a long wait or an
  // exhausted memory.
  std::size_t maxTriangles = 20'000'000;
};

// Why `options` cannot be used, or nothing: exactly one of tolerance and resolution must be
// given (> 0), the tolerance finite, maxTriangles at least 1.
std::optional<std::string> optionsProblem(const TessellationOptions& options);

struct Tessellation {
  TriangleMesh mesh;          // texture coordinates (u, v) normalized to [0, 1] per patch
  double maxDeviation = 0.0;  // the largest measured deviation of any triangle (see above)
  // How many threads tessellated the patches (at most the calling arena's: a command's
  // --threads through geometry/worker_threads.h); nothing else depends on it.
  int threads = 0;
};

// Tessellates one patch, or a model of several patches welded into one mesh. Throws
// flypath::Error if the options are unusable (optionsProblem), a surface is not valid
// (spline::surfaceProblem) or of order 1 (discontinuous), the tolerance is below what double
// precision resolves on the patch (1e-12 of its size), or the result would have more than
// options.maxTriangles triangles. The mesh passes meshProblem. `name` names the mesh and the
// errors. The patches are tessellated in parallel on the calling TBB arena's threads
// (tbb::global_control limits them); the mesh, the deviation and the errors are those of one
// patch after the other, bit for bit, whatever the threads.
Tessellation tessellate(const spline::NurbsSurface& surface, const TessellationOptions& options,
                        const std::string& name = {});
Tessellation tessellate(std::span<const spline::NurbsSurface> patches,
                        const TessellationOptions& options, const std::string& name = {});

// The distance from `point` to `surface` near the parameters `param`: up to 8 Gauss-Newton
// steps towards the closest surface point, each kept only if it comes closer, within the
// domain and within `reach` of `param` in each parameter (the triangle's neighbourhood, not
// another part of the surface that folds back close by); the distance to the last point
// kept (an upper bound, exact once converged). triangleDeviation's reach is twice the
// triangle's extent in each parameter. With `enough` > 0 the search stops at the first point
// within `enough` of `point`: the result is then a distance <= enough (an upper bound), and
// otherwise the same as with enough = 0, bit for bit; what only asks "within enough?" or
// "beyond the largest so far?" gets the exact answer at a fraction of the steps.
double distanceToSurface(const spline::NurbsSurface& surface, const glm::dvec3& point,
                         glm::dvec2 param, glm::dvec2 reach, double enough = 0.0);

// The deviation of one triangle against `surface` as defined above; `params` are the domain
// parameters (u, v) of its corners. With `enough` > 0 (see distanceToSurface) a result
// <= enough is an upper bound, one above it the exact deviation.
double triangleDeviation(const spline::NurbsSurface& surface, const glm::dvec3 (&positions)[3],
                         const glm::dvec2 (&params)[3], double enough = 0.0);

}  // namespace flypath::geometry
