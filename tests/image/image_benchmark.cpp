// What writing one 1280x720 frame costs, per format and setting, to choose the defaults: the
// background writer must keep up with the renderer. Every iteration writes a whole file
// through writeImage() (tone mapping, encoding, fsync, rename) into a folder under the system's
// temporary folder; ToneMap is the tone mapping alone.
//
// Two frames bracket real renders (see Film below): noisy and clean. The machine is shared:
// run with --benchmark_repetitions=5 --benchmark_report_aggregates_only=true and read the
// medians of the CPU column, the process's CPU time over all its threads (OpenEXR compresses
// on a thread pool); the wall time mostly measures the other processes. Figures are
// milliseconds per frame and the file size ("bytes").

#include <cmath>
#include <filesystem>
#include <random>
#include <string>
#include <unistd.h>

#include <benchmark/benchmark.h>

#include "image/image_writer.h"
#include "image/tone_map.h"

namespace flypath::image {
namespace {

constexpr int kWidth = 1280;
constexpr int kHeight = 720;

// Noisy: as a path tracer leaves a frame at moderate sample counts, 4% per-pixel noise on
// smooth shading (noise is what makes lossless compression slow and large). Clean: the same
// shading without noise, as after many samples or a denoiser. The two bracket real frames.
enum class Film { Noisy, Clean };

const FloatImage& film(Film kind) {
  auto make = [](float noiseLevel) {
    FloatImage f(kWidth, kHeight);
    std::mt19937 random(2024);
    std::normal_distribution<float> noise(0.0f, 1.0f);
    for (int y = 0; y < kHeight; ++y) {
      for (int x = 0; x < kWidth; ++x) {
        float* p = f.pixel(x, y);
        const float u = static_cast<float>(x) / kWidth, v = static_cast<float>(y) / kHeight;
        const float shade = 0.2f + 0.8f * std::fabs(std::sin(6.0f * u) * std::cos(4.0f * v));
        const float base[3] = {shade * 0.9f, shade * 0.7f, shade * (0.4f + 0.6f * v)};
        for (int c = 0; c < 3; ++c)
          p[c] = std::max(0.0f, base[c] * (1.0f + noiseLevel * noise(random)));
        p[3] = 1.0f;
      }
    }
    return f;
  };
  static const FloatImage noisy = make(0.04f), clean = make(0.0f);
  return kind == Film::Noisy ? noisy : clean;
}

void writeFrame(benchmark::State& state, Film kind, const std::string& extension,
                const ImageWriteOptions& options) {
  const FloatImage& frame = film(kind);
  const std::filesystem::path folder = std::filesystem::temp_directory_path() /
                                       ("flypath_image_benchmark-" + std::to_string(::getpid()));
  std::filesystem::create_directories(folder);
  const std::string path = (folder / ("frame" + extension)).string();
  FrameMetadata metadata;
  metadata.version = "benchmark";
  for (auto _ : state) writeImage(path, frame, options, metadata);
  state.counters["bytes"] = static_cast<double>(std::filesystem::file_size(path));
  std::filesystem::remove_all(folder);
}

// Process CPU time (OpenEXR compresses on its own threads) next to the wall time, which on a
// shared machine mostly measures the other processes.
#define FLYPATH_IMAGE_BENCHMARK(b) \
  BENCHMARK_CAPTURE(b, noisy, Film::Noisy)->MeasureProcessCPUTime()->Unit(benchmark::kMillisecond)
#define FLYPATH_IMAGE_BENCHMARK_CLEAN(b) \
  BENCHMARK_CAPTURE(b, clean, Film::Clean)->MeasureProcessCPUTime()->Unit(benchmark::kMillisecond)

void Png(benchmark::State& state, Film kind) {
  ImageWriteOptions options;
  options.pngCompressionLevel = static_cast<int>(state.range(0));
  options.alpha = false;
  writeFrame(state, kind, ".png", options);
}
FLYPATH_IMAGE_BENCHMARK(Png)->Arg(1)->Arg(3)->Arg(6)->Arg(9);
FLYPATH_IMAGE_BENCHMARK_CLEAN(Png)->Arg(1)->Arg(3)->Arg(6);

void PngWithAlpha(benchmark::State& state, Film kind) {
  ImageWriteOptions options;
  options.pngCompressionLevel = static_cast<int>(state.range(0));
  writeFrame(state, kind, ".png", options);
}
FLYPATH_IMAGE_BENCHMARK(PngWithAlpha)->Arg(1)->Arg(6);

void ExrHalf(benchmark::State& state, Film kind, const char* compression) {
  ImageWriteOptions options;
  options.exrCompression = compression;
  writeFrame(state, kind, ".exr", options);
}
#define FLYPATH_EXR_BENCHMARK(name, compression)                     \
  BENCHMARK_CAPTURE(ExrHalf, name##_noisy, Film::Noisy, compression) \
      ->MeasureProcessCPUTime()                                      \
      ->Unit(benchmark::kMillisecond);                               \
  BENCHMARK_CAPTURE(ExrHalf, name##_clean, Film::Clean, compression) \
      ->MeasureProcessCPUTime()                                      \
      ->Unit(benchmark::kMillisecond)
FLYPATH_EXR_BENCHMARK(none, "none");
FLYPATH_EXR_BENCHMARK(zip, "zip");
FLYPATH_EXR_BENCHMARK(zip1, "zip:1");
FLYPATH_EXR_BENCHMARK(zips, "zips");
FLYPATH_EXR_BENCHMARK(piz, "piz");
FLYPATH_EXR_BENCHMARK(dwaa45, "dwaa:45");

void ExrFloatZip(benchmark::State& state, Film kind) {
  ImageWriteOptions options;
  options.exrPixelType = ExrPixelType::Float;
  writeFrame(state, kind, ".exr", options);
}
FLYPATH_IMAGE_BENCHMARK(ExrFloatZip);

void Jpeg(benchmark::State& state, Film kind) {
  ImageWriteOptions options;
  options.jpegQuality = static_cast<int>(state.range(0));
  writeFrame(state, kind, ".jpg", options);
}
FLYPATH_IMAGE_BENCHMARK(Jpeg)->Arg(90)->Arg(95);

void TiffZip(benchmark::State& state, Film kind) {
  ImageWriteOptions options;
  options.alpha = false;
  writeFrame(state, kind, ".tif", options);
}
FLYPATH_IMAGE_BENCHMARK(TiffZip);

void ToneMap(benchmark::State& state, Film kind) {
  const FloatImage& frame = film(kind);
  for (auto _ : state) benchmark::DoNotOptimize(toneMapImage(frame, ToneMapSettings{}, false));
}
FLYPATH_IMAGE_BENCHMARK(ToneMap);

}  // namespace
}  // namespace flypath::image

BENCHMARK_MAIN();
