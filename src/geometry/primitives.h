#pragma once

// Analytic shapes tessellated directly (no NURBS in between): a sphere and a square plane.

#include <string>

#include <glm/vec3.hpp>

#include "core/source_loc.h"
#include "geometry/surface_tessellator.h"

namespace flypath::geometry {

// A latitude-longitude sphere: vertices exactly on the sphere, normals radial (outward),
// texture coordinates (longitude / 2 pi, latitude from the south pole / pi), triangles
// counter-clockwise seen from outside. With options.tolerance the grid is chosen so that the
// deviation bound r - sqrt(r^2 - rho^2) of every triangle (rho its circumradius; a triangle
// inscribed in a sphere lies within its circumscribed disc) is within the tolerance, and
// maxDeviation is the largest such bound; with options.resolution there are that many
// segments around and from pole to pole. The poles are fans of triangles with one pole
// vertex each (so each has its own texture coordinate). Throws flypath::Error at `where` for
// a non-finite centre or a radius that is not > 0, or too many triangles.
Tessellation sphereMesh(const glm::dvec3& center, double radius, const TessellationOptions& options,
                        const std::string& name = {}, const SourceLoc& where = {});

// The square of side `size` centred at `center`, facing `normal`, as two triangles
// (`resolution` x `resolution` quads if given). Texture coordinates run along the tangents
// t1, t2 of the orthonormal basis of Duff et al., "Building an Orthonormal Basis, Revisited"
// (JCGT 2017), t1 x t2 = normal. Throws flypath::Error for a zero or non-finite normal or a
// size that is not > 0.
Tessellation planeMesh(const glm::dvec3& center, const glm::dvec3& normal, double size,
                       int resolution = 1, const std::string& name = {},
                       const SourceLoc& where = {});

// An orthonormal basis (t1, t2) with t1 x t2 = n for the unit vector n (Duff et al. 2017).
void orthonormalBasis(const glm::dvec3& n, glm::dvec3& t1, glm::dvec3& t2);

}  // namespace flypath::geometry
