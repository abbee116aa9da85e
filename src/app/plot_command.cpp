// `flypath plot PATH.yaml [--scene SCENE.yaml] -o plot.png|svg|pdf`: the path in one picture,
// to check it before rendering (plot/path_plot.h says what is drawn); `-o view.html`: the
// path in 3D in the browser (viewer/html_view.h).

#include <cstdio>
#include <memory>

#include <fmt/format.h>

#include "app/command_support.h"
#include "app/commands.h"
#include "core/error.h"
#include "parse/path_loader.h"
#include "parse/scene_loader.h"
#include "plot/path_plot.h"
#include "plot/plot_format.h"
#include "scene/scene_builder.h"
#include "viewer/html_view.h"

namespace flypath::app {

namespace {

// The scene as the plots and the browser view draw it: its geometry and materials. An
// environment map's pixels are not read (they are never drawn), so plotting a scene with a sky
// neither decodes it nor loads OpenImageIO (image/oiio_module.h); the loader has checked that
// the file exists.
scene::Scene plotScene(const std::string& file) {
  scene::SceneDescription description = parse::loadSceneDescription(file);
  if (description.environment.kind == scene::Environment::Kind::Map)
    description.environment.kind = scene::Environment::Kind::None;
  return scene::buildScene(description);
}

}  // namespace

namespace {

struct PlotCommandOptions {
  std::string pathFile;
  std::string sceneFile;
  std::string output;
  std::string size = "1600x1200";
  int every = 0;
  int ticks = 0;
  long long maxTriangles = static_cast<long long>(viewer::kDefaultMaxTriangles);
  bool sizeGiven = false;
  bool maxTrianglesGiven = false;
  bool quiet = false;
};

std::string thousands(std::size_t n) {
  std::string digits = std::to_string(n), text;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) text += ',';
    text += digits[i];
  }
  return text;
}

// `-o view.html`: the browser view, with the scene decimated to --max-triangles.
void runView(const PlotCommandOptions& options) {
  if (options.sizeGiven)
    throw Error(SourceLoc{"--size", 0, 0},
                "the 3D view fills the browser's window; --size is for .png, .svg and .pdf plots");
  const path::CameraPath path = parse::loadCameraPath(options.pathFile);
  const path::SampledPath sampled = path::samplePath(path);
  if (!options.quiet) warnAboutFallbacks(sampled, path);
  // The output folder must take the file before a scene is loaded and decimated.
  prepareOutputFolders({options.output}, options.quiet);

  viewer::ViewInput input;
  input.pathFile = options.pathFile;
  input.path = &path;
  input.sampled = &sampled;
  scene::Scene scene;
  if (!options.sceneFile.empty()) {
    scene = plotScene(options.sceneFile);
    input.sceneFile = options.sceneFile;
    for (const scene::SceneObject& object : scene.objects) {
      const scene::Material& material = scene.materials.at(object.material);
      input.objects.push_back({object.name, &object.mesh, material.color, material.emission});
    }
    input.frameAspect = static_cast<double>(scene.render.width) / scene.render.height;
    input.background = scene.render.background;
    for (const scene::Light& light : scene.lights)
      if (light.type == scene::LightType::Sun) {
        input.sunDirection = light.direction;
        break;
      }
    std::size_t triangles = 0;
    for (const scene::SceneObject& object : scene.objects) triangles += object.mesh.triangleCount();
    if (!options.quiet && triangles > static_cast<std::size_t>(options.maxTriangles))
      std::fprintf(stderr, "decimating the scene's %s triangles to at most %s (--max-triangles)\n",
                   thousands(triangles).c_str(),
                   thousands(static_cast<std::size_t>(options.maxTriangles)).c_str());
  }
  viewer::ViewOptions viewOptions;
  viewOptions.maxTriangles = static_cast<std::size_t>(options.maxTriangles);
  viewOptions.gazeEvery = options.every;
  viewOptions.tickEvery = options.ticks;
  const viewer::HtmlViewReport report = viewer::writeHtmlView(options.output, input, viewOptions);
  if (options.quiet) return;
  for (const std::string& name : report.clusteredObjects)
    std::fprintf(stderr,
                 "%s: warning: %s could not be simplified far enough without changing its shape's "
                 "topology; it was reduced by vertex clustering (coarser)\n",
                 options.sceneFile.c_str(), name.c_str());
  std::string scenePart;
  if (!options.sceneFile.empty())
    scenePart = report.outputTriangles < report.inputTriangles
                    ? fmt::format(
                          ", the scene decimated from {} to {} triangles (error about "
                          "{:.3g} units)",
                          thousands(report.inputTriangles), thousands(report.outputTriangles),
                          report.errorEstimate)
                    : fmt::format(", the scene's {} triangles", thousands(report.inputTriangles));
  std::fprintf(stderr,
               "wrote the 3D view of %s (%d frames, frustums every %d, ticks every %d%s) to %s "
               "(%.1f MB)\n",
               options.pathFile.c_str(), sampled.summary.frameCount, report.gazeEvery,
               report.tickEvery, scenePart.c_str(), options.output.c_str(),
               static_cast<double>(report.bytes) / 1e6);
}

void runPlot(const PlotCommandOptions& options) {
  // What can be checked before any work is checked first.
  if (viewer::isHtmlViewPath(options.output)) return runView(options);
  try {
    plot::plotFormatFromPath(options.output);
  } catch (const Error& error) {
    throw Error(SourceLoc{options.output, 0, 0},
                error.diagnostics().front().message + ", or as .html for the 3D view");
  }
  if (options.maxTrianglesGiven)
    throw Error(SourceLoc{"--max-triangles", 0, 0},
                "the pictures draw every triangle; --max-triangles is for the .html view");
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
    scene = plotScene(options.sceneFile);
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
      "of speed and curvature over time. PNG, SVG or PDF by the output's extension.\n"
      "With -o view.html: the path in 3D in the browser, one self-contained file (three.js\n"
      "and the scene inside, decimated to --max-triangles): orbit, pan and zoom, a time\n"
      "slider and play button, and \"look through the camera\" at any frame. Open\n"
      "view.html#frame=40 at frame 40, view.html#frame=40&view=camera through its camera.");
  command->add_option("path", options->pathFile, "Camera path file (paths/*.yaml)")->required();
  command->add_option("--scene", options->sceneFile,
                      "Scene file (scenes/*.yaml) whose objects are drawn behind the path");
  command
      ->add_option("-o,--output", options->output,
                   "Picture file: .png, .svg or .pdf, or .html for the 3D view in the browser "
                   "(written whole or not at all)")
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
                      "960x720; default 1600x1200 (not for .html, which fills the window)");
  command
      ->add_option("--max-triangles", options->maxTriangles,
                   "The .html view's triangle budget for the whole scene, which is decimated "
                   "to it (meshoptimizer) so that big scenes stay interactive; default 300000")
      ->check(wholeNumber(1, 1LL << 31));
  command->add_flag("-q,--quiet", options->quiet, "No warnings or progress on stderr");
  command->callback([options, command] {
    options->sizeGiven = command->count("--size") > 0;
    options->maxTrianglesGiven = command->count("--max-triangles") > 0;
    runPlot(*options);
  });
}

}  // namespace flypath::app
