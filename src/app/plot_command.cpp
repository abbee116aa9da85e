// `flypath plot PATH.yaml [--scene SCENE.yaml] -o plot.png|svg|pdf`: the path in one picture,
// to check it before rendering (plot/path_plot.h says what is drawn).

#include <cstdio>
#include <memory>

#include "app/command_support.h"
#include "app/commands.h"
#include "parse/path_loader.h"
#include "parse/scene_loader.h"
#include "plot/path_plot.h"
#include "plot/plot_format.h"

namespace flypath::app {

namespace {

struct PlotCommandOptions {
  std::string pathFile;
  std::string sceneFile;
  std::string output;
  std::string size = "1600x1200";
  int every = 0;
  int ticks = 0;
  bool quiet = false;
};

void runPlot(const PlotCommandOptions& options) {
  // What can be checked before any work is checked first.
  plot::plotFormatFromPath(options.output);
  plot::PathPlotOptions plotOptions;
  std::tie(plotOptions.width, plotOptions.height) = parseImageSize(
      options.size, "--size", plot::kMaxPlotSide, plot::kMinPlotWidth, plot::kMinPlotHeight);
  plotOptions.gazeEvery = options.every;
  plotOptions.tickEvery = options.ticks;
  plot::validatePlotOptions(plotOptions);

  const path::CameraPath path = parse::loadCameraPath(options.pathFile);
  const path::SampledPath sampled = path::samplePath(path);
  if (!options.quiet) warnAboutFallbacks(sampled, path);

  // The output folder must take the file before a scene is loaded and tessellated.
  prepareOutputFolders({options.output}, options.quiet);

  plot::PathPlotInput input;
  input.pathFile = options.pathFile;
  input.path = &path;
  input.sampled = &sampled;
  scene::Scene scene;
  if (!options.sceneFile.empty()) {
    scene = parse::loadScene(options.sceneFile);
    input.sceneFile = options.sceneFile;
    for (const scene::SceneObject& object : scene.objects)
      input.objects.push_back({object.name, &object.mesh});
    input.frustumAspect = static_cast<double>(scene.render.width) / scene.render.height;
  }
  plot::writePathPlot(options.output, input, plotOptions);
  if (!options.quiet)
    std::fprintf(stderr, "wrote the plot of %s (%d frames, gaze every %d, ticks every %d) to %s\n",
                 options.pathFile.c_str(), sampled.summary.frameCount,
                 plot::gazeStep(plotOptions, sampled.summary.frameCount),
                 plot::tickStep(plotOptions, sampled.summary.frameCount), options.output.c_str());
}

}  // namespace

void registerPlotCommand(CLI::App& app) {
  auto options = std::make_shared<PlotCommandOptions>();
  CLI::App* command = app.add_subcommand(
      "plot",
      "Draw a camera path to check it before rendering: top, front and side views and a\n"
      "perspective view with the curve coloured by speed, control points (size by weight),\n"
      "knots, frame ticks, gaze arrows, up vectors and camera frustums, frames where a\n"
      "fallback fired, the scene's objects (--scene) and the look-at point, and strip charts\n"
      "of speed and curvature over time. PNG, SVG or PDF by the output's extension.");
  command->add_option("path", options->pathFile, "Camera path file (paths/*.yaml)")->required();
  command->add_option("--scene", options->sceneFile,
                      "Scene file (scenes/*.yaml) whose objects are drawn behind the path");
  command
      ->add_option("-o,--output", options->output,
                   "Picture file: .png, .svg or .pdf (written whole or not at all)")
      ->required();
  command
      ->add_option("--every", options->every,
                   "Gaze arrows, up glyphs and frustums every K frames (default: about 12 "
                   "along the path)")
      ->check(wholeNumber(1, 1 << 30));
  command
      ->add_option("--ticks", options->ticks,
                   "Numbered frame ticks every K frames (default: about 16 along the path)")
      ->check(wholeNumber(1, 1 << 30));
  command->add_option("--size", options->size,
                      "Picture size WIDTHxHEIGHT in pixels (px for SVG, pt for PDF), at least "
                      "960x720; default 1600x1200");
  command->add_flag("-q,--quiet", options->quiet, "No warnings or progress on stderr");
  command->callback([options] { runPlot(*options); });
}

}  // namespace flypath::app
