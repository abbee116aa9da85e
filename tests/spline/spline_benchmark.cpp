// Throughput of the spline kernels a flythrough spends its time in: a cubic camera path of
// 1,000 control points sampled for position and velocity, at random parameters (the span
// search dominates) and at sorted ones as a path samples them (the span hint skips it), its
// rational form, and a bicubic 16 x 16 patch sampled for position and unit normal. A naive
// recursive Cox-de Boor evaluation of the same curve is the baseline.
//
// Figures are items_per_second (evaluations per second, one thread). The machine is shared:
// run with --benchmark_repetitions=5 --benchmark_report_aggregates_only=true and read medians.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <random>
#include <span>
#include <vector>

#include <benchmark/benchmark.h>
#include <glm/vec3.hpp>

#include "naive_cox_de_boor.h"
#include "spline/bspline_curve.h"
#include "spline/knots.h"
#include "spline/nurbs_surface.h"

namespace flypath::spline {
namespace {

constexpr int kCurvePointCount = 1000;
constexpr int kCurveOrder = 4;
constexpr int kSurfaceCount = 16;
// Parameters per benchmark iteration: enough that the loop overhead of Google Benchmark is
// negligible, few enough (32 KiB) that the array stays in cache next to the curve.
constexpr size_t kParamCount = 4096;

// Fixed seeds: every run measures the same curve at the same parameters.
constexpr std::mt19937_64::result_type kCurveSeed = 20240601;
constexpr std::mt19937_64::result_type kParamSeed = 7;

BSplineCurve makeCurve() {
  std::mt19937_64 random(kCurveSeed);
  std::uniform_real_distribution<double> coordinate(-100.0, 100.0);
  BSplineCurve curve;
  curve.order = kCurveOrder;
  curve.knots = standardKnots(kCurvePointCount, kCurveOrder);
  for (int k = 0; k < kCurvePointCount; ++k)
    curve.points.emplace_back(coordinate(random), coordinate(random), coordinate(random));
  return curve;
}

// The same control points over clamped knots with uneven spacing, as a chord-length
// parametrization gives: the span search cannot guess the span from the knots' spacing.
BSplineCurve makeUnevenCurve() {
  BSplineCurve curve = makeCurve();
  std::mt19937_64 random(kCurveSeed + 3);
  std::uniform_real_distribution<double> step(0.25, 1.75);
  const int m = curve.order;
  const int L = kCurvePointCount - 1;
  for (int k = m; k <= L; ++k) curve.knots[k] = curve.knots[k - 1] + step(random);
  const double end = curve.knots[L] + step(random);
  for (int k = L + 1; k <= L + m; ++k) curve.knots[k] = end;
  return curve;
}

NurbsCurve makeNurbsCurve() {
  NurbsCurve curve = toNurbs(makeCurve());
  std::mt19937_64 random(kCurveSeed + 1);
  std::uniform_real_distribution<double> weight(0.5, 2.0);
  for (double& w : curve.weights) w = weight(random);
  return curve;
}

// A height field over the unit square's grid, so du x dv never vanishes and the normal takes
// the common path, not the fallback for degenerate edges.
NurbsSurface makeSurface() {
  std::mt19937_64 random(kCurveSeed + 2);
  std::uniform_real_distribution<double> height(-1.0, 1.0);
  NurbsSurface surface;
  surface.orderU = surface.orderV = 4;
  surface.countU = surface.countV = kSurfaceCount;
  surface.knotsU = standardKnots(kSurfaceCount, 4);
  surface.knotsV = standardKnots(kSurfaceCount, 4);
  for (int i = 0; i < kSurfaceCount; ++i)
    for (int k = 0; k < kSurfaceCount; ++k)
      surface.points.emplace_back(double(i), double(k), height(random));
  return surface;
}

std::vector<double> randomParams(ParamRange domain, size_t count, std::uint64_t seed) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> param(domain.begin, domain.end);
  std::vector<double> params(count);
  for (double& t : params) t = param(random);
  return params;
}

// Uniformly spaced over the whole domain, both ends included: about four samples per span of
// the 1,000-point curve, as a path sampled frame by frame.
std::vector<double> sortedParams(ParamRange domain, size_t count) {
  std::vector<double> params(count);
  for (size_t i = 0; i < count; ++i)
    params[i] = domain.begin + domain.length() * double(i) / double(count - 1);
  return params;
}

template <class Curve>
void curveDerivativesRandom(benchmark::State& state, const Curve& curve) {
  const std::vector<double> params = randomParams(curve.domain(), kParamCount, kParamSeed);
  for (auto _ : state) {
    for (double t : params) {
      CurveDerivatives d = evaluateDerivatives(curve, t, 1);
      benchmark::DoNotOptimize(d);
    }
  }
  state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(params.size()));
}

template <class Curve>
void curveDerivativesSorted(benchmark::State& state, const Curve& curve) {
  const std::vector<double> params = sortedParams(curve.domain(), kParamCount);
  for (auto _ : state) {
    int spanHint = -1;
    for (double t : params) {
      CurveDerivatives d = evaluateDerivatives(curve, t, 1, &spanHint);
      benchmark::DoNotOptimize(d);
    }
  }
  state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(params.size()));
}

void BM_BSplineCurveDerivRandom(benchmark::State& state) {
  curveDerivativesRandom(state, makeCurve());
}
BENCHMARK(BM_BSplineCurveDerivRandom);

void BM_BSplineCurveDerivSorted(benchmark::State& state) {
  curveDerivativesSorted(state, makeCurve());
}
BENCHMARK(BM_BSplineCurveDerivSorted);

void BM_BSplineCurveDerivRandomUnevenKnots(benchmark::State& state) {
  curveDerivativesRandom(state, makeUnevenCurve());
}
BENCHMARK(BM_BSplineCurveDerivRandomUnevenKnots);

void BM_NurbsCurveDerivRandom(benchmark::State& state) {
  curveDerivativesRandom(state, makeNurbsCurve());
}
BENCHMARK(BM_NurbsCurveDerivRandom);

void BM_NurbsCurveDerivSorted(benchmark::State& state) {
  curveDerivativesSorted(state, makeNurbsCurve());
}
BENCHMARK(BM_NurbsCurveDerivSorted);

// Position alone, for the ratio against the naive position below.
void BM_BSplineCurvePositionRandom(benchmark::State& state) {
  const BSplineCurve curve = makeCurve();
  const std::vector<double> params = randomParams(curve.domain(), kParamCount, kParamSeed);
  for (auto _ : state) {
    for (double t : params) {
      glm::dvec3 p = evaluate(curve, t);
      benchmark::DoNotOptimize(p);
    }
  }
  state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(params.size()));
}
BENCHMARK(BM_BSplineCurvePositionRandom);

void BM_SurfaceNormalRandom(benchmark::State& state) {
  const NurbsSurface surface = makeSurface();
  const std::vector<double> us = randomParams(surface.domainU(), kParamCount, kParamSeed);
  const std::vector<double> vs = randomParams(surface.domainV(), kParamCount, kParamSeed + 1);
  for (auto _ : state) {
    for (size_t i = 0; i < kParamCount; ++i) {
      SurfaceSample s = evaluateWithNormal(surface, us[i], vs[i]);
      benchmark::DoNotOptimize(s);
    }
  }
  state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(kParamCount));
}
BENCHMARK(BM_SurfaceNormalRandom);

// The baseline: the seed's recursion evaluated as written, for the same curve and random
// parameters. The derivative is the seed-style formula
// N'_{k,m} = (m-1) (N_{k,m-1} / (t_{k+m-1} - t_k) - N_{k+1,m-1} / (t_{k+m} - t_{k+1})).
struct NaiveDerivatives {
  glm::dvec3 position{0.0};
  glm::dvec3 first{0.0};
};

NaiveDerivatives naiveTerm(std::span<const double> knots, int k, int m, double t,
                           const glm::dvec3& point, bool withDerivative) {
  using testing::naiveBasis;
  NaiveDerivatives term;
  term.position = naiveBasis(knots, k, m, t) * point;
  if (withDerivative) {
    double derivative = 0.0;
    const double leftWidth = knots[k + m - 1] - knots[k];
    const double rightWidth = knots[k + m] - knots[k + 1];
    if (leftWidth != 0.0) derivative += naiveBasis(knots, k, m - 1, t) / leftWidth;
    if (rightWidth != 0.0) derivative -= naiveBasis(knots, k + 1, m - 1, t) / rightWidth;
    term.first = (m - 1) * derivative * point;
  }
  return term;
}

// Only the m terms whose support holds t: the fair baseline, what a first implementation that
// knows about local support but not about the triangular scheme does. It finds the span with
// std::lower_bound (the first knot >= t, one right of the span), sharing no code with the
// kernels it is compared to.
NaiveDerivatives naiveLocal(const BSplineCurve& curve, double t, bool withDerivative) {
  const int m = curve.order;
  const int L = int(curve.points.size()) - 1;
  const auto knots = curve.knots.begin();
  const int firstKnotAtOrAbove = int(std::lower_bound(knots + (m - 1), knots + (L + 2), t) - knots);
  const int span = std::clamp(firstKnotAtOrAbove - 1, m - 1, L);
  NaiveDerivatives sum;
  for (int k = span - m + 1; k <= span; ++k) {
    const NaiveDerivatives term = naiveTerm(curve.knots, k, m, t, curve.points[k], withDerivative);
    sum.position += term.position;
    sum.first += term.first;
  }
  return sum;
}

// All L+1 terms, P(t) = sum_k P_k N_{k,m}(t), exactly as the seed defines it.
NaiveDerivatives naiveSeedSum(const BSplineCurve& curve, double t, bool withDerivative) {
  NaiveDerivatives sum;
  for (int k = 0; k < int(curve.points.size()); ++k) {
    const NaiveDerivatives term =
        naiveTerm(curve.knots, k, curve.order, t, curve.points[k], withDerivative);
    sum.position += term.position;
    sum.first += term.first;
  }
  return sum;
}

template <NaiveDerivatives (*kEvaluate)(const BSplineCurve&, double, bool)>
void naiveCurve(benchmark::State& state, bool withDerivative, size_t paramCount) {
  const BSplineCurve curve = makeCurve();
  const std::vector<double> params = randomParams(curve.domain(), paramCount, kParamSeed);
  for (auto _ : state) {
    for (double t : params) {
      NaiveDerivatives d = kEvaluate(curve, t, withDerivative);
      benchmark::DoNotOptimize(d);
    }
  }
  state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(params.size()));
}

void BM_NaiveLocalCurvePositionRandom(benchmark::State& state) {
  naiveCurve<naiveLocal>(state, false, kParamCount);
}
BENCHMARK(BM_NaiveLocalCurvePositionRandom);

void BM_NaiveLocalCurveDerivRandom(benchmark::State& state) {
  naiveCurve<naiveLocal>(state, true, kParamCount);
}
BENCHMARK(BM_NaiveLocalCurveDerivRandom);

// Each evaluation costs tens of microseconds: fewer parameters per iteration.
void BM_NaiveSeedSumCurveDerivRandom(benchmark::State& state) {
  naiveCurve<naiveSeedSum>(state, true, 64);
}
BENCHMARK(BM_NaiveSeedSumCurveDerivRandom);

}  // namespace
}  // namespace flypath::spline

BENCHMARK_MAIN();
