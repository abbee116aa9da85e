#pragma once

// The range of numbers the spline kernels keep exact to working precision. Double precision
// holds about 16 significant digits and numbers up to 1.8e308; a curve's lengths, squared
// speeds and curvature (|p' x p''|, products of derivatives that grow as 1/span^k) overflow
// or lose every digit well before that. These limits keep every quantity flypath computes
// from a valid curve finite and meaningful, with a wide margin over any real scene (a path
// of 1e50 units, knot spans of 1e-30), so that problems are reported where they start (a
// control point, a knot) rather than as an inf or NaN far downstream.

#include <optional>
#include <span>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

namespace flypath::spline {

// |coordinate| of a control point.
inline constexpr double kMaxCoordinate = 1e50;
// |knot value|, and the smallest non-zero knot span.
inline constexpr double kMaxKnot = 1e50;
inline constexpr double kMinKnotSpan = 1e-30;
// A non-zero span (or the control points' extent) below this fraction of the magnitude of
// its numbers has lost all but the last few digits: 1e16 offsets with unit steps.
inline constexpr double kMinRelativeSpread = 1e-9;
// Weights within [kMinWeight, kMaxWeight], and at most kMaxWeightRatio apart.
inline constexpr double kMinWeight = 1e-30;
inline constexpr double kMaxWeight = 1e30;
inline constexpr double kMaxWeightRatio = 1e15;

// Why `points` (finite ones) are out of range, or nothing: a coordinate beyond
// ±kMaxCoordinate (lengths would overflow), or points that differ but are packed into less
// than kMinRelativeSpread of their distance from the origin (their differences have no
// digits left). `name(k)` names point k in the message ("control point 3").
std::optional<std::string> coordinateRangeProblem(std::span<const glm::dvec3> points,
                                                  const std::string& what = "control point");

// Why the finite, non-decreasing `knots` lose precision, or nothing: a knot beyond
// ±kMaxKnot, a non-zero span below kMinKnotSpan (derivatives grow as 1/span^k and overflow),
// or a non-zero span below kMinRelativeSpread of the magnitude of its ends (a 1e16 offset).
std::optional<std::string> knotRangeProblem(std::span<const double> knots);

// Why the finite, positive `weights` are out of range, or nothing.
std::optional<std::string> weightRangeProblem(std::span<const double> weights);

}  // namespace flypath::spline
