#pragma once

// The curve a camera path follows: a Bezier curve, a B-spline or a NURBS curve, behind one
// small interface so that timing and camera orientation need not know which.

#include <variant>
#include <vector>

#include <glm/vec3.hpp>

#include "spline/arc_length.h"
#include "spline/bezier.h"
#include "spline/bspline_curve.h"

namespace flypath::path {

enum class CurveType { Bezier, BSpline, Nurbs };

class PathCurve {
 public:
  explicit PathCurve(spline::BezierCurve curve) : curve_(std::move(curve)) {}
  explicit PathCurve(spline::BSplineCurve curve) : curve_(std::move(curve)) {}
  explicit PathCurve(spline::NurbsCurve curve) : curve_(std::move(curve)) {}

  CurveType type() const { return static_cast<CurveType>(curve_.index()); }
  // [0, 1] for Bezier, [t_{m-1}, t_{L+1}] for B-splines.
  spline::ParamRange domain() const;
  // The order m (degree + 1); L+1 for a Bezier curve.
  int order() const;
  const std::vector<glm::dvec3>& controlPoints() const;
  // One weight per control point; all 1 unless the curve is NURBS.
  std::vector<double> weights() const;
  // The knot vector; empty for a Bezier curve.
  std::vector<double> knots() const;
  // The distinct knot values in the domain (both ends); {0, 1} for a Bezier curve.
  std::vector<double> breakpoints() const;

  // Position and derivatives at t (clamped to the domain). `spanHint` as in
  // spline::evaluateDerivatives (ignored for Bezier).
  spline::CurveDerivatives evaluate(double t, int derivCount = 2, int* spanHint = nullptr) const;
  // d^j P/dt^j for j = 0 ... count.
  std::vector<glm::dvec3> derivativesUpTo(double t, int count) const;

  spline::ArcLengthTable arcLengthTable() const;

  const std::variant<spline::BezierCurve, spline::BSplineCurve, spline::NurbsCurve>& curve()
      const {
    return curve_;
  }

 private:
  std::variant<spline::BezierCurve, spline::BSplineCurve, spline::NurbsCurve> curve_;
};

const char* curveTypeName(CurveType type);

}  // namespace flypath::path
