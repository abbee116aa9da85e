// `flypath sample` and `flypath check`: the camera path alone.

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "app/command_support.h"
#include "app/commands.h"
#include "app/diagnostics_output.h"
#include "app/explicit_path.h"
#include "app/sample_table.h"
#include "core/atomic_file.h"
#include "parse/path_loader.h"

namespace flypath::app {

namespace {

struct SampleOptions {
  std::string pathFile;
  std::string format;
  std::string output;
  bool quiet = false;
  bool curve = false;
};

void runSample(const SampleOptions& options) {
  const path::CameraPath path = parse::loadCameraPath(options.pathFile);
  const bool toFile = !options.output.empty() && options.output != "-";
  if (toFile) prepareOutputFolders({options.output}, options.quiet);
  const path::SampledPath sampled = path::samplePath(path);
  if (!options.quiet) warnAboutFallbacks(sampled, path);

  std::string format = options.format;
  if (format.empty())
    format = std::filesystem::path(options.output).extension() == ".json" ? "json" : "csv";
  auto write = [&](std::ostream& out) {
    if (options.curve)
      out << explicitPathYaml(path, options.pathFile);
    else if (format == "json")
      writeSampleJson(out, sampled, path, options.pathFile);
    else
      writeSampleCsv(out, sampled);
  };
  if (!toFile) {
    write(std::cout);
    std::cout.flush();
    return;
  }
  AtomicFile file(options.output);
  write(file.stream());
  file.commit();
  if (!options.quiet)
    std::fprintf(stderr, "wrote %d frames to %s\n", sampled.summary.frameCount,
                 options.output.c_str());
}

}  // namespace

void registerSampleCommand(CLI::App& app) {
  auto options = std::make_shared<SampleOptions>();
  CLI::App* command = app.add_subcommand(
      "sample",
      "Sample a camera path per frame: position, gaze, up and speed as CSV or JSON.\n"
      "CSV columns: frame,time,t,s,x,y,z,gx,gy,gz,ux,uy,uz,speed,fov (frame f at time f/fps).");
  command->add_option("path", options->pathFile, "Camera path file (paths/*.yaml)")->required();
  command
      ->add_option("--format", options->format,
                   "Output format; default: json if -o ends in .json, else csv")
      ->check(CLI::IsMember({"csv", "json"}));
  command->add_option("-o,--output", options->output,
                      "Output file (written whole or not at all); default: standard output");
  command->add_flag("--curve", options->curve,
                    "Print the path as path YAML with its curve explicit (bspline/nurbs: order, "
                    "knots, points, weights; waypoint_params and times for timed curves) "
                    "instead of the frames");
  command->add_flag("-q,--quiet", options->quiet, "No warnings or progress on stderr");
  command->callback([options] { runSample(*options); });
}

void registerCheckCommand(CLI::App& app) {
  auto pathFile = std::make_shared<std::string>();
  CLI::App* command = app.add_subcommand(
      "check", "Validate a camera path and print its summary (length, frames, speed, fallbacks).");
  command->add_option("path", *pathFile, "Camera path file (paths/*.yaml)")->required();
  command->callback([pathFile] {
    const path::CameraPath path = parse::loadCameraPath(*pathFile);
    const path::SampledPath sampled = path::samplePath(path);
    warnAboutFallbacks(sampled, path);
    std::fputs(describeSummary(sampled, path, *pathFile).c_str(), stdout);
  });
}

}  // namespace flypath::app
