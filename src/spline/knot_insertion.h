#pragma once

// Knot insertion (Boehm's algorithm): the same curve over a refined knot vector. Used to cut a
// periodic curve open at any parameter, so that a closed path is an ordinary clamped B-spline
// that starts where the camera starts.

#include "spline/bspline_curve.h"

namespace flypath::spline {

// `curve` with the knot u inserted `times` times (The NURBS Book, A5.1), for u strictly inside
// [t_0, t_{L+m}]. The result is the same curve (to rounding), with `times` more control
// points. u's multiplicity after insertion must not exceed the degree m-1: times is reduced to
// fit.
BSplineCurve insertKnot(const BSplineCurve& curve, double u, int times);

// The piece of `curve` over [a, b] (a < b inside its domain) as a clamped B-spline: knots a and
// b of multiplicity m at the ends, the curve's own knots strictly between them, and the
// control points of that piece after inserting a and b to multiplicity m-1. Its domain is
// [a, b] and it equals `curve` there.
BSplineCurve extractSegment(const BSplineCurve& curve, double a, double b);

}  // namespace flypath::spline
