#include "path/path_curve.h"

#include <cmath>

namespace flypath::path {

namespace {
template <class... Ts>
struct Overloaded : Ts... {
  using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;
}  // namespace

const char* curveTypeName(CurveType type) {
  switch (type) {
    case CurveType::Bezier: return "bezier";
    case CurveType::BSpline: return "bspline";
    case CurveType::Nurbs: return "nurbs";
  }
  return "?";
}

spline::ParamRange PathCurve::domain() const {
  return std::visit(Overloaded{[](const spline::BezierCurve&) { return spline::ParamRange{0, 1}; },
                               [](const auto& c) { return c.domain(); }},
                    curve_);
}

int PathCurve::order() const {
  return std::visit(Overloaded{[](const spline::BezierCurve& c) { return c.degree() + 1; },
                               [](const auto& c) { return c.order; }},
                    curve_);
}

const std::vector<glm::dvec3>& PathCurve::controlPoints() const {
  return std::visit([](const auto& c) -> const std::vector<glm::dvec3>& { return c.points; },
                    curve_);
}

std::vector<double> PathCurve::weights() const {
  if (const auto* nurbs = std::get_if<spline::NurbsCurve>(&curve_)) return nurbs->weights;
  return std::vector<double>(controlPoints().size(), 1.0);
}

std::vector<double> PathCurve::knots() const {
  return std::visit(Overloaded{[](const spline::BezierCurve&) { return std::vector<double>{}; },
                               [](const auto& c) { return c.knots; }},
                    curve_);
}

std::vector<double> PathCurve::breakpoints() const {
  return std::visit(
      Overloaded{[](const spline::BezierCurve&) { return std::vector<double>{0.0, 1.0}; },
                 [](const auto& c) { return spline::domainBreakpoints(c.knots, c.order); }},
      curve_);
}

spline::CurveDerivatives PathCurve::evaluate(double t, int derivCount, int* spanHint) const {
  return std::visit(Overloaded{[&](const spline::BezierCurve& c) {
                                 return spline::evaluateDerivatives(
                                     c, std::clamp(t, 0.0, 1.0), derivCount);
                               },
                               [&](const auto& c) {
                                 return spline::evaluateDerivatives(c, t, derivCount, spanHint);
                               }},
                    curve_);
}

std::vector<glm::dvec3> PathCurve::derivativesUpTo(double t, int count) const {
  return std::visit(
      Overloaded{[&](const spline::BezierCurve& c) {
                   // Repeated hodographs: the j-th derivative is a Bezier curve of degree L-j.
                   std::vector<glm::dvec3> result(static_cast<size_t>(count + 1), glm::dvec3(0.0));
                   std::vector<glm::dvec3> points = c.points;
                   double factor = 1.0;
                   const double clamped = std::clamp(t, 0.0, 1.0);
                   for (int j = 0; j <= count && !points.empty(); ++j) {
                     result[j] = factor * spline::evaluate(spline::BezierCurve{points}, clamped);
                     const double degree = static_cast<double>(points.size()) - 1.0;
                     for (size_t k = 0; k + 1 < points.size(); ++k)
                       points[k] = points[k + 1] - points[k];
                     points.pop_back();
                     factor *= degree;
                   }
                   return result;
                 },
                 [&](const auto& c) { return spline::derivativesUpTo(c, t, count); }},
      curve_);
}

spline::ArcLengthTable PathCurve::arcLengthTable() const {
  return std::visit([](const auto& c) { return spline::arcLengthTable(c); }, curve_);
}

}  // namespace flypath::path
