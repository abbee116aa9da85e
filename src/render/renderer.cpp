#include "render/renderer.h"

#include <chrono>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <tbb/task_arena.h>

#include "core/error.h"
#include "render/embree_device.h"
#include "render/embree_scene.h"
#include "render/environment_light.h"
#include "render/frame_renderer.h"
#include "render/lens_camera.h"
#include "render/light_sampling.h"
#include "render/material_bsdf.h"
#include "render/path_tracer.h"
#include "render/pinhole_camera.h"
#include "render/sampler.h"
#include "render/surface_textures.h"

namespace flypath::render {

using Clock = std::chrono::steady_clock;

namespace {

// The shading material of `material` with its textures opened in `textures`.
ShadingMaterial texturedShadingMaterial(const scene::Material& material, const std::string& file,
                                        image::TextureCache& textures) {
  ShadingMaterial m = makeShadingMaterial(material, file);
  const auto open = [&](const std::string& path, const char* what, bool linear) {
    return path.empty() ? -1
                        : textures.open(path, SourceLoc{file, 0, 0},
                                        "material '" + material.name + "': the " + what, linear);
  };
  m.colorTexture = open(material.colorTexture, "texture", false);
  m.metallicRoughnessTexture =
      open(material.metallicRoughnessTexture, "metallic-roughness texture", true);
  m.emissionTexture = open(material.emissionTexture, "emission texture", false);
  m.normalTexture = open(material.normalTexture, "normal map", true);
  m.colorUv = uvMap(material.colorTransform);
  m.metallicRoughnessUv = uvMap(material.metallicRoughnessTransform);
  m.emissionUv = uvMap(material.emissionTransform);
  m.normalUv = uvMap(material.normalTransform);
  return m;
}

}  // namespace

// Declared in the order of construction; destroyed in reverse, so the per-thread tracers go
// before the scene they trace and the scene before its device.
struct Renderer::Impl {
  // `release`: the same scene, whose meshes may be freed once uploaded, or null.
  Impl(const scene::Scene& scene, const RenderOptions& options, scene::Scene* release)
      : options(options),
        settings(resolveSettings(scene.render, options)),
        arena(settings.threads),
        device(options.isa) {
    materials.reserve(scene.materials.size());
    for (const scene::Material& material : scene.materials)
      materials.push_back(texturedShadingMaterial(material, scene.file, textures));

    const Clock::time_point start = Clock::now();
    // Inside the arena, so that Embree's TBB-parallel build uses the requested threads.
    arena.execute([&] {
      const auto uploaded = [release](std::size_t object) {
        release->objects[object].mesh = geometry::TriangleMesh();
      };
      embreeScene = std::make_unique<EmbreeScene>(
          device, scene, options.exactSpheres, &materials, &textures,
          release ? std::function<void(std::size_t)>(uploaded) : nullptr);
    });
    stats.sceneBuildSeconds = std::chrono::duration<double>(Clock::now() - start).count();
    lights = std::make_unique<LightSampler>(scene, *embreeScene, materials);
    environment = EnvironmentLight(scene.environment, options.sampleEnvironment);

    context.scene = embreeScene->handle();
    context.geometry = embreeScene.get();
    context.materials = &materials;
    context.lights = lights.get();
    context.environment = &environment;
    context.textures = textures.textureCount() > 0 ? &textures : nullptr;
    context.background = glm::vec3(scene.render.background);
    frames = std::make_unique<FrameRenderer>(context, arena);

    stats.triangles = embreeScene->triangleCount();
    stats.spheres = embreeScene->sphereCount();
    stats.emissivePrimitives = lights->emitterCount();
    stats.threads = settings.threads;
  }

  RenderOptions options;
  ResolvedSettings settings;
  tbb::task_arena arena;
  image::TextureCache textures;
  EmbreeDevice device;
  std::vector<ShadingMaterial> materials;
  std::unique_ptr<EmbreeScene> embreeScene;
  std::unique_ptr<LightSampler> lights;
  EnvironmentLight environment;
  SceneContext context;
  std::unique_ptr<FrameRenderer> frames;
  RenderStats stats;
};

Renderer::Renderer(const scene::Scene& scene, const RenderOptions& options)
    : impl_(std::make_unique<Impl>(scene, options, nullptr)) {}

Renderer::Renderer(scene::Scene& scene, const RenderOptions& options, ReleaseMeshes)
    : impl_(std::make_unique<Impl>(scene, options, &scene)) {}

Renderer::~Renderer() = default;
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;

int Renderer::tileCount() const {
  return FrameRenderer::tileCount(impl_->settings.width, impl_->settings.height);
}

const ResolvedSettings& Renderer::settings() const {
  return impl_->settings;
}

RenderStats Renderer::stats() const {
  RenderStats stats = impl_->stats;
  stats.embreeBytes = impl_->device.bytesInUse();
  stats.embreePeakBytes = impl_->device.peakBytes();
  stats.textures = impl_->textures.textureCount();
  if (stats.textures > 0) {
    const image::TextureCache::Stats textures = impl_->textures.stats();
    stats.textureTileRequests = textures.lookups;
    stats.textureTilesCreated = textures.tilesCreated;
    stats.textureCacheBytes = textures.memoryBytes;
  }
  return stats;
}

Film Renderer::renderFrame(const path::CameraFrame& camera, double fovYDegrees, int frameNumber) {
  Film film;
  renderFrame(camera, fovYDegrees, frameNumber, film);
  return film;
}

void Renderer::renderFrame(const path::CameraFrame& camera, double fovYDegrees, int frameNumber,
                           Film& film) {
  renderFrame(camera, fovYDegrees, frameNumber, film, FrameOverrides{});
}

void Renderer::renderFrame(const path::CameraFrame& camera, double fovYDegrees, int frameNumber,
                           Film& film, const FrameOverrides& overrides) {
  path::CameraFrame withFov = camera;
  withFov.fovYDegrees = fovYDegrees;
  renderFrame(std::vector<path::CameraFrame>{withFov}, frameNumber, film, overrides);
}

void Renderer::renderFrame(const std::vector<path::CameraFrame>& shutter, int frameNumber,
                           Film& film, const FrameOverrides& overrides) {
  Impl& impl = *impl_;
  const ResolvedSettings s = applyOverrides(impl.settings, overrides);
  if (frameNumber < 0)
    throw Error(SourceLoc{"render", 0, 0},
                "the frame number is " + std::to_string(frameNumber) + "; it must be >= 0");
  if (shutter.empty()) throw Error(SourceLoc{"render", 0, 0}, "a frame needs at least one camera");
  std::vector<LensCamera> cameras;
  cameras.reserve(shutter.size());
  for (const path::CameraFrame& camera : shutter)
    cameras.push_back(makeLensCamera(camera, camera.fovYDegrees, s.width, s.height));
  // A film of the right size is rendered into as it is (every pixel is written), e.g. the
  // buffer of a frame already written (image::AsyncImageWriter::reusablePixels).
  if (film.rgba.size() == 4 * std::size_t(s.width) * std::size_t(s.height)) {
    film.width = s.width;
    film.height = s.height;
  } else {
    film = Film(s.width, s.height);
  }
  const std::size_t pixels = std::size_t(s.width) * std::size_t(s.height);
  const Aovs& aovs = impl.options.aovs;
  film.depth.assign(aovs.depth ? pixels : 0, 0.0f);
  film.normal.assign(aovs.normal ? 3 * pixels : 0, 0.0f);
  film.albedo.assign(aovs.albedo ? 3 * pixels : 0, 0.0f);

  // The middle instant (the frame's own time) sets the texture footprints' pixel angle.
  const double fovYDegrees = shutter[shutter.size() / 2].fovYDegrees;
  FrameContext frame;
  frame.cameras = cameras.data();
  frame.cameraCount = int(cameras.size());
  frame.width = s.width;
  frame.height = s.height;
  frame.samplesPerPixel = s.samplesPerPixel;
  frame.maxBounces = s.maxBounces;
  frame.russianRouletteStartBounce = impl.options.russianRouletteStartBounce;
  frame.transparentBackground = impl.options.transparentBackground;
  frame.aovs = aovs;
  frame.pixelSpread =
      float(2.0 * std::tan(0.5 * fovYDegrees * std::numbers::pi / 180.0) / double(s.height));
  frame.frameKey = SampleStream::frameKey(
      s.seed, s.seedMode == SeedMode::Animated ? std::uint32_t(frameNumber) : 0u);

  const Clock::time_point start = Clock::now();
  const TileStats tiles =
      impl.frames->render(frame, film, impl.options.cancel, impl.options.tilesDone);
  impl.device.throwIfError("rendering a frame");
  if (impl.options.cancel && impl.options.cancel->load()) throw RenderCancelled();

  RenderStats& stats = impl.stats;
  stats.frameSeconds = std::chrono::duration<double>(Clock::now() - start).count();
  stats.threadSeconds = tiles.seconds;
  stats.rays = tiles.rays;
  ++stats.frames;
  stats.totalFrameSeconds += stats.frameSeconds;
  stats.totalRays += tiles.rays;
}

}  // namespace flypath::render
