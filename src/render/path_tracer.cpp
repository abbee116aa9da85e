#include "render/path_tracer.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include "render/sampler.h"
#include "render/sampling_warps.h"
#include "render/surface_textures.h"
#include "render/triangle_hit.h"
#include "spline/finite.h"

namespace flypath::render {

namespace {

constexpr float kInfinity = std::numeric_limits<float>::infinity();
// Ray origins move off the surface by this fraction of the hit point's coordinates plus its
// distance (which bound the float rounding of the hit point, a few ulp, ~1e-7 of them): well
// above that error and well below any feature worth rendering.
constexpr float kRelativeOffset = 1e-5f;
// Shadow rays toward a light point stop this fraction short of it, so that the light's own
// surface never occludes it.
constexpr float kShadowShortening = 1e-4f;

float maxAbs(const glm::vec3& v) {
  return std::max(std::abs(v.x), std::max(std::abs(v.y), std::abs(v.z)));
}

float maxComponent(const glm::vec3& v) {
  return std::max(v.x, std::max(v.y, v.z));
}

glm::vec3 readVec3(const float* p) {
  return glm::vec3(p[0], p[1], p[2]);
}

void setRay(RTCRay16& ray, int lane, const glm::vec3& origin, const glm::vec3& direction,
            float tfar) {
  ray.org_x[lane] = origin.x;
  ray.org_y[lane] = origin.y;
  ray.org_z[lane] = origin.z;
  ray.dir_x[lane] = direction.x;
  ray.dir_y[lane] = direction.y;
  ray.dir_z[lane] = direction.z;
  ray.tnear[lane] = 0.0f;  // origins are offset instead: tnear would fail at grazing angles
  ray.tfar[lane] = tfar;
  ray.time[lane] = 0.0f;
  ray.mask[lane] = 0xffffffffu;  // every geometry; Embree is built with ray masks
  ray.id[lane] = unsigned(lane);
  ray.flags[lane] = 0;
}

RTCIntersectContext makeContext(RTCIntersectContextFlags flags) {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = flags;
  return context;
}

// A hit point with its frame: geometric normal ng and shading normal ns both on the side the
// ray came from.
struct Surface {
  glm::vec3 position;
  glm::vec3 ng;
  glm::vec3 ns;
  float offset = 0.0f;  // how far ray origins move off it along ng
};

}  // namespace

PathTracer::PathTracer(const SceneContext& scene)
    : scene_(scene),
      textureThread_(scene.textures ? scene.textures->threadContext() : nullptr),
      paths_(kTileSize * kTileSize),
      sumRadiance_(kTileSize * kTileSize),
      sumCoverage_(kTileSize * kTileSize),
      minDepth_(kTileSize * kTileSize),
      sumNormal_(kTileSize * kTileSize),
      sumAlbedo_(kTileSize * kTileSize) {
  active_.reserve(kTileSize * kTileSize);
  continuing_.reserve(kTileSize * kTileSize);
  shadowRays_.reserve(std::size_t(kTileSize * kTileSize) *
                      (scene.lights->analyticLightCount() + 2));
}

void PathTracer::renderTile(const FrameContext& frame, int x0, int y0, int x1, int y1, Film& film,
                            TileStats& stats) {
  using Clock = std::chrono::steady_clock;
  std::fill(sumRadiance_.begin(), sumRadiance_.end(), glm::vec3(0.0f));
  std::fill(sumCoverage_.begin(), sumCoverage_.end(), 0.0f);
  const bool aovs = frame.aovs.any();
  if (aovs) {
    std::fill(minDepth_.begin(), minDepth_.end(), kInfinity);
    std::fill(sumNormal_.begin(), sumNormal_.end(), glm::dvec3(0.0));
    std::fill(sumAlbedo_.begin(), sumAlbedo_.end(), glm::dvec3(0.0));
  }
  rays_ = RayCounts{};

  // Phase times from a handful of clock reads per wave: cheap next to 256 paths' work.
  Clock::time_point last = Clock::now();
  const auto lap = [&](double& phase) {
    const Clock::time_point now = Clock::now();
    phase += std::chrono::duration<double>(now - last).count();
    last = now;
  };
  for (int sample = 0; sample < frame.samplesPerPixel; ++sample) {
    traceCameraRays(frame, sample, x0, y0, x1, y1);
    lap(stats.seconds.primary);
    for (int bounce = 0; !active_.empty(); ++bounce) {
      shadeVertices(frame, bounce);
      lap(stats.seconds.shading);
      // The shadow rays of camera-ray hits toward a sun are nearly parallel and start at
      // neighbouring points: tracing them as coherent packets measured ~10 % faster; those
      // of later bounces are scattered, and the coherent flag made them ~40 % slower.
      traceShadowRays(bounce == 0);
      lap(stats.seconds.shadow);
      active_.swap(continuing_);
      traceBounceRays();
      lap(stats.seconds.bounce);
    }
    // Each pixel adds its samples in sample order: the sum does not depend on scheduling.
    for (int i = 0; i < kTileSize * kTileSize; ++i) {
      const Path& path = paths_[i];
      if (!path.inside) continue;
      if (spline::isFinite(path.radiance))
        sumRadiance_[i] += path.radiance;
      else
        ++rays_.droppedSamples;  // a numerical accident must not spread as NaN
      sumCoverage_[i] += path.cameraHit || !frame.transparentBackground ? 1.0f : 0.0f;
      if (aovs && path.aovHit) {
        minDepth_[i] = std::min(minDepth_[i], path.aovDepth);
        sumNormal_[i] += glm::dvec3(path.aovNormal);
        sumAlbedo_[i] += glm::dvec3(path.aovAlbedo);
      }
    }
  }

  const float scale = 1.0f / float(frame.samplesPerPixel);
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const int i = (y - y0) * kTileSize + (x - x0);
      float* out = film.pixel(x, y);
      out[0] = sumRadiance_[i].x * scale;
      out[1] = sumRadiance_[i].y * scale;
      out[2] = sumRadiance_[i].z * scale;
      out[3] = sumCoverage_[i] * scale;
      if (!aovs) continue;
      const std::size_t p = std::size_t(y) * std::size_t(frame.width) + std::size_t(x);
      if (frame.aovs.depth) film.depth[p] = minDepth_[i];
      if (frame.aovs.normal) {
        const double length = glm::length(sumNormal_[i]);
        const glm::dvec3 n = length > 0.0 ? sumNormal_[i] / length : glm::dvec3(0.0);
        for (int c = 0; c < 3; ++c) film.normal[3 * p + c] = float(n[c]);
      }
      if (frame.aovs.albedo)
        for (int c = 0; c < 3; ++c)
          film.albedo[3 * p + c] = float(sumAlbedo_[i][c] / double(frame.samplesPerPixel));
    }
  lap(stats.seconds.shading);
  stats.rays += rays_;
}

void PathTracer::traceCameraRays(const FrameContext& frame, int sample, int x0, int y0, int x1,
                                 int y1) {
  // Coherent: the rays of a 4x4 pixel block leave one point in nearly one direction, so
  // Embree traverses the packet together.
  RTCIntersectContext context = makeContext(RTC_INTERSECT_CONTEXT_FLAG_COHERENT);
  alignas(64) RTCRayHit16 packet;
  alignas(64) int valid[16];
  const PinholeCamera::RayBasis& first = frame.cameras[0].pinhole;
  active_.clear();
  for (Path& path : paths_) path.inside = false;

  for (int by = y0; by < y1; by += 4)
    for (int bx = x0; bx < x1; bx += 4) {
      bool any = false;
      for (int lane = 0; lane < 16; ++lane) {
        const int x = bx + (lane & 3), y = by + (lane >> 2);
        valid[lane] = 0;
        packet.hit.geomID[lane] = RTC_INVALID_GEOMETRY_ID;
        packet.hit.instID[0][lane] = RTC_INVALID_GEOMETRY_ID;
        if (x >= x1 || y >= y1) {
          setRay(packet.ray, lane, first.origin, first.topLeft, 0.0f);
          continue;
        }
        Path& path = paths_[(y - y0) * kTileSize + (x - x0)];
        path.random =
            SampleStream(frame.frameKey, std::uint32_t(y) * std::uint32_t(frame.width) + x,
                         std::uint32_t(sample));
        float jx, jy;
        path.random.get2D(Dimension::PixelJitter, 0, 0, jx, jy);
        // The instant of the shutter (only drawn when it is open) and the point on the lens
        // (only when there is one): a closed shutter and a pinhole draw nothing more, so
        // their frames are those of the pinhole camera exactly.
        const LensCamera* camera = frame.cameras;
        if (frame.cameraCount > 1) {
          const float time = path.random.get1D(Dimension::ShutterTime, 0);
          camera += std::min(int(time * float(frame.cameraCount)), frame.cameraCount - 1);
        }
        const PinholeCamera::RayBasis& cam = camera->pinhole;
        path.origin = cam.origin;
        const glm::vec3 pinholeDirection =
            cam.topLeft + (float(x) + jx) * cam.stepX + (float(y) + jy) * cam.stepY;
        if (camera->pinholeOnly) {
          path.direction = glm::normalize(pinholeDirection);
        } else {
          // Thin lens: from a point on the lens disc to where the pinhole ray meets the plane
          // in focus (the pinhole direction's gaze component is 1).
          float lu, lv;
          path.random.get2D(Dimension::LensPosition, 0, 0, lu, lv);
          const glm::vec2 disc = sampleUniformDisk(lu, lv);
          const glm::vec3 offset = disc.x * camera->lensRight + disc.y * camera->lensUp;
          path.origin = cam.origin + offset;
          path.direction = glm::normalize(camera->focusDistance * pinholeDirection - offset);
        }
        path.throughput = glm::vec3(1.0f);
        path.radiance = glm::vec3(0.0f);
        path.bsdfPdf = 0.0f;
        path.travelled = 0.0f;
        path.inside = true;
        path.cameraGaze = camera->gaze;
        path.aovHit = false;
        setRay(packet.ray, lane, path.origin, path.direction, kInfinity);
        valid[lane] = -1;
        any = true;
      }
      if (!any) continue;
      rtcIntersect16(valid, scene_.scene, &context, &packet);
      for (int lane = 0; lane < 16; ++lane) {
        if (!valid[lane]) continue;
        const int x = bx + (lane & 3), y = by + (lane >> 2);
        const int index = (y - y0) * kTileSize + (x - x0);
        Path& path = paths_[index];
        path.geomID = packet.hit.geomID[lane];
        path.cameraHit = path.geomID != RTC_INVALID_GEOMETRY_ID;
        path.primID = packet.hit.primID[lane];
        path.t = packet.ray.tfar[lane];
        path.u = packet.hit.u[lane];
        path.v = packet.hit.v[lane];
        path.ng = glm::vec3(packet.hit.Ng_x[lane], packet.hit.Ng_y[lane], packet.hit.Ng_z[lane]);
        active_.push_back(index);
        ++rays_.primary;
      }
    }
}

void PathTracer::shadeVertices(const FrameContext& frame, int bounce) {
  const LightSampler& lights = *scene_.lights;
  const std::vector<ShadingMaterial>& materials = *scene_.materials;
  const bool continues = bounce < frame.maxBounces;
  const std::uint32_t b = std::uint32_t(bounce);
  shadowRays_.clear();
  continuing_.clear();
  ShadingMaterial textured;  // a textured material at one hit
  sampleEnvironment(bounce);
  recomputeTriangleHits();

  for (std::size_t k = 0; k < active_.size(); ++k) {
    const int index = active_[k];
    Path& path = paths_[index];
    if (path.geomID == RTC_INVALID_GEOMETRY_ID) {
      // Escaped: the environment or background and any sun disc in that direction (for a
      // camera ray, only on an opaque film).
      if (bounce > 0 || !frame.transparentBackground)
        path.radiance += path.throughput * (escapedRadiance(path.direction, path.bsdfPdf) +
                                            lights.sunRadiance(path.direction, path.bsdfPdf));
      continue;
    }
    const GeometryRecord& g = scene_.geometry->geometry(path.geomID);
    const ShadingMaterial* base = &materials[g.material];
    const glm::vec3 wo = -path.direction;

    // The hit point and its normals, both turned toward the viewer (two-sided surfaces).
    Surface s;
    glm::vec3 ng = path.ng;
    const float ngLength = glm::length(ng);
    if (!(ngLength > 0.0f)) continue;  // no orientation to shade with: treat as black
    ng /= ngLength;
    if (g.kind == GeometryKind::Sphere) {
      s.position = g.center + g.radius * ng;  // on the sphere, not just near it
      s.ns = ng;
      s.offset = kRelativeOffset * (maxAbs(g.center) + g.radius);
    } else {
      // From the ray rather than the barycentrics, which would read the vertex buffer again:
      // Embree's t is accurate to a few ulp of the distance and of the coordinates, which
      // the offset covers.
      s.position = path.origin + path.t * path.direction;
      s.offset = kRelativeOffset * (maxAbs(s.position) + path.t);
      s.ns = ng;
      if (g.normals) {
        const std::uint32_t* tri = g.indices + 3 * std::size_t(path.primID);
        const float w = 1.0f - path.u - path.v;
        const glm::vec3 n = w * readVec3(g.normals + 3 * std::size_t(tri[0])) +
                            path.u * readVec3(g.normals + 3 * std::size_t(tri[1])) +
                            path.v * readVec3(g.normals + 3 * std::size_t(tri[2]));
        const float length = glm::length(n);
        if (length > 1e-6f) s.ns = n / length;
      }
    }
    if (glm::dot(ng, wo) < 0.0f) ng = -ng;
    s.ng = ng;
    if (glm::dot(s.ns, ng) < 0.0f) s.ns = -s.ns;
    // An interpolated normal that faces away from the viewer has no meaningful hemisphere.
    if (glm::dot(s.ns, wo) <= 0.0f) s.ns = ng;
    if (base->textured() && g.uvs && scene_.textures) {
      // The ray cone's width at the hit (surface_textures.h: the footprint rule).
      const float cosine = std::max(std::abs(glm::dot(s.ng, path.direction)), 1e-3f);
      const float footprint = (path.travelled + path.t) * frame.pixelSpread / std::sqrt(cosine);
      textured = texturedMaterial(*scene_.textures, *base, g, path.primID, path.u, path.v,
                                  footprint, s.ng, s.ns, textureThread_.get());
      if (glm::dot(s.ns, wo) <= 0.0f) s.ns = ng;  // a normal map bent it away from the viewer
      base = &textured;
    }
    const ShadingMaterial& material = *base;
    if (bounce == 0 && frame.aovs.any()) {
      // The camera ray's first hit. Its depth along the gaze: the lens point lies in the
      // camera plane, so t times the direction's gaze component.
      path.aovHit = true;
      path.aovDepth = path.t * glm::dot(path.direction, path.cameraGaze);
      path.aovNormal = s.ns;
      path.aovAlbedo = material.color;
    }

    // Emission, weighted against the emitter sample of the previous vertex.
    if (material.emits) {
      float weight = 1.0f;
      if (path.bsdfPdf > 0.0f && g.emitterOffset >= 0) {
        const float lightPdf =
            lights.emitterPdf(g.emitterOffset + int(path.primID), path.origin, s.position, s.ng);
        weight = powerHeuristic(path.bsdfPdf, lightPdf);
      }
      path.radiance += weight * path.throughput * material.emission;
    }

    glm::vec3 t, bt;
    orthonormalBasis(s.ns, t, bt);
    const auto toLocal = [&](const glm::vec3& w) {
      return glm::vec3(glm::dot(w, t), glm::dot(w, bt), glm::dot(w, s.ns));
    };
    const Bsdf bsdf(material, toLocal(wo));
    if (bsdf.black()) continue;
    const glm::vec3 shadowOrigin = s.position + s.offset * s.ng;

    // Next-event estimation.
    const auto addLightSample = [&](const LightSample& light) {
      if (!(glm::dot(light.wi, s.ng) > 0.0f)) return;  // behind the surface
      float bsdfPdf;
      const glm::vec3 f = bsdf.evaluate(toLocal(light.wi), bsdfPdf);
      if (f.x <= 0.0f && f.y <= 0.0f && f.z <= 0.0f) return;
      const float weight =
          light.pdf > 0.0f && continues ? powerHeuristic(light.pdf, bsdfPdf) : 1.0f;
      const glm::vec3 contribution = weight * path.throughput * f * light.radianceOverPdf;
      if (contribution.x <= 0.0f && contribution.y <= 0.0f && contribution.z <= 0.0f) return;
      const float tfar = std::isinf(light.distance)
                             ? kInfinity
                             : light.distance * (1.0f - kShadowShortening) - s.offset;
      if (!(tfar > 0.0f)) return;
      shadowRays_.push_back(ShadowRay{shadowOrigin, light.wi, tfar, contribution, index});
    };
    const int analyticCount = lights.analyticLightCount();
    LightSample light;
    for (int l = 0; l < analyticCount; ++l) {
      float u, v;
      path.random.get2D(Dimension::LightPosition, b, std::uint32_t(l), u, v);
      if (lights.sampleAnalytic(l, s.position, u, v, light)) addLightSample(light);
    }
    if (lights.hasEmitters()) {
      float u, v;
      path.random.get2D(Dimension::LightPosition, b, std::uint32_t(analyticCount), u, v);
      const float choice = path.random.get1D(Dimension::EmitterChoice, b);
      if (lights.sampleEmitter(s.position, choice, u, v, light)) addLightSample(light);
    }
    if (environmentSampled_[k]) addLightSample(environmentSamples_[k]);

    // The next bounce.
    if (!continues) continue;
    float u1, u2;
    path.random.get2D(Dimension::BsdfDirection, b, 0, u1, u2);
    Bsdf::Sample next;
    if (!bsdf.sample(path.random.get1D(Dimension::LobeChoice, b), u1, u2, next)) continue;
    const glm::vec3 wi = next.wi.x * t + next.wi.y * bt + next.wi.z * s.ns;
    if (!(glm::dot(wi, s.ng) > 0.0f)) continue;  // the shading normal bent it under the surface
    path.throughput *= next.weight;
    if (bounce >= frame.russianRouletteStartBounce) {
      const float survival = std::min(1.0f, maxComponent(path.throughput));
      if (survival < 1.0f) {
        if (!(path.random.get1D(Dimension::Roulette, b) < survival)) continue;
        path.throughput /= survival;
      }
    }
    if (!(maxComponent(path.throughput) > 0.0f)) continue;
    path.travelled += path.t;
    path.origin = shadowOrigin;
    path.direction = glm::normalize(wi);
    path.bsdfPdf = next.pdf;
    continuing_.push_back(index);
  }
}

void PathTracer::recomputeTriangleHits() {
  // A loop of its own, with nothing else in between: each hit reads the index and vertex
  // buffers (megabytes, wherever the rays happened to land) independently of the others, so
  // the processor overlaps their cache misses; the vertex normals shading reads next are
  // prefetched the same way.
  for (const int index : active_) {
    Path& path = paths_[index];
    if (path.geomID == RTC_INVALID_GEOMETRY_ID) continue;
    const GeometryRecord& g = scene_.geometry->geometry(path.geomID);
    if (g.kind != GeometryKind::Triangles) continue;
    // The same hit on every Embree kernel (render/triangle_hit.h).
    TriangleHit hit;
    if (intersectTriangle(g.positions, g.indices, path.primID, path.origin, path.direction, hit)) {
      path.t = hit.t;
      path.u = hit.u;
      path.v = hit.v;
      path.ng = hit.ng;
    }
    if (g.normals) {
      const std::uint32_t* tri = g.indices + 3 * std::size_t(path.primID);
      for (int k = 0; k < 3; ++k) __builtin_prefetch(g.normals + 3 * std::size_t(tri[k]));
    }
  }
}

void PathTracer::sampleEnvironment(int bounce) {
  environmentSampled_.assign(active_.size(), 0);
  if (!scene_.environment || !scene_.environment->sampled()) return;
  environmentSamples_.resize(active_.size());
  // One independent lookup per path, with nothing else in between, so that the processor
  // overlaps their cache misses (a map's CDFs and texels are megabytes, read at random).
  for (std::size_t k = 0; k < active_.size(); ++k) {
    const Path& path = paths_[active_[k]];
    if (path.geomID == RTC_INVALID_GEOMETRY_ID) continue;
    float u, v;
    path.random.get2D(Dimension::EnvironmentDirection, std::uint32_t(bounce), 0, u, v);
    environmentSampled_[k] = scene_.environment->sample(u, v, environmentSamples_[k]);
  }
}

glm::vec3 PathTracer::escapedRadiance(const glm::vec3& direction, float bsdfPdf) const {
  const EnvironmentLight* environment = scene_.environment;
  if (!environment || !environment->present()) return scene_.background;
  // Weighted against the environment sample of the vertex the ray left (camera rays: 1).
  if (bsdfPdf > 0.0f && environment->sampled()) {
    float lightPdf;
    const glm::vec3 radiance = environment->radiance(direction, lightPdf);
    return powerHeuristic(bsdfPdf, lightPdf) * radiance;
  }
  return environment->radiance(direction);
}

void PathTracer::traceShadowRays(bool coherent) {
  RTCIntersectContext context = makeContext(coherent ? RTC_INTERSECT_CONTEXT_FLAG_COHERENT
                                                     : RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT);
  alignas(64) RTCRay16 packet;
  alignas(64) int valid[16];
  const std::size_t count = shadowRays_.size();
  for (std::size_t first = 0; first < count; first += 16) {
    const int lanes = int(std::min<std::size_t>(16, count - first));
    for (int lane = 0; lane < 16; ++lane) {
      if (lane < lanes) {
        const ShadowRay& r = shadowRays_[first + lane];
        setRay(packet, lane, r.origin, r.direction, r.tfar);
        valid[lane] = -1;
      } else {
        setRay(packet, lane, glm::vec3(0.0f), glm::vec3(0.0f, 0.0f, 1.0f), 0.0f);
        valid[lane] = 0;
      }
    }
    rtcOccluded16(valid, scene_.scene, &context, &packet);
    // Embree sets tfar to -inf for occluded rays.
    for (int lane = 0; lane < lanes; ++lane) {
      const ShadowRay& r = shadowRays_[first + lane];
      if (packet.tfar[lane] >= 0.0f) paths_[r.path].radiance += r.contribution;
    }
  }
  rays_.shadow += count;
}

void PathTracer::traceBounceRays() {
  RTCIntersectContext context = makeContext(RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT);
  alignas(64) RTCRayHit16 packet;
  alignas(64) int valid[16];
  const std::size_t count = active_.size();
  for (std::size_t first = 0; first < count; first += 16) {
    const int lanes = int(std::min<std::size_t>(16, count - first));
    for (int lane = 0; lane < 16; ++lane) {
      packet.hit.geomID[lane] = RTC_INVALID_GEOMETRY_ID;
      packet.hit.instID[0][lane] = RTC_INVALID_GEOMETRY_ID;
      if (lane < lanes) {
        const Path& path = paths_[active_[first + lane]];
        setRay(packet.ray, lane, path.origin, path.direction, kInfinity);
        valid[lane] = -1;
      } else {
        setRay(packet.ray, lane, glm::vec3(0.0f), glm::vec3(0.0f, 0.0f, 1.0f), 0.0f);
        valid[lane] = 0;
      }
    }
    rtcIntersect16(valid, scene_.scene, &context, &packet);
    for (int lane = 0; lane < lanes; ++lane) {
      Path& path = paths_[active_[first + lane]];
      path.geomID = packet.hit.geomID[lane];
      path.primID = packet.hit.primID[lane];
      path.t = packet.ray.tfar[lane];
      path.u = packet.hit.u[lane];
      path.v = packet.hit.v[lane];
      path.ng = glm::vec3(packet.hit.Ng_x[lane], packet.hit.Ng_y[lane], packet.hit.Ng_z[lane]);
    }
  }
  rays_.bounce += count;
}

}  // namespace flypath::render
