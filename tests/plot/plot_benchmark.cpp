// What a plot costs: drawing and encoding a path plot (1600x1200) of a 145-frame path, alone
// and over a scene of 10 k to 1 M triangles (a sphere mesh), as PNG and SVG; and a contact
// sheet of 12 frames of 320x180. Prints figures; judges nothing. Loading a scene (Assimp,
// tessellation) is not included: see geometry_benchmark.

#include <filesystem>

#include <benchmark/benchmark.h>

#include "geometry/primitives.h"
#include "plot/contact_sheet.h"
#include "plot/path_plot.h"
#include "spline/knots.h"

namespace flypath::plot {
namespace {

// A B-spline of 7 points like paths/flythrough.yaml: 145 frames, easing in and out.
struct BenchmarkPath {
  path::CameraPath path{.curve = path::PathCurve(spline::BSplineCurve{4,
                                                                      spline::standardKnots(7, 4),
                                                                      {{-14, -10, 3},
                                                                       {-4, -13, 2},
                                                                       {8, -10, 2.5},
                                                                       {12, 0, 3},
                                                                       {6, 9, 4},
                                                                       {-4, 8, 3.5},
                                                                       {-9, 6, 3}}}),
                        .camera = {},
                        .source = {}, .travel = {}};
  path::SampledPath sampled;
  BenchmarkPath() {
    path.frameCount = 145;
    path.easing = path::Easing::InOut;
    sampled = path::samplePath(path);
  }
};

std::string outputFile(const char* extension) {
  return (std::filesystem::temp_directory_path() /
          (std::string("flypath-plot-benchmark") + extension))
      .string();
}

void plotWithScene(benchmark::State& state, const char* extension) {
  static const BenchmarkPath p;
  geometry::Tessellation sphere;
  PathPlotInput input;
  input.pathFile = "benchmark.yaml";
  input.path = &p.path;
  input.sampled = &p.sampled;
  if (state.range(0) > 0) {
    geometry::TessellationOptions options;
    options.resolution = static_cast<int>(state.range(0));
    sphere = geometry::sphereMesh({0.0, 0.0, 1.5}, 4.0, options);
    input.objects.push_back({"sphere", &sphere.mesh});
  }
  const std::string file = outputFile(extension);
  for (auto _ : state) writePathPlot(file, input, PathPlotOptions{});
  state.counters["triangles"] = double(sphere.mesh.triangleCount());
  state.counters["bytes"] = double(std::filesystem::file_size(file));
  std::filesystem::remove(file);
}

void BM_PathPlotPng(benchmark::State& state) {
  plotWithScene(state, ".png");
}
void BM_PathPlotSvg(benchmark::State& state) {
  plotWithScene(state, ".svg");
}
// Sphere resolutions 0 (no scene), 71, 224, 708: about 0, 10 k, 100 k and 1 M triangles.
BENCHMARK(BM_PathPlotPng)
    ->Arg(0)
    ->Arg(71)
    ->Arg(224)
    ->Arg(708)
    ->ArgName("sphere_resolution")
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PathPlotSvg)
    ->Arg(0)
    ->Arg(224)
    ->ArgName("sphere_resolution")
    ->Unit(benchmark::kMillisecond);

void BM_ContactSheetPng(benchmark::State& state) {
  ContactSheet sheet;
  sheet.title = "benchmark";
  for (int k = 0; k < 12; ++k) {
    SheetTile tile;
    tile.width = 320;
    tile.height = 180;
    tile.rgb.assign(320 * 180 * 3, static_cast<std::uint8_t>(20 * k));
    tile.label = "frame " + std::to_string(k);
    sheet.tiles.push_back(std::move(tile));
  }
  const std::string file = outputFile(".png");
  for (auto _ : state) writeContactSheet(file, sheet);
  std::filesystem::remove(file);
}
BENCHMARK(BM_ContactSheetPng)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace flypath::plot

BENCHMARK_MAIN();
