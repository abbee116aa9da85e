// `flypath sky` and `flypath texture`: pictures flypath makes itself (image/procedural_images.h),
// so a scene needs nothing downloaded. The demo's sky and textures in scenes/ come from them.

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "app/command_support.h"
#include "app/commands.h"
#include "core/error.h"
#include "image/image_format.h"
#include "image/image_writer.h"
#include "image/procedural_images.h"

namespace flypath::app {

namespace {

// "r,g,b" with each in [lo, hi].
glm::dvec3 parseColour(const std::string& text, const std::string& option, double hi) {
  glm::dvec3 colour(0.0);
  char tail = 0;
  if (std::sscanf(text.c_str(), "%lf,%lf,%lf%c", &colour.x, &colour.y, &colour.z, &tail) != 3 ||
      !(colour.x >= 0 && colour.y >= 0 && colour.z >= 0 && colour.x <= hi && colour.y <= hi &&
        colour.z <= hi))
    throw Error(SourceLoc{option, 0, 0},
                "'" + text + "' is not a colour; give three numbers from 0 to " +
                    fmt::format("{:g}", hi) + " separated by commas, e.g. 0.2,0.4,0.8");
  return colour;
}

void write(const std::string& output, const image::FloatImage& picture, bool linearFile,
           bool quiet) {
  prepareOutputFolders({output}, quiet);
  image::ImageWriteOptions options;
  options.alpha = false;
  // Exact values: no tone curve (an albedo of 0.5 is stored as sRGB 0.5, decoded back to it).
  options.toneMap.curve = image::ToneCurve::Clamp;
  if (linearFile) options.exrCompression = "zip";
  image::writeImage(output, picture, options, image::FrameMetadata{});
}

struct SkyOptions {
  std::string output;
  int width = 1024;
  double elevation = 30.0;
  double azimuth = 135.0;
  double glow = 6.0;
  std::string zenith, horizon, ground;
  bool quiet = false;
};

void runSky(const SkyOptions& options) {
  if (image::imageFormatFromPath(options.output) != image::ImageFormat::Exr)
    throw Error(SourceLoc{options.output, 0, 0},
                "a sky is linear radiance: write it to an .exr file");
  image::SkySettings sky;
  sky.width = options.width;
  sky.sunElevationDegrees = options.elevation;
  sky.sunAzimuthDegrees = options.azimuth;
  sky.glow = options.glow;
  if (!options.zenith.empty()) sky.zenith = parseColour(options.zenith, "--zenith", 1e4);
  if (!options.horizon.empty()) sky.horizon = parseColour(options.horizon, "--horizon", 1e4);
  if (!options.ground.empty()) sky.ground = parseColour(options.ground, "--ground", 1e4);
  write(options.output, image::proceduralSky(sky), true, options.quiet);
  // The light shines away from the sun; components that are rounding noise print as 0.
  glm::dvec3 toward = -image::sunDirection(sky);
  for (int i = 0; i < 3; ++i)
    if (std::abs(toward[i]) < 1e-12) toward[i] = 0.0;
  if (!options.quiet)
    std::printf(
        "wrote %s (%dx%d): the sun's glow at elevation %g, azimuth %g degrees; light the scene "
        "with environment: {file: ...} and {type: sun, direction: [%.4g, %.4g, %.4g]}\n",
        options.output.c_str(), sky.width, sky.width / 2, sky.sunElevationDegrees,
        sky.sunAzimuthDegrees, toward.x, toward.y, toward.z);
}

struct TextureOptions {
  std::string pattern;
  std::string output;
  int size = 512;
  int cells = 8;
  std::string a = "0.8,0.8,0.8", b = "0.2,0.2,0.2";
  unsigned seed = 1;
  bool quiet = false;
};

void runTexture(const TextureOptions& options) {
  image::imageFormatFromPath(options.output);
  image::TextureSettings texture;
  texture.pattern = options.pattern == "grass"     ? image::TexturePattern::Grass
                    : options.pattern == "stripes" ? image::TexturePattern::Stripes
                                                   : image::TexturePattern::Checker;
  texture.size = options.size;
  texture.cells = options.cells;
  texture.a = parseColour(options.a, "--color-a", 1.0);
  texture.b = parseColour(options.b, "--color-b", 1.0);
  texture.seed = options.seed;
  write(options.output, image::proceduralTexture(texture),
        image::imageFormatFromPath(options.output) == image::ImageFormat::Exr, options.quiet);
  if (!options.quiet)
    std::printf("wrote %s (%dx%d, %s)\n", options.output.c_str(), texture.size, texture.size,
                options.pattern.c_str());
}

}  // namespace

void registerAssetCommands(CLI::App& app) {
  auto sky = std::make_shared<SkyOptions>();
  CLI::App* skyCommand = app.add_subcommand(
      "sky",
      "Write a procedural clear sky as an equirectangular EXR (z up, Blender's convention) for\n"
      "a scene's environment: a zenith-to-horizon gradient and the glow around the sun (no sun\n"
      "disc: give the scene a sun light in the direction printed).");
  skyCommand->add_option("-o,--output", sky->output, "The sky file (.exr)")->required();
  skyCommand->add_option("--width", sky->width, "Width in pixels (height: half of it)")
      ->check(wholeNumber(8, 16384));
  skyCommand->add_option("--sun-elevation", sky->elevation, "Degrees above the horizon (30)")
      ->check(CLI::Range(-90.0, 90.0));
  skyCommand->add_option("--sun-azimuth", sky->azimuth, "Degrees from +x toward +y (135)")
      ->check(CLI::Range(-360.0, 360.0));
  skyCommand->add_option("--glow", sky->glow, "Radiance of the glow around the sun (6)")
      ->check(CLI::Range(0.0, 1e6));
  skyCommand->add_option("--zenith", sky->zenith, "Linear radiance straight up, r,g,b");
  skyCommand->add_option("--horizon", sky->horizon, "Linear radiance at the horizon, r,g,b");
  skyCommand->add_option("--ground", sky->ground, "Linear radiance below the horizon, r,g,b");
  skyCommand->add_flag("-q,--quiet", sky->quiet, "Print nothing");
  skyCommand->callback([sky] { runSky(*sky); });

  auto texture = std::make_shared<TextureOptions>();
  CLI::App* textureCommand = app.add_subcommand(
      "texture",
      "Write a tileable procedural colour texture (PNG, TIFF: sRGB 8-bit; EXR: linear) for\n"
      "scene materials' color: {texture: file}.");
  textureCommand
      ->add_option("pattern", texture->pattern, "checker, grass (fractal noise) or stripes")
      ->required()
      ->check(CLI::IsMember({"checker", "grass", "stripes"}));
  textureCommand->add_option("-o,--output", texture->output, "The texture file")->required();
  textureCommand->add_option("--size", texture->size, "Pixels a side (512)")
      ->check(wholeNumber(1, 16384));
  textureCommand
      ->add_option("--cells", texture->cells,
                   "Checker squares or stripes a side, or the noise's coarsest scale (8)")
      ->check(wholeNumber(1, 4096));
  textureCommand->add_option("--color-a", texture->a, "Linear albedo r,g,b, 0 ... 1");
  textureCommand->add_option("--color-b", texture->b, "Linear albedo r,g,b, 0 ... 1");
  textureCommand->add_option("--seed", texture->seed, "The noise's seed (1)");
  textureCommand->add_flag("-q,--quiet", texture->quiet, "Print nothing");
  textureCommand->callback([texture] { runTexture(*texture); });
}

}  // namespace flypath::app
