// `flypath render SCENE PATH -o out/frame_####.exr`: the main job. Every frame of the path
// (or the --frames / --shard selection) rendered through the scene and written through the
// background image writer while the next frame renders.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <future>
#include <memory>
#include <optional>
#include <set>

#include <fmt/format.h>

#include "app/auto_exposure.h"
#include "app/command_support.h"
#include "app/commands.h"
#include "app/diagnostics_output.h"
#include "app/frame_progress.h"
#include "app/render_budget.h"
#include "app/render_manifest_check.h"
#include "app/render_plan.h"
#include "app/render_video.h"
#include "app/signals.h"
#include "geometry/worker_threads.h"
#include "image/async_image_writer.h"
#include "image/image_format.h"
#include "image/image_reader.h"
#include "image/oiio_module.h"
#include "image/video_writer.h"
#include "parse/path_loader.h"
#include "parse/scene_loader.h"
#include "path/frame_sampler.h"
#include "path/path_cameras.h"
#include "render/renderer.h"
#include "scene/scene_builder.h"
#include "sequence/frame_list.h"
#include "sequence/frame_pattern.h"
#include "sequence/shard.h"
#include "sequence/shard_environment.h"

#ifndef FLYPATH_VERSION
#define FLYPATH_VERSION "unknown"
#endif

namespace flypath::app {

namespace {

struct RenderCommandOptions {
  std::string sceneFile;
  std::string pathFile;
  std::string output;
  std::string frames;
  std::string shard;
  std::string size;
  std::optional<int> spp;
  std::optional<int> bounces;
  int threads = 0;
  std::optional<int> shardCount;
  std::optional<int> plan;
  std::string isa;
  bool resume = false;
  bool resumeAnyway = false;
  bool overwrite = false;
  bool preview = false;
  bool quiet = false;
  bool noAlpha = false;
  std::string exrCompression = "piz";   // image::ImageWriteOptions' default
  std::optional<std::string> exposure;  // --exposure: auto or stops
  std::optional<int> crf;               // videos
  std::string keepFrames;               // videos: also write the frames to this folder
  std::optional<double> fps;            // videos: the frame rate (default: the path's)
  double progressEvery = 10.0;          // --progress-every: seconds, 0 = never
  std::string aovs;
};

VideoRenderRequest videoRequest(const RenderCommandOptions& options) {
  VideoRenderRequest request;
  request.output = options.output;
  request.keepFrames = options.keepFrames;
  request.crf = options.crf;
  request.resume = options.resume;
  request.resumeAnyway = options.resumeAnyway;
  request.overwrite = options.overwrite;
  request.shard = !options.shard.empty();
  request.plan = options.plan;
  request.fps = options.fps;
  return request;
}

// One AOV of --aovs: its name, its channels in an EXR file, and its values in the film.
struct AovOutput {
  const char* name;
  std::vector<std::string> channels;
  const std::vector<float> render::Film::*values;
};

const AovOutput kAovOutputs[] = {
    {"depth", {"Z"}, &render::Film::depth},
    {"normal", {"N.X", "N.Y", "N.Z"}, &render::Film::normal},
    {"albedo", {"albedo.R", "albedo.G", "albedo.B"}, &render::Film::albedo},
};

// --aovs depth,normal,albedo: the AOVs asked for, in the order of kAovOutputs.
std::vector<const AovOutput*> parseAovs(const std::string& list, render::Aovs& aovs) {
  std::vector<const AovOutput*> chosen;
  if (list.empty()) return chosen;
  std::set<std::string> names;
  size_t start = 0;
  while (start <= list.size()) {
    const size_t comma = std::min(list.find(',', start), list.size());
    const std::string name = list.substr(start, comma - start);
    const auto known = std::find_if(std::begin(kAovOutputs), std::end(kAovOutputs),
                                    [&](const AovOutput& aov) { return name == aov.name; });
    if (known == std::end(kAovOutputs))
      throw Error(SourceLoc{"--aovs", 0, 0},
                  (name.empty() ? std::string("an empty AOV name in '") + list + "'"
                                : "unknown AOV '" + name + "'") +
                      "; the AOVs are depth, normal and albedo, separated by commas "
                      "(--aovs depth,normal,albedo)");
    names.insert(name);
    start = comma + 1;
  }
  for (const AovOutput& aov : kAovOutputs)
    if (names.count(aov.name)) chosen.push_back(&aov);
  aovs.depth = names.count("depth") > 0;
  aovs.normal = names.count("normal") > 0;
  aovs.albedo = names.count("albedo") > 0;
  return chosen;
}

// Where an AOV goes when the frame's format has no room for extra channels: an EXR file
// beside the frame, out/f_0001.png -> out/f_0001.depth.exr.
std::string aovFileName(const std::string& frameFile, const char* aov) {
  std::filesystem::path file(frameFile);
  file.replace_extension(std::string(".") + aov + ".exr");
  return file.string();
}

// The film's values of `aovs`, pixel by pixel, as FloatImage's extra channels.
void addAovChannels(const render::Film& film, const std::vector<const AovOutput*>& aovs,
                    image::FloatImage& image) {
  size_t channels = 0;
  for (const AovOutput* aov : aovs) {
    image.extraNames.insert(image.extraNames.end(), aov->channels.begin(), aov->channels.end());
    channels += aov->channels.size();
  }
  const size_t pixels = size_t(film.width) * size_t(film.height);
  image.extraValues.resize(pixels * channels);
  size_t offset = 0;
  for (const AovOutput* aov : aovs) {
    const std::vector<float>& values = film.*(aov->values);
    const size_t n = aov->channels.size();
    for (size_t p = 0; p < pixels; ++p)
      for (size_t c = 0; c < n; ++c)
        image.extraValues[p * channels + offset + c] = values[p * n + c];
    offset += n;
  }
}

// A render killed outright (SIGKILL, power loss) leaves the temporary file of the frame it
// was writing (core/atomic_file.h names it ".<frame file>.tmp-<pid>-<n>"); remove those of the
// frames about to be rendered, so the folder holds only complete frames.
void removeStaleTemporaryFiles(const std::vector<std::string>& files) {
  std::set<std::string> prefixes;
  std::filesystem::path folder;
  for (const std::string& name : files) {
    const std::filesystem::path file(name);
    folder = file.parent_path();
    prefixes.insert("." + file.filename().string() + ".tmp-");
  }
  if (prefixes.empty()) return;
  std::error_code ec;
  const std::filesystem::path dir = folder.empty() ? std::filesystem::path(".") : folder;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    const size_t tmp = name.find(".tmp-");
    if (name.empty() || name[0] != '.' || tmp == std::string::npos) continue;
    if (prefixes.count(name.substr(0, tmp + 5))) std::filesystem::remove(entry.path(), ec);
  }
}

// The file names of `frames`.
std::vector<std::string> frameFileNames(const sequence::FramePattern& pattern,
                                        const std::vector<int>& frames) {
  std::vector<std::string> names;
  names.reserve(frames.size());
  for (int frame : frames) names.push_back(pattern.fileName(frame));
  return names;
}

// --shard K/N, or --shard auto from the farm's environment (sequence/shard_environment.h).
sequence::Shard chooseShard(const RenderCommandOptions& options) {
  if (options.shard != "auto") {
    if (options.shardCount)
      throw Error(SourceLoc{"--shard-count", 0, 0},
                  "--shard-count only goes with --shard auto (--shard K/N names the count)");
    return sequence::parseShard(options.shard);
  }
  return sequence::shardFromEnvironment(sequence::processEnvironment(), options.shardCount);
}

// The first steps of start-up once every check has passed: the worker threads for the
// scene's parallel parts (reading mesh files, tessellating, checking; the BVH's build uses the
// same pool) are started first, because glibc starts no thread while a dlopen runs; then
// OpenImageIO (image/oiio_module.h) loads on a background thread while the scene is read,
// tessellated and put in its BVH, instead of before the first frame's file (about 0.3 s of
// CPU). Only PNG, JPEG and TIFF frames need it (EXR frames and AOV files are OpenEXR's,
// image/exr_encoder.h): a video alone or EXR frames need it only for the scene's textures,
// which load it themselves.
void startRender(geometry::WorkerThreads& workers, bool framesNeedOiio,
                 std::optional<image::OiioModulePreload>& oiioPreload) {
  workers.start();
  if (framesNeedOiio) oiioPreload.emplace();
}

void runRender(RenderCommandOptions options) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  // Ctrl-C / SIGTERM from here on stop the render cleanly (app/signals.h).
  const StopSignals stopSignals;
  // Everything that can be checked before any work is checked first. A video's frames go
  // to ffmpeg (and, with --keep-frames, to PNG files too); a video is encoded in one run, so
  // --resume, --resume-anyway, --shard and --plan N > 1 are refused for it (render_video.h).
  const std::optional<image::VideoContainer> video = image::videoContainerFromPath(options.output);
  if (video)
    checkVideoRender(*video, videoRequest(options));
  else
    checkNotVideoOptions(videoRequest(options));
  const bool writeFrames = !video || !options.keepFrames.empty();
  if (options.resumeAnyway) options.resume = true;
  // A name without a frame number is fine for a single frame (checked once the frames are
  // known, below).
  const sequence::FramePattern pattern(
      video ? keptFramesPattern(options.keepFrames) : options.output,
      SourceLoc{video ? "--keep-frames" : "--output", 0, 0},
      sequence::FramePattern::Placeholder::Optional);
  image::imageFormatFromPath(pattern.pattern());
  if (options.resume && options.overwrite)
    throw Error(SourceLoc{"--resume", 0, 0}, "--resume and --overwrite exclude each other");
  image::ImageWriteOptions writeOptions;
  writeOptions.alpha = !options.noAlpha;
  writeOptions.exrCompression = options.exrCompression;
  image::validateWriteOptions(writeOptions, SourceLoc{"--exr-compression", 0, 0});
  const std::optional<ExposureSetting> exposureOption = parseExposureOption(options.exposure);
  render::Aovs aovs;
  const std::vector<const AovOutput*> aovOutputs = parseAovs(options.aovs, aovs);
  // EXR frames carry the AOVs as extra channels; other formats get an EXR file per AOV.
  const bool aovsInFrame = image::imageFormatFromPath(pattern.pattern()) == image::ImageFormat::Exr;
  if (!aovOutputs.empty() && !writeFrames)
    throw Error(SourceLoc{"--aovs", 0, 0},
                "a video has no room for AOVs; add --keep-frames DIR, which writes them beside "
                "the kept frames, or render EXR frames");
  const auto filesOfFrame = [&](int frame) {
    std::vector<std::string> files{pattern.fileName(frame)};
    if (!aovsInFrame)
      for (const AovOutput* aov : aovOutputs)
        files.push_back(aovFileName(files.front(), aov->name));
    return files;
  };

  const path::CameraPath cameraPath = parse::loadCameraPath(options.pathFile);
  // Every frame's camera, and the cameras between frames for motion blur.
  const path::PathCameras pathCameras(cameraPath);
  const path::SampledPath& sampled = pathCameras.sampled();
  std::vector<int> frames =
      options.frames.empty() ? sequence::allFrames(sampled.summary.frameCount)
                             : sequence::parseFrameList(options.frames, sampled.summary.frameCount);
  // The shard is chosen before anything on disk is looked at, so that the split never depends
  // on which frames exist already.
  // One file name for several frames would write them all over each other; the whole
  // selection counts, before the shard, since every shard would write the same name.
  if (frames.size() != 1) pattern.requirePlaceholder();
  const std::vector<int> allSelected = frames;
  if (!options.shard.empty()) {
    const sequence::Shard shard = chooseShard(options);
    frames = sequence::selectShard(frames, shard);
    if (!options.quiet && options.shard == "auto")
      std::fprintf(stderr, "shard %d/%d (%s)\n", shard.index, shard.count,
                   sequence::shardEnvironmentSource(sequence::processEnvironment()).c_str());
  }

  render::RenderOptions renderOptions;
  renderOptions.samplesPerPixel = options.spp;
  renderOptions.maxBounces = options.bounces;
  renderOptions.threads = options.threads;
  renderOptions.isa = options.isa;
  renderOptions.cancel = &StopSignals::stopRequested();
  std::atomic<std::uint64_t> tilesDone{0};  // progress within long frames
  renderOptions.tilesDone = &tilesDone;
  renderOptions.aovs = aovs;
  const scene::SceneDescription description = parse::loadSceneDescription(options.sceneFile);
  // PNG, JPEG and TIFF frames are exposed by --exposure or the scene's render.exposure: stops,
  // or auto, metered below once the scene is built.
  const ExposureSetting exposure = exposureSetting(description.render, exposureOption);
  int width = description.render.width;
  int height = description.render.height;
  if (!options.size.empty())
    std::tie(width, height) = parseImageSize(options.size, "--size", parse::kMaxImageSide);
  if (options.preview) {
    // A fast look: a quarter of the size, one sample, direct light and one bounce.
    width = std::max(1, width / 4);
    height = std::max(1, height / 4);
    if (!options.spp) renderOptions.samplesPerPixel = 1;
    if (!options.bounces) renderOptions.maxBounces = 1;
  }
  renderOptions.width = width;
  renderOptions.height = height;
  const render::ResolvedSettings resolved =
      render::resolveSettings(description.render, renderOptions);
  // OpenEXR compresses on as many threads as the render traces on (as OpenImageIO's writer
  // did): beside tracing they take its CPU either way, and the last frame's file is done sooner.
  writeOptions.exrThreads = resolved.threads;
  image::VideoOptions videoOptions{width, height, options.fps.value_or(cameraPath.fps), options.crf,
                                   writeOptions.toneMap};
  if (video)
    image::validateVideoOptions(
        *video, videoOptions, SourceLoc{options.size.empty() ? options.sceneFile : "--size", 0, 0});
  // An absurd request is refused here, before the scene is built or a file touched.
  checkRenderBudget(resolved.width, resolved.height, resolved.samplesPerPixel,
                    SourceLoc{options.spp             ? std::string("--spp")
                              : !options.size.empty() ? std::string("--size")
                                                      : options.sceneFile,
                              0, 0},
                    availableMemoryBytes());

  if (options.plan) {
    printRenderPlan(description, renderOptions, sampled, allSelected, *options.plan, options.quiet);
    return;
  }

  // Settings-safe resume: the folder's manifest must say the same settings (or the user says
  // what to do about it) before any file is looked at or touched. A video has no manifest (it
  // is written whole, in one run); the frames it keeps (--keep-frames DIR) are an ordinary
  // frame folder and get one.
  const std::filesystem::path folder =
      std::filesystem::path(pattern.fileName(frames.empty() ? 0 : frames.front())).parent_path();
  const auto makeManifest = [&] {
    sequence::RenderManifest made =
        renderManifest(options.sceneFile, options.pathFile, description, resolved,
                       pattern.pattern(), writeOptions.alpha, writeOptions.exrCompression,
                       exposure.metered ? std::string("auto") : fmt::format("{}", exposure.stops),
                       options.isa, FLYPATH_VERSION);
    if (!aovOutputs.empty()) {
      std::string names;
      for (const AovOutput* aov : aovOutputs)
        names += (names.empty() ? "" : ",") + std::string(aov->name);
      made.settings.emplace_back("aovs", names);
    }
    return made;
  };
  const ManifestPolicy policy = options.overwrite      ? ManifestPolicy::Replace
                                : options.resumeAnyway ? ManifestPolicy::MixAnyway
                                                       : ManifestPolicy::Refuse;
  // The manifest's fingerprints read every input file whole (FNV-1a, one byte after the
  // other: about 50 ms for a 38 MB mesh). Where the folder has no manifest yet, or --overwrite
  // replaces it, no comparison can refuse the render, so they are computed on a thread of
  // their own while the scene is built and waited for only to write the manifest (with
  // --threads 1, here, before the render).
  std::error_code noManifest;
  const bool folderHasManifest = std::filesystem::exists(
      (folder.empty() ? std::filesystem::path(".") : folder) / sequence::kManifestFileName,
      noManifest);
  std::future<sequence::RenderManifest> pendingManifest;
  sequence::RenderManifest manifest;
  if (writeFrames && (!folderHasManifest || policy == ManifestPolicy::Replace) &&
      resolved.threads != 1)
    pendingManifest = std::async(std::launch::async, makeManifest);
  else
    manifest = makeManifest();
  std::vector<std::string> changes = writeFrames && !pendingManifest.valid()
                                         ? checkManifest(folder, manifest, policy)
                                         : std::vector<std::string>{};
  if (!changes.empty() && policy == ManifestPolicy::MixAnyway) {
    std::string mixed;
    for (const std::string& change : changes) {
      std::fprintf(stderr, "warning: --resume-anyway: the folder's frames differ: %s\n",
                   change.c_str());
      mixed += (mixed.empty() ? "" : ", ") + change;
    }
    // The manifest says so, so that nobody takes the folder for one consistent render.
    manifest.notes.emplace_back("mixed_settings", "frames of earlier settings kept: " + mixed);
  }

  // Frames whose file exists: skipped when complete (--resume), replaced (--overwrite), or an
  // error before any work, so nothing is lost by accident.
  std::vector<int> todo;
  int skipped = 0;
  for (int frame : frames) {
    const std::vector<std::string> files = filesOfFrame(frame);
    const auto existing = std::find_if(files.begin(), files.end(), [](const std::string& file) {
      return std::filesystem::exists(file);
    });
    const std::string& file = existing == files.end() ? files.front() : *existing;
    if (!writeFrames || existing == files.end() || options.overwrite) {
      todo.push_back(frame);
    } else if (options.resume) {
      // Complete only when the frame and each of its AOV files are.
      if (std::all_of(files.begin(), files.end(), [&](const std::string& file) {
            return image::isCompleteImage(file, width, height);
          }))
        ++skipped;
      else
        todo.push_back(frame);
    } else if (video) {
      throw Error(SourceLoc{file, 0, 0},
                  "the frame file exists already; use --overwrite to render the video and its "
                  "kept frames again, or keep the frames in another folder");
    } else {
      throw Error(SourceLoc{file, 0, 0},
                  "the frame file exists already; use --resume to keep complete frames and "
                  "render the rest, or --overwrite to render them all again");
    }
  }

  // Every refusal is behind us: start-up (startRender, below) and the output folders.
  geometry::WorkerThreads workers(options.threads);
  std::optional<image::OiioModulePreload> oiioPreload;
  const bool framesNeedOiio =
      writeFrames && image::imageFormatFromPath(pattern.pattern()) != image::ImageFormat::Exr;
  startRender(workers, framesNeedOiio, oiioPreload);
  prepareOutputFolders(
      videoAndFrameFiles(video ? options.output : std::string(),
                         writeFrames ? frameFileNames(pattern, todo) : std::vector<std::string>{}),
      options.quiet);
  if (writeFrames) {
    std::vector<std::string> todoFiles;
    for (int frame : todo)
      for (const std::string& name : filesOfFrame(frame)) todoFiles.push_back(name);
    removeStaleTemporaryFiles(todoFiles);
  }
  if (!options.quiet) std::fprintf(stderr, "building the scene %s\n", options.sceneFile.c_str());
  scene::Scene scene = scene::buildScene(description, {}, &workers);
  const double loadSeconds = std::chrono::duration<double>(Clock::now() - start).count();
  // Embree's buffers take the triangles, and the scene's copy is freed as they do.
  render::Renderer renderer(scene, renderOptions, render::ReleaseMeshes{});
  const double readySeconds = std::chrono::duration<double>(Clock::now() - start).count();
  // Written once the scene built: a scene that fails to build leaves the folder untouched, and
  // so does a flypath whose OpenImageIO module is missing when the frames need it (waiting for
  // the preload here).
  if (writeFrames) {
    if (framesNeedOiio) image::oiioModule();
    if (pendingManifest.valid()) {
      manifest = pendingManifest.get();
      changes = checkManifest(folder, manifest, policy);  // refuses nothing (above)
    }
    writeManifest(folder, manifest, !changes.empty());
  }
  const render::ResolvedSettings& settings = renderer.settings();
  if (!options.quiet) {
    const render::RenderStats stats = renderer.stats();
    // The patches' tessellation says on how many threads it ran (at most --threads).
    int tessellationThreads = 0;
    for (const scene::SceneObject& object : scene.objects)
      tessellationThreads = std::max(tessellationThreads, object.tessellationThreads);
    const std::string tessellated =
        tessellationThreads > 0
            ? fmt::format(", patches tessellated on {} thread{}", tessellationThreads,
                          tessellationThreads == 1 ? "" : "s")
            : std::string();
    std::fprintf(stderr,
                 "scene: %zu triangles, %zu spheres, built in %.2f s%s; start-up %.3f s (loading "
                 "%.3f s, BVH %.3f s); rendering %zu frames (%d skipped) at %dx%d, %d spp, %d "
                 "bounces, %d threads\n",
                 stats.triangles, stats.spheres, stats.sceneBuildSeconds, tessellated.c_str(),
                 readySeconds, loadSeconds, stats.sceneBuildSeconds, todo.size(), skipped,
                 settings.width, settings.height, settings.samplesPerPixel, settings.maxBounces,
                 settings.threads);
  }

  // One exposure for every frame of the sequence (nothing to meter when nothing is rendered).
  writeOptions.toneMap.exposureStops =
      todo.empty() ? exposure.stops
                   : chooseExposure(exposure, renderer, sampled, description.render, options.quiet);
  // ffmpeg starts once the scene built and the exposure is known, writing a temporary file
  // beside the video that is renamed into place only when every frame is encoded
  // (image/video_writer.h). Its frames are tone-mapped as PNG frames are.
  std::optional<image::VideoWriter> videoWriter;
  if (video) {
    videoOptions.toneMap = writeOptions.toneMap;
    image::removeStaleVideoFiles(options.output);
    videoWriter.emplace(options.output, videoOptions);
  }

  image::AsyncImageWriter writer;
  FrameProgress progress(tilesDone, renderer.tileCount(),
                         options.quiet || !(options.progressEvery > 0.0),
                         std::chrono::milliseconds(std::int64_t(options.progressEvery * 1000.0)));
  const auto renderStart = Clock::now();
  std::uint64_t rays = 0;
  std::optional<int> abandoned;  // the frame a signal stopped
  size_t done = 0;
  for (size_t k = 0; k < todo.size(); ++k) {
    const path::CameraFrame& camera = sampled.frames[static_cast<size_t>(todo[k])];
    if (StopSignals::stopRequested()) break;
    render::Film film;
    film.rgba = writer.reusablePixels();  // a frame already written, overwritten whole
    progress.begin(camera.frame);
    try {
      // With render.shutter the exact cameras of the path across the shutter interval.
      renderer.renderFrame(pathCameras.shutterCameras(camera.frame, description.render.shutter,
                                                      render::kShutterInstants),
                           camera.frame, film);
    } catch (const render::RenderCancelled&) {
      progress.end();
      abandoned = camera.frame;
      break;
    }
    progress.end();
    ++done;
    rays += renderer.stats().rays.total();
    image::ImageWriteJob job;
    job.path = pattern.fileName(camera.frame);
    job.film.width = film.width;
    job.film.height = film.height;
    if (aovsInFrame) addAovChannels(film, aovOutputs, job.film);
    job.film.pixels = std::move(film.rgba);
    job.options = writeOptions;
    job.metadata.worldFromCamera = path::worldFromCamera(camera);
    job.metadata.fovYDegrees = camera.fovYDegrees;
    job.metadata.frame = camera.frame;
    job.metadata.timeSeconds = camera.timeSeconds;
    job.metadata.samplesPerPixel = settings.samplesPerPixel;
    job.metadata.seed = settings.seed;
    job.metadata.version = FLYPATH_VERSION;
    job.metadata.exposureStops = writeOptions.toneMap.exposureStops;
    job.metadata.exposureMetered = exposure.metered;
    // AOVs the frame's format cannot hold: an EXR file each, with the frame's metadata.
    std::vector<image::ImageWriteJob> aovJobs;
    if (!aovsInFrame)
      for (const AovOutput* aov : aovOutputs) {
        image::ImageWriteJob aovJob;
        aovJob.path = aovFileName(job.path, aov->name);
        aovJob.film.width = film.width;
        aovJob.film.height = film.height;
        addAovChannels(film, {aov}, aovJob.film);
        aovJob.options = writeOptions;
        aovJob.metadata = job.metadata;
        aovJobs.push_back(std::move(aovJob));
      }
    if (videoWriter) {
      try {
        videoWriter->addFrame(job.film);
      } catch (const IoError&) {
        // ffmpeg may have had the same signal (a scheduler signals every process of a job):
        // then this is an interruption, not a failure.
        if (!StopSignals::stopRequested()) throw;
        abandoned = camera.frame;
        --done;
        break;
      }
    }
    if (writeFrames) {
      writer.submit(std::move(job));
      for (image::ImageWriteJob& aovJob : aovJobs) writer.submit(std::move(aovJob));
    }
    if (!options.quiet) {
      const double elapsed = std::chrono::duration<double>(Clock::now() - renderStart).count();
      const double eta = elapsed / double(k + 1) * double(todo.size() - k - 1);
      std::fprintf(stderr, "frame %d: %zu of %zu (%.0f%%), %.1f Mrays/s, elapsed %s, ETA %s\n",
                   camera.frame, k + 1, todo.size(), 100.0 * double(k + 1) / double(todo.size()),
                   rays / elapsed * 1e-6, formatDuration(elapsed).c_str(),
                   formatDuration(eta).c_str());
    }
  }
  writer.finish();
  if (StopSignals::stopRequested() && video) {
    // Interrupted: ffmpeg is stopped and its temporary file removed (~VideoWriter), so
    // nothing is left under the video's name; a video cannot be resumed, the frames kept
    // with --keep-frames can.
    videoWriter.reset();
    const int signal = StopSignals::signal();
    const std::string kept =
        writeFrames ? fmt::format(
                          "; {} frames kept in {} (whole; render the rest there with "
                          "-o {} --resume, then encode them)",
                          done, folder.empty() ? "." : folder.string(), pattern.pattern())
                    : std::string();
    throw Interrupted(
        signal,
        fmt::format("interrupted by {}: the video {} was abandoned after {} of {} frames{}, "
                    "nothing was written under its name{}; a video is encoded in one "
                    "run: run the same command again to write it",
                    signalName(signal), options.output, done, todo.size(),
                    abandoned ? fmt::format(" (frame {} abandoned)", *abandoned) : std::string(),
                    kept));
  }
  if (videoWriter) videoWriter->finish();
  if (StopSignals::stopRequested()) {
    // Interrupted: what was finished is on disk, whole; say what is left and how to go on.
    const int signal = StopSignals::signal();
    const std::string summary = fmt::format(
        "interrupted by {}: {} of {} frames written ({} skipped as done before){}; {} left: "
        "run the same command with --resume to finish them",
        signalName(signal), done, todo.size(), skipped,
        abandoned ? fmt::format(", frame {} abandoned", *abandoned) : std::string(),
        todo.size() - done);
    throw Interrupted(signal, summary);
  }
  const double renderSeconds = std::chrono::duration<double>(Clock::now() - renderStart).count();
  const double totalSeconds = std::chrono::duration<double>(Clock::now() - start).count();
  if (!options.quiet)
    std::fprintf(stderr,
                 "rendered %zu frames (%d skipped) in %s: %.0f ms per frame, %.1f Mrays/s; "
                 "%s in all; %s %s\n",
                 todo.size(), skipped, formatDuration(renderSeconds).c_str(),
                 todo.empty() ? 0.0 : 1000.0 * renderSeconds / double(todo.size()),
                 renderSeconds > 0 ? rays / renderSeconds * 1e-6 : 0.0,
                 formatDuration(totalSeconds).c_str(), video ? "video" : "frames in",
                 video ? options.output.c_str()
                       : std::filesystem::path(options.output).parent_path().string().c_str());
  const render::RenderStats stats = renderer.stats();
  if (!options.quiet && stats.textures > 0 && stats.textureTileRequests > 0)
    std::fprintf(
        stderr, "textures: %d files, tile cache hit rate %.2f%% of %llu requests, %.1f MB\n",
        stats.textures,
        100.0 * (1.0 - double(stats.textureTilesCreated) / double(stats.textureTileRequests)),
        static_cast<unsigned long long>(stats.textureTileRequests),
        double(stats.textureCacheBytes) / (1024.0 * 1024.0));
}

}  // namespace

void registerRenderCommand(CLI::App& app) {
  auto options = std::make_shared<RenderCommandOptions>();
  CLI::App* command = app.add_subcommand(
      "render",
      "Render the frames of a camera path through a scene with Embree and write them; the\n"
      "format follows the extension (.exr linear half float with the camera in the header,\n"
      "through OpenEXR; .png, .jpg, .tif tone-mapped sRGB, through OpenImageIO). Frame numbers\n"
      "are those of 'flypath sample'. -o flythrough.mp4|.mov|.webm writes a video through\n"
      "ffmpeg instead (H.264 or VP9, yuv420p, at the path's fps; the frames are piped, not\n"
      "kept on disk).");
  command->add_option("scene", options->sceneFile, "Scene file (scenes/*.yaml)")->required();
  command->add_option("path", options->pathFile, "Camera path file (paths/*.yaml)")->required();
  command
      ->add_option("-o,--output", options->output,
                   "Frame file pattern: a run of # (zero-padded frame number) or %04d, e.g. "
                   "out/frame_####.exr; a single frame (--frames 40) may be a plain name, "
                   "still.png; or a video: out/flythrough.mp4, .mov, .webm. Missing folders "
                   "are created")
      ->required();
  command->add_option("--frames", options->frames,
                      "Frames to render: numbers, ranges and steps, e.g. 0-240, 0-240x4, "
                      "5,10,20-30; default: all");
  command->add_option("--shard", options->shard,
                      "K/N: render the K-th of N interleaved parts of the frames (frame i of the "
                      "list goes to part i mod N + 1), so N machines split a sequence; 'auto' "
                      "reads it from Slurm, a Kubernetes indexed Job or GNU parallel");
  command
      ->add_option("--shard-count", options->shardCount,
                   "With --shard auto: the number of tasks, where the farm does not say it "
                   "(Kubernetes indexed Jobs, GNU parallel; or FLYPATH_SHARD_COUNT)")
      ->check(wholeNumber(1, 1'000'000));
  command->add_flag("--resume", options->resume,
                    "Skip frames whose file is complete and readable (refused when the folder's "
                    ".flypath-manifest.json records other settings; not for videos)");
  command->add_flag("--resume-anyway", options->resumeAnyway,
                    "--resume even when the folder's frames were rendered with other settings");
  command
      ->add_option("--isa", options->isa,
                   "Force Embree's kernels: sse4.2, avx2 or avx512 (default: the best the CPU "
                   "has); for farms of mixed machines, see README")
      ->check(CLI::IsMember({"sse4.2", "avx2", "avx512"}));
  command
      ->add_option("--plan", options->plan,
                   "Print the frame split for N shards and each shard's estimated time from a "
                   "short probe render, then exit (renders nothing to the output)")
      ->check(wholeNumber(1, 1'000'000));
  command->add_flag("--overwrite", options->overwrite, "Render and replace existing frame files");
  command->add_option("--size", options->size, "Image size WIDTHxHEIGHT (default: the scene's)");
  command->add_option("--spp", options->spp, "Samples per pixel (default: the scene's)")
      ->check(wholeNumber(1, parse::kMaxSamplesPerPixel));
  command
      ->add_option("--bounces", options->bounces,
                   "Maximum bounces (default: the scene's; 0 = direct light only)")
      ->check(wholeNumber(0, parse::kMaxBounces));
  command
      ->add_option("--threads", options->threads,
                   "Threads for all the work: reading and tessellating the scene, its BVH, the "
                   "frames (default 0: all cores)")
      ->check(wholeNumber(0, 1024));
  command->add_flag("--preview", options->preview,
                    "Fast low-quality pass: a quarter of the size, 1 spp, 1 bounce");
  command->add_flag("--no-alpha", options->noAlpha, "Write no alpha channel");
  command->add_option("--exposure", options->exposure,
                      "Exposure of PNG, JPEG and TIFF frames: auto (one exposure for the whole "
                      "sequence, metered from a fast pass over 12 evenly spaced frames: the "
                      "median luminance to middle grey) or stops (+1 doubles); default: the "
                      "scene's render.exposure");
  command
      ->add_option("--progress-every", options->progressEvery,
                   "While a frame renders longer than this, a progress line every SECONDS (its "
                   "tiles done, elapsed, ETA); 0: only the line per frame")
      ->default_val(10.0)
      ->check(CLI::Range(0.0, 86400.0));
  command->add_option(
      "--exr-compression", options->exrCompression,
      "EXR compression: piz (default, lossless and fast), zip (lossless, smaller for "
      "noise-free frames), zips, none, dwaa:45 (lossy), ...");
  command
      ->add_option("--crf", options->crf,
                   "Videos: constant quality, lower is better (H.264 0-51, default 18; VP9 "
                   "0-63, default 31)")
      ->check(wholeNumber(0, 63));
  command->add_option("--keep-frames", options->keepFrames,
                      "Videos: also write the frames as DIR/frame_####.png");
  command
      ->add_option("--fps", options->fps,
                   "Videos: frames per second of the video (default: the path's fps; e.g. 8 "
                   "for every third frame of a 24 fps path in real time)")
      ->check(positiveNumber(1000));
  command->add_option("--aovs", options->aovs,
                      "Extra passes of the first hits, comma-separated: depth (EXR channel Z, "
                      "camera-space depth along the gaze), normal (N.X N.Y N.Z, world-space "
                      "shading normal), albedo (albedo.R albedo.G albedo.B, base colour). EXR "
                      "frames carry them as channels; other formats get f_0001.depth.exr, ... "
                      "beside each frame");
  command->add_flag("-q,--quiet", options->quiet, "No progress on stderr");
  command->callback([options] { runRender(*options); });
}

}  // namespace flypath::app
