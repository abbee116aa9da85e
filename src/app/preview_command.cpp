// `flypath preview SCENE.yaml PATH.yaml -o sheet.png`: a contact sheet of evenly spaced
// frames, rendered fast (small, few samples, one bounce), to see what the path will show.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>

#include <fmt/format.h>

#include "app/auto_exposure.h"
#include "app/command_support.h"
#include "app/commands.h"
#include "image/tone_map.h"
#include "parse/path_loader.h"
#include "parse/scene_loader.h"
#include "plot/contact_sheet.h"
#include "plot/plot_format.h"
#include "render/renderer.h"
#include "scene/scene_builder.h"
#include "sequence/frame_list.h"

namespace flypath::app {

namespace {

struct PreviewCommandOptions {
  std::string sceneFile;
  std::string pathFile;
  std::string output;
  int count = 12;
  std::string size;  // default: 320 wide at the scene's aspect
  int spp = 4;
  int bounces = 1;
  int columns = 0;
  int threads = 0;
  bool quiet = false;
  std::optional<std::string> exposure;  // --exposure: auto or stops
};

// The largest contact sheet, in pixels each way (Cairo draws images up to 32767).
constexpr int kMaxSheetSide = 16384;

void runPreview(const PreviewCommandOptions& options) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  plot::plotFormatFromPath(options.output);
  const std::optional<ExposureSetting> exposureOption = parseExposureOption(options.exposure);
  int width = 320, height = 180;
  if (!options.size.empty())
    std::tie(width, height) = parseImageSize(options.size, "--size", parse::kMaxImageSide);
  const path::CameraPath path = parse::loadCameraPath(options.pathFile);
  const scene::SceneDescription description = parse::loadSceneDescription(options.sceneFile);
  if (options.size.empty())  // the frames' own shape, so a tile shows what a frame will
    height = std::max(1, static_cast<int>(std::lround(320.0 * description.render.height /
                                                      description.render.width)));
  const path::SampledPath sampled = path::samplePath(path);
  const std::vector<int> frames =
      sequence::evenlySpacedFrames(sampled.summary.frameCount, options.count);
  const plot::ContactSheetLayout layout =
      plot::contactSheetLayout(static_cast<int>(frames.size()), width, height, options.columns);
  if (layout.width > kMaxSheetSide || layout.height > kMaxSheetSide)
    throw Error(
        SourceLoc{"--size", 0, 0},
        fmt::format("a sheet of {} frames of {}x{} would be {}x{} pixels; at most {} "
                    "each way: give a smaller --size or --count, or --columns",
                    frames.size(), width, height, layout.width, layout.height, kMaxSheetSide));
  // The output folder must take the file before minutes go into rendering.
  prepareOutputFolders({options.output}, options.quiet);

  if (!options.quiet) std::fprintf(stderr, "building the scene %s\n", options.sceneFile.c_str());
  const scene::Scene scene = scene::buildScene(description);
  render::RenderOptions renderOptions;
  renderOptions.width = width;
  renderOptions.height = height;
  renderOptions.samplesPerPixel = options.spp;
  renderOptions.maxBounces = options.bounces;
  renderOptions.threads = options.threads;
  render::Renderer renderer(scene, renderOptions);
  // The exposure the render of the sequence gets (auto meters the same pass as render does).
  const ExposureSetting exposure = exposureSetting(scene.render, exposureOption);
  image::ToneMapSettings toneMap;
  toneMap.exposureStops = chooseExposure(exposure, renderer, sampled, scene.render, options.quiet);

  plot::ContactSheet sheet;
  sheet.title = fmt::format("{}   along   {}", options.sceneFile, options.pathFile);
  sheet.columns = options.columns;
  const auto renderStart = Clock::now();
  for (size_t k = 0; k < frames.size(); ++k) {
    const path::CameraFrame& camera = sampled.frames[static_cast<size_t>(frames[k])];
    render::Film film = renderer.renderFrame(camera, camera.fovYDegrees, camera.frame);
    image::FloatImage linear;
    linear.width = film.width;
    linear.height = film.height;
    linear.pixels = std::move(film.rgba);
    image::DisplayImage display = image::toneMapImage(linear, toneMap, /*alpha=*/false);
    plot::SheetTile tile;
    tile.width = display.width;
    tile.height = display.height;
    tile.rgb = std::move(display.pixels);
    tile.label = fmt::format("frame {}   {:.2f} s", camera.frame, camera.timeSeconds);
    sheet.tiles.push_back(std::move(tile));
    if (!options.quiet)
      std::fprintf(stderr, "preview frame %d: %zu of %zu\n", camera.frame, k + 1, frames.size());
  }
  const double renderSeconds = std::chrono::duration<double>(Clock::now() - renderStart).count();
  // Only what the inputs determine goes on the sheet (not the render time), so the same
  // command gives the same file.
  sheet.subtitle = fmt::format(
      "{} of {} frames ({:.3g} s at {:g} fps), {}x{}, {} spp, {} bounce{}, "
      "exposure {:+.2f}{}",
      frames.size(), sampled.summary.frameCount, sampled.summary.durationSeconds,
      sampled.summary.fps, width, height, renderer.settings().samplesPerPixel,
      renderer.settings().maxBounces, renderer.settings().maxBounces == 1 ? "" : "s",
      toneMap.exposureStops, exposure.metered ? " (auto)" : "");
  plot::writeContactSheet(options.output, sheet);
  if (!options.quiet)
    std::fprintf(
        stderr, "wrote a contact sheet of %zu frames to %s: rendered in %s, %s in all\n",
        frames.size(), options.output.c_str(), formatDuration(renderSeconds).c_str(),
        formatDuration(std::chrono::duration<double>(Clock::now() - start).count()).c_str());
}

}  // namespace

void registerPreviewCommand(CLI::App& app) {
  auto options = std::make_shared<PreviewCommandOptions>();
  CLI::App* command = app.add_subcommand(
      "preview",
      "Render a contact sheet: COUNT evenly spaced frames of the path (the first and the last\n"
      "among them), small and fast, tiled in a grid and labelled with frame number and time.\n"
      "PNG, SVG or PDF by the output's extension.");
  command->add_option("scene", options->sceneFile, "Scene file (scenes/*.yaml)")->required();
  command->add_option("path", options->pathFile, "Camera path file (paths/*.yaml)")->required();
  command
      ->add_option("-o,--output", options->output,
                   "Contact sheet file: .png, .svg or .pdf (written whole or not at all)")
      ->required();
  command->add_option("--count", options->count, "Frames on the sheet (default 12)")
      ->check(wholeNumber(1, 1024));
  command->add_option("--size", options->size,
                      "Size of each frame WIDTHxHEIGHT (default: 320 wide at the scene's aspect, "
                      "320x180 for 16:9)");
  command->add_option("--spp", options->spp, "Samples per pixel (default 4)")
      ->check(wholeNumber(1, parse::kMaxSamplesPerPixel));
  command->add_option("--bounces", options->bounces, "Maximum bounces (default 1)")
      ->check(wholeNumber(0, parse::kMaxBounces));
  command
      ->add_option("--columns", options->columns,
                   "Frames per row (default 0: the sheet closest to 16:9)")
      ->check(wholeNumber(0, 1024));
  command->add_option("--threads", options->threads, "Worker threads (default 0: all cores)")
      ->check(wholeNumber(0, 1024));
  command->add_option("--exposure", options->exposure,
                      "auto (metered as render meters the sequence) or stops; default: the "
                      "scene's render.exposure");
  command->add_flag("-q,--quiet", options->quiet, "No progress on stderr");
  command->callback([options] { runPreview(*options); });
}

}  // namespace flypath::app
