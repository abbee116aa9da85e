// `flypath export PATH.yaml -o FILE --format blender|gltf|chan|nerfstudio|transforms|colmap`:
// the per-frame cameras of a path written for another program, in its axis conventions
// (export/format_writers.h and the README's table).

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>

#include "app/command_support.h"
#include "app/commands.h"
#include "app/diagnostics_output.h"
#include "app/sample_table.h"
#include "app/signals.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "export/export_format.h"
#include "parse/path_loader.h"
#include "parse/scene_loader.h"
#include "path/frame_sampler.h"
#include "sequence/frame_list.h"
#include "sequence/frame_pattern.h"

namespace flypath::app {

namespace {

struct ExportCommandOptions {
  std::string pathFile;
  std::string output;
  std::string format;
  std::string sceneFile;
  std::string size;
  std::string frames;
  std::string framesPattern = "frames/frame_####.png";
  bool quiet = false;
};

// The format asked for, or the one the output name implies; an error naming the choices
// otherwise.
const exporting::ExportFormat& chooseFormat(const ExportCommandOptions& options) {
  if (!options.format.empty()) {
    const exporting::ExportFormat* format = exporting::findExportFormat(options.format);
    if (!format)
      throw Error(SourceLoc{"--format", 0, 0}, "unknown export format '" + options.format +
                                                   "'; the formats are " +
                                                   exporting::exportFormatNames());
    return *format;
  }
  const exporting::ExportFormat* format = exporting::exportFormatFromPath(options.output);
  if (!format)
    throw Error(SourceLoc{"--output", 0, 0},
                "cannot tell the export format from '" + options.output + "'; give --format (" +
                    exporting::exportFormatNames() +
                    "), or name the file *.py, *.gltf, *.chan, camera_path.json or "
                    "transforms.json, or a folder ending in '/'");
  return *format;
}

// Where one file of an export goes: the output itself, or a file in the output folder.
std::string outputPath(const exporting::ExportedFile& file, const std::string& output,
                       bool folder) {
  return folder ? (std::filesystem::path(output) / file.name).string() : output;
}

// Writes the files of an export, each whole or not at all: every file is complete in its
// temporary before the first is renamed into place. A SIGINT or SIGTERM before then writes
// nothing (the temporaries are removed) and ends with 130 / 143.
void writeExportedFiles(const exporting::ExportedFiles& files, const std::string& output,
                        bool folder) {
  std::vector<std::unique_ptr<AtomicFile>> outputs;
  for (const exporting::ExportedFile& file : files) {
    outputs.push_back(std::make_unique<AtomicFile>(outputPath(file, output, folder), true));
    outputs.back()->stream() << file.text;
    outputs.back()->stream().flush();
    if (!outputs.back()->stream())
      throw IoError(SourceLoc{outputs.back()->path(), 0, 0},
                    "cannot write the file: " + std::string(std::strerror(errno)));
  }
  if (StopSignals::stopRequested())
    throw Interrupted(StopSignals::signal(),
                      "interrupted by " + signalName(StopSignals::signal()) +
                          ": the export was abandoned, nothing was written to " + output);
  for (auto& out : outputs) out->commit();
}

void runExport(const ExportCommandOptions& options) {
  // Ctrl-C / SIGTERM leave no temporary file, and a `ulimit -f` limit is a write error
  // ("File too large", exit 1) rather than a kill (app/signals.h).
  const StopSignals stopSignals;
  // What can be checked before any work is checked first.
  const exporting::ExportFormat& format = chooseFormat(options);
  const sequence::FramePattern pattern(options.framesPattern, SourceLoc{"--frames-pattern", 0, 0});
  int width = 0, height = 0;
  if (!options.size.empty())
    std::tie(width, height) = parseImageSize(options.size, "--size", parse::kMaxImageSide);

  const path::CameraPath cameraPath = parse::loadCameraPath(options.pathFile);
  const path::SampledPath sampled = path::samplePath(cameraPath);
  if (!options.quiet) warnAboutFallbacks(sampled, cameraPath);
  const std::vector<int> frames =
      options.frames.empty() ? sequence::allFrames(sampled.summary.frameCount)
                             : sequence::parseFrameList(options.frames, sampled.summary.frameCount);
  if (options.size.empty()) {
    // The scene's render size, else the scenes' default.
    scene::RenderSettings render;
    if (!options.sceneFile.empty()) render = parse::loadSceneDescription(options.sceneFile).render;
    width = render.width;
    height = render.height;
  }

  exporting::CameraExport cameras;
  for (int frame : frames) cameras.frames.push_back(sampled.frames[static_cast<size_t>(frame)]);
  cameras.fps = cameraPath.fps;
  cameras.width = width;
  cameras.height = height;
  cameras.worldUp = cameraPath.camera.worldUp;
  cameras.framePattern = options.framesPattern;
  cameras.sourceName = std::filesystem::path(options.pathFile).filename().string();
  const exporting::ExportedFiles files = format.write(cameras);
  if (!options.quiet && !format.lensWarning.empty() && exporting::lensOpens(cameras)) {
    // Users must not lose the lens silently where the format has no place for it.
    std::vector<int> open;
    for (const path::CameraFrame& frame : cameras.frames)
      if (frame.apertureRadius > 0.0) open.push_back(frame.frame);
    printWarning(cameraPath.source.file, "the lens opens (camera.aperture > 0) at frame(s) " +
                                             frameList(open) + "; " +
                                             std::string(format.lensWarning));
  }

  // The output folder (for colmap the folder itself) is created and must take files; bad
  // input above creates none.
  std::vector<std::string> outputs;
  for (const exporting::ExportedFile& file : files)
    outputs.push_back(outputPath(file, options.output, format.folder));
  prepareOutputFolders(outputs, options.quiet);

  writeExportedFiles(files, options.output, format.folder);
  if (!options.quiet)
    std::fprintf(stderr, "wrote %zu cameras (frames %d-%d, %dx%d, %g fps) as %s to %s\n",
                 cameras.frames.size(), frames.front(), frames.back(), width, height, cameras.fps,
                 std::string(format.name).c_str(), options.output.c_str());
}

}  // namespace

void registerExportCommand(CLI::App& app) {
  auto options = std::make_shared<ExportCommandOptions>();
  std::string formats;
  for (const exporting::ExportFormat& format : exporting::exportFormats())
    formats += "\n  " + std::string(format.name) + std::string(12 - format.name.size(), ' ') +
               std::string(format.typicalFile) + std::string(18 - format.typicalFile.size(), ' ') +
               std::string(format.summary);
  std::string lenses = "\nThe lens (camera.aperture, camera.focus):";
  for (const exporting::ExportFormat& format : exporting::exportFormats())
    lenses += "\n  " + std::string(format.name) + std::string(12 - format.name.size(), ' ') +
              std::string(format.lens);
  CLI::App* command = app.add_subcommand(
      "export",
      "Export the per-frame cameras of a path (frame numbers as in 'flypath sample') for another\n"
      "program, each format in its own axis conventions (see the README's table):" +
          formats + lenses +
          "\nOnly blender has a lens; where a path opens it (camera.aperture > 0) the other "
          "formats\nwarn on stderr that their readers will see a pinhole.");
  command->add_option("path", options->pathFile, "Camera path file (paths/*.yaml)")->required();
  command
      ->add_option("-o,--output", options->output,
                   "Output file (a folder for colmap), written whole or not at all")
      ->required();
  command->add_option("--format", options->format,
                      "blender, gltf, chan, nerfstudio, transforms or colmap; default: from the "
                      "output name (.py, .gltf, .chan, camera_path.json, transforms.json, "
                      "folder/)");
  command->add_option("--scene", options->sceneFile,
                      "Scene file whose render size the cameras take (default 1280x720)");
  command->add_option("--size", options->size,
                      "Image size WIDTHxHEIGHT (default: the scene's, else 1280x720)");
  command->add_option("--frames", options->frames,
                      "Frames to export: numbers, ranges and steps, e.g. 0-240, 0-240x4, "
                      "5,10,20-30; default: all");
  command->add_option("--frames-pattern", options->framesPattern,
                      "transforms, colmap: the frame files 'flypath render -o PATTERN' writes, "
                      "relative to the exported file (default frames/frame_####.png)");
  command->add_flag("-q,--quiet", options->quiet, "No warnings or progress on stderr");
  command->callback([options] { runExport(*options); });
}

}  // namespace flypath::app
