// Tessellation throughput: triangles per second for a set of bicubic patches (an 8 x 8
// quilt of Bezier patches sharing their boundaries, heights up to 0.2 over the unit square)
// at tolerances 1e-2, 1e-3 and 1e-4, welding and checks included. Also the NURBS sphere and
// torus for comparison. Prints figures; judges nothing. The patches of a set are tessellated in
// parallel (TBB, every core unless limited), so the times and rates are wall-clock times
// (UseRealTime); on a shared machine compare runs made side by side.

#include <benchmark/benchmark.h>

#include "geometry/nurbs_shapes.h"
#include "geometry/surface_tessellator.h"
#include "geometry_test_support.h"

namespace flypath::geometry {
namespace {

void tessellateAndCount(benchmark::State& state, std::span<const spline::NurbsSurface> patches,
                        double tolerance) {
  TessellationOptions options;
  options.tolerance = tolerance;
  std::size_t triangles = 0;
  double deviation = 0.0;
  for (auto _ : state) {
    Tessellation t = tessellate(patches, options);
    triangles = t.mesh.triangleCount();
    deviation = t.maxDeviation;
    benchmark::DoNotOptimize(t.mesh.positions.data());
  }
  state.counters["triangles"] = double(triangles);
  state.counters["maxDeviation"] = deviation;
  state.counters["triangles/s"] =
      benchmark::Counter(double(triangles), benchmark::Counter::kIsIterationInvariantRate);
}

void BM_BicubicPatchSet(benchmark::State& state) {
  static const std::vector<spline::NurbsSurface> quilt =
      test::randomQuilt(8, 8, 42, 0.2, false, false);
  tessellateAndCount(state, quilt, std::pow(10.0, -double(state.range(0))));
}
BENCHMARK(BM_BicubicPatchSet)
    ->DenseRange(2, 4)
    ->ArgName("tolerance_1e-")
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

void BM_NurbsSphere(benchmark::State& state) {
  static const spline::NurbsSurface sphere = nurbsSphere(glm::dvec3(0.0), 1.0);
  tessellateAndCount(state, std::span(&sphere, 1), std::pow(10.0, -double(state.range(0))));
}
BENCHMARK(BM_NurbsSphere)
    ->DenseRange(2, 4)
    ->ArgName("tolerance_1e-")
    ->Unit(benchmark::kMillisecond);

void BM_NurbsTorus(benchmark::State& state) {
  static const spline::NurbsSurface torus = nurbsTorus(glm::dvec3(0.0), 1.0, 0.3);
  tessellateAndCount(state, std::span(&torus, 1), std::pow(10.0, -double(state.range(0))));
}
BENCHMARK(BM_NurbsTorus)->DenseRange(2, 4)->ArgName("tolerance_1e-")->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace flypath::geometry

BENCHMARK_MAIN();
