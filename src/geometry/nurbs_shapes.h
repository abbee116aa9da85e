#pragma once

// Standard shapes as exact NURBS surfaces, for scenes to tessellate: sphere, torus, surfaces
// of revolution (a vase) and a bicubic terrain from a height grid. Parameterization: u runs
// around the axis (counter-clockwise about it) or along x, v along the profile or along y,
// and the normal normalize(dP/du x dP/dv) points outward (away from the axis where the
// profile runs in the axis direction; up for terrain). Invalid arguments throw
// flypath::Error at `where`.

#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "core/source_loc.h"
#include "spline/bspline_curve.h"
#include "spline/nurbs_surface.h"

namespace flypath::geometry {

// The surface swept by `profile` in a full turn about the axis through `axisOrigin` along
// `axisDirection`: 9 x (profile points) control points, order 3 around (knots
// 0,0,0,1,1,2,2,3,3,4,4,4, the four rational quadratic quarter circles of The NURBS Book,
// A8.1), the profile's order and knots along. The profile must lie in one plane with the
// axis, on one side of it; points on the axis become poles.
spline::NurbsSurface revolve(const spline::NurbsCurve& profile, const glm::dvec3& axisOrigin,
                             const glm::dvec3& axisDirection, const SourceLoc& where = {});

// The sphere as the revolution of a rational quadratic semicircle about +z: a 9 x 5 control
// grid, knots (0,0,0,1,1,2,2,3,3,4,4,4) around and (0,0,0,1,1,2,2,2) from the south pole
// (v = 0) to the north pole (v = 2). Exact: every point lies on the sphere.
spline::NurbsSurface nurbsSphere(const glm::dvec3& center, double radius,
                                 const SourceLoc& where = {});

// The torus about +z through `center`: the revolution of the circle of radius minorRadius at
// distance majorRadius from the axis; 9 x 9 control points. Needs majorRadius > minorRadius
// > 0.
spline::NurbsSurface nurbsTorus(const glm::dvec3& center, double majorRadius, double minorRadius,
                                const SourceLoc& where = {});

// The rational quadratic full circle of The NURBS Book (9 points, weights 1 and sqrt(2)/2)
// about `center` in the plane spanned by the orthonormal `xAxis`, `yAxis`, starting on xAxis.
spline::NurbsCurve nurbsCircle(const glm::dvec3& center, double radius, const glm::dvec3& xAxis,
                               const glm::dvec3& yAxis);

// A vase profile in the xz-plane for revolve() about +z: a clamped cubic B-spline from the
// centre of the base (on the axis) out along the base and up a bulging body to the lip.
spline::NurbsCurve vaseProfile(double height, double radius, const SourceLoc& where = {});

// A bicubic terrain over the rectangle [origin.x, origin.x + size.x] x [origin.y, origin.y +
// size.y]: heights[ix * countY + iy] (countX, countY >= 2) above origin.z are the control
// points' heights, so the surface approximates (does not interpolate) the grid. The control
// points sit at the Greville abscissae, so x and y are exactly linear in u and v. Order
// min(4, count) in each direction, clamped uniform knots.
spline::NurbsSurface bicubicTerrain(const std::vector<double>& heights, int countX, int countY,
                                    const glm::dvec3& origin, const glm::dvec2& size,
                                    const SourceLoc& where = {});

}  // namespace flypath::geometry
