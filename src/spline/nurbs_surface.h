#pragma once

// Tensor-product B-spline and NURBS surface patches (the seed, "B-Spline Surface Patches"):
// P(u,v) = sum_i sum_k w_ik P_ik N_{i,m}(u) N_{k,n}(v) / sum_i sum_k w_ik N_{i,m}(u) N_{k,n}(v)
// over a control grid of (M+1) x (L+1) points, i along u, k along v.

#include <optional>
#include <span>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "spline/knots.h"

namespace flypath::spline {

struct NurbsSurface {
  int orderU = 4;  // m
  int orderV = 4;  // n
  KnotVector knotsU;
  KnotVector knotsV;
  int countU = 0;                  // M+1 control points along u
  int countV = 0;                  // L+1 control points along v
  std::vector<glm::dvec3> points;  // P_ik at points[i * countV + k]
  std::vector<double> weights;     // w_ik, same layout; empty means all 1 (non-rational)

  const glm::dvec3& point(int i, int k) const { return points[size_t(i) * countV + k]; }
  double weight(int i, int k) const {
    return weights.empty() ? 1.0 : weights[size_t(i) * countV + k];
  }
  ParamRange domainU() const { return bsplineDomain(knotsU, orderU); }
  ParamRange domainV() const { return bsplineDomain(knotsV, orderV); }
};

// A surface point with its first partial derivatives and the mixed second derivative.
struct SurfaceDerivatives {
  glm::dvec3 position{0.0};
  glm::dvec3 du{0.0};   // dP/du
  glm::dvec3 dv{0.0};   // dP/dv
  glm::dvec3 duv{0.0};  // d2P/dudv
};

// A surface point with its partials and unit normal.
struct SurfaceSample {
  glm::dvec3 position{0.0};
  glm::dvec3 du{0.0};
  glm::dvec3 dv{0.0};
  glm::dvec3 normal{0.0, 0.0, 1.0};  // unit
  bool normalFallback = false;       // true where du x dv vanished (see surfaceNormal)
};

// Why the surface is not valid, or nothing: grid size matches countU x countV, each knot
// vector passes knotVectorProblem, points finite, weights (if any) one per point, finite, > 0.
std::optional<std::string> surfaceProblem(const NurbsSurface& surface);

// Evaluation; (u, v) is clamped to the domain, and the span conventions of spline/basis.h
// apply in each direction. Rational partials use the quotient rule on homogeneous
// coordinates (The NURBS Book, A4.4).
glm::dvec3 evaluate(const NurbsSurface& surface, double u, double v);
SurfaceDerivatives evaluateDerivatives(const NurbsSurface& surface, double u, double v);

// Position, partials and the unit normal normalize(dP/du x dP/dv). Where that cross product
// vanishes (a degenerate edge: the pole of a NURBS sphere, the apex of a cone) the normal is
// the limit from inside the patch: with dP/dv = 0 on an edge u = u0, dP/dv(u0 + h, v) is
// h d2P/dudv + O(h^2), so the normal is along +-(dP/du x d2P/dudv), the sign pointing to the
// side of the edge the patch lies on (and likewise with u and v swapped). Where that fails
// too, the normal of a point a little inside the patch. normalFallback marks either case.
SurfaceSample evaluateWithNormal(const NurbsSurface& surface, double u, double v);

// Which of the two knot spans that meet at a knot an evaluation takes: `before`, the span that
// ends there (the seed's convention N_{k,1} = 1 for t_k < t <= t_{k+1}, what the functions above
// do), or `after`, the span that begins there (the limit from the right). Away from knots,
// and at the domain's ends, both are the one span that holds the parameter. They give
// different partials only where the patch is C0 across the knot (multiplicity order - 1,
// every interior knot of order 2): the two sides of a crease.
enum class KnotSide { before, after };

// evaluateWithNormal with the span in each direction chosen by `sideU` and `sideV`.
SurfaceSample evaluateWithNormal(const NurbsSurface& surface, double u, double v, KnotSide sideU,
                                 KnotSide sideV);

// True when the patch is only C0 across the interior knot value `t` of `knots` (order
// `order`): t occurs there at least order - 1 times. For order 2 every interior knot.
bool isCreaseKnot(std::span<const double> knots, int order, double t);

}  // namespace flypath::spline
