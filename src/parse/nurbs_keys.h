#pragma once

// The NURBS parts of scene objects: control grids with order, knots and weights, profile
// curves, and tessellation options. Definitions as in ../shared/seed/curves-and-surfaces.md;
// every check is located in the scene file.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "geometry/surface_tessellator.h"
#include "parse/yaml_document.h"
#include "spline/bspline_curve.h"
#include "spline/knots.h"
#include "spline/nurbs_surface.h"

namespace flypath::parse {

// The keys of one patch of a nurbs_model (and of a nurbs_patch object).
inline constexpr std::string_view kPatchKeys[] = {"order", "knots_u", "knots_v", "points",
                                                  "weights"};

// The tessellation options of a patch object; absent, the tolerance is `defaultTolerance`.
std::optional<geometry::TessellationOptions> parseTessellation(YamlDocument& doc,
                                                               const YAML::Node& node,
                                                               const std::string& what,
                                                               double defaultTolerance);

// A knot vector key: standard (default), uniform or an explicit list, checked against the
// point count and order (knotVectorProblem).
std::optional<spline::KnotVector> parseKnots(YamlDocument& doc, const YAML::Node& node,
                                             const std::string& what, int pointCount, int order);

// One NURBS patch from a mapping with order, knots_u, knots_v, points, weights.
std::optional<spline::NurbsSurface> parsePatch(YamlDocument& doc, const MapReader& reader,
                                               const std::string& what);

// The diagonal of the control points' bounding box (the default tolerance's scale).
double gridExtent(const std::vector<spline::NurbsSurface>& patches);

// The profile curve of a surface of revolution: points [r, z] in the xz-plane (r >= 0, the
// distance from the z axis).
std::optional<spline::NurbsCurve> parseProfile(YamlDocument& doc, const YAML::Node& node,
                                               const std::string& what);

}  // namespace flypath::parse
