#include "spline/numeric_range.h"

#include <algorithm>
#include <cmath>

#include "spline/number_text.h"

namespace flypath::spline {

namespace {

std::string pointText(const glm::dvec3& p) {
  return "[" + numberText(p.x) + ", " + numberText(p.y) + ", " + numberText(p.z) + "]";
}

}  // namespace

std::optional<std::string> coordinateRangeProblem(std::span<const glm::dvec3> points,
                                                  const std::string& what) {
  double magnitude = 0.0;
  for (size_t k = 0; k < points.size(); ++k) {
    const glm::dvec3& p = points[k];
    const double largest = std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)});
    if (largest > kMaxCoordinate)
      return what + " " + std::to_string(k) + " is " + pointText(p) + ": coordinates beyond ±" +
             numberText(kMaxCoordinate) +
             " overflow double precision in lengths and derivatives; scale the "
             "scene down";
    magnitude = std::max(magnitude, largest);
  }
  if (points.empty()) return std::nullopt;
  glm::dvec3 low = points[0], high = points[0];
  for (const glm::dvec3& p : points) {
    low = glm::dvec3(std::min(low.x, p.x), std::min(low.y, p.y), std::min(low.z, p.z));
    high = glm::dvec3(std::max(high.x, p.x), std::max(high.y, p.y), std::max(high.z, p.z));
  }
  const double extent = std::max({high.x - low.x, high.y - low.y, high.z - low.z});
  if (extent > 0.0 && extent < kMinRelativeSpread * magnitude)
    return "the " + what + "s lie " + numberText(magnitude) + " from the origin but only " +
           numberText(extent) +
           " apart: double precision (about 16 digits) cannot resolve the curve so far out; "
           "move it near the origin (translate the scene and path together)";
  return std::nullopt;
}

std::optional<std::string> knotRangeProblem(std::span<const double> knots) {
  for (size_t k = 0; k < knots.size(); ++k)
    if (std::abs(knots[k]) > kMaxKnot)
      return "knot " + std::to_string(k) + " is " + numberText(knots[k]) + ": knots beyond ±" +
             numberText(kMaxKnot) +
             " overflow double precision in the spans; rescale the knots (the curve's shape "
             "does not depend on their scale)";
  for (size_t k = 1; k < knots.size(); ++k) {
    const double span = knots[k] - knots[k - 1];
    if (span <= 0.0) continue;
    const std::string which = "knot span " + std::to_string(k - 1) + " (knots " +
                              std::to_string(k - 1) + " to " + std::to_string(k) + ", " +
                              numberText(knots[k - 1]) + " to " + numberText(knots[k]) + ")";
    if (span < kMinKnotSpan)
      return which + " is " + numberText(span) + " long: derivatives grow as 1/span^k and " +
             "overflow below " + numberText(kMinKnotSpan) +
             "; rescale the knots (the curve's shape does not depend on their scale) or make "
             "the knots equal";
    const double magnitude = std::max(std::abs(knots[k]), std::abs(knots[k - 1]));
    if (span < kMinRelativeSpread * magnitude)
      return which + " is " + numberText(span) + " long at " + numberText(magnitude) +
             " from 0: double precision (about 16 digits) cannot resolve parameters within it; "
             "shift the knots toward 0 (subtract the first knot)";
  }
  return std::nullopt;
}

std::optional<std::string> weightRangeProblem(std::span<const double> weights) {
  if (weights.empty()) return std::nullopt;
  for (size_t k = 0; k < weights.size(); ++k)
    if (weights[k] > kMaxWeight || weights[k] < kMinWeight)
      return "weight " + std::to_string(k) + " is " + numberText(weights[k]) +
             ": weights must lie within " + numberText(kMinWeight) + " ... " +
             numberText(kMaxWeight) +
             " (the weighted points would overflow or vanish); only their ratios matter, so "
             "scale them all";
  const auto [low, high] = std::minmax_element(weights.begin(), weights.end());
  if (*high > kMaxWeightRatio * *low)
    return "the weights range from " + numberText(*low) + " to " + numberText(*high) +
           ": more than " + numberText(kMaxWeightRatio) +
           " apart, the smaller ones lose all their digits in the weighted sums";
  return std::nullopt;
}

}  // namespace flypath::spline
