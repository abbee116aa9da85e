// The renderer's speed on the embree-limit probe's scene (about 1 M triangles, exported by the
// probe as OBJ) with the probe's camera, for comparison with the raw Embree rates the probe
// measured in the same session:
//
//   probe=$(/work/shared/tools/embree-limit/build.sh)
//   $probe --threads 2 --skip-build --obj /tmp/limit-scene.obj > /tmp/probe.txt
//   render_benchmark --obj=/tmp/limit-scene.obj --probe=/tmp/probe.txt
//
// Benchmarks (median of repetitions, real time):
//   direct/720p       1280x720, 1 spp, max_bounces 0 (camera rays + sun shadow rays)
//   path/720p         1280x720, 16 spp, max_bounces 4
//   build/1M          Renderer construction: buffers and BVH
//   direct/{0.1M,4M}  the scene coarsened (terrain grid / 3, coarse spheres) or split 1-to-4
//   direct/{1080p,2160p}
//   versus-reference/720p  direct/720p alternated frame by frame with the probe's own frame
//                     kernel rebuilt here on the same scene (see ReferenceFrame)
// Counters: ms per frame, primary Mrays/s (camera rays over the camera-ray phase's share of
// the frame; "eff" over the whole frame), all rays, peak RSS, Embree's peak bytes, and
// foreign_cores, the CPU other processes used meanwhile (the machine is shared: treat
// figures with foreign_cores well above 0 as noisy). With --probe, a summary of the ratios to
// the probe's coherent packet and stream rates and its primary+shadow frame follows.
//
// Flags (before Google Benchmark's own): --obj=FILE (default /tmp/limit-scene.obj),
// --probe=FILE, --threads=N (default 2, as the probe), --quick (fewer repetitions),
// --max-wait=SECONDS (for a quiet machine before each repetition; default 120),
// --ppm=PREFIX (write each benchmark's last frame to PREFIX<name>.ppm, '/' replaced by '_').

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <sys/resource.h>
#include <unistd.h>
#include <unordered_map>
#include <vector>

#include <benchmark/benchmark.h>
#include <embree3/rtcore.h>
#include <glm/geometric.hpp>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "render/renderer.h"
#include "scene/scene.h"

namespace {

using namespace flypath;

// --- A tiny OBJ reader: objects, usemtl, v, f (polygons fanned) ------------------------------

struct ObjScene {
  scene::Scene scene;
  double seconds = 0.0;
};

const char* skipSpace(const char* p, const char* end) {
  while (p < end && (*p == ' ' || *p == '\t')) ++p;
  return p;
}

double parseDouble(const char*& p, const char* end) {
  p = skipSpace(p, end);
  double value = 0.0;
  const auto result = std::from_chars(p, end, value);
  p = result.ptr;
  return value;
}

std::map<std::string, glm::dvec3> readMtl(const std::string& path) {
  std::map<std::string, glm::dvec3> colors;
  std::ifstream in(path);
  std::string line, current;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (key == "newmtl") words >> current;
    if (key == "Kd") {
      glm::dvec3 kd;
      words >> kd.x >> kd.y >> kd.z;
      colors[current] = kd;
    }
  }
  return colors;
}

ObjScene readObj(const std::string& path) {
  const auto start = std::chrono::steady_clock::now();
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::fprintf(stderr, "render_benchmark: cannot read %s (export it with the probe's --obj)\n",
                 path.c_str());
    std::exit(2);
  }
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::map<std::string, glm::dvec3> colors;
  std::map<std::string, int> materialIndex;
  ObjScene result;
  scene::Scene& scene = result.scene;
  scene.file = path;
  std::vector<glm::dvec3> positions;  // OBJ indices are global
  scene::SceneObject* object = nullptr;
  std::unordered_map<std::uint32_t, std::uint32_t> local;  // global -> object vertex index
  int material = 0;

  const auto materialFor = [&](const std::string& name) {
    const auto it = materialIndex.find(name);
    if (it != materialIndex.end()) return it->second;
    scene::Material m;
    m.name = name;
    m.color = colors.count(name) ? colors[name] : glm::dvec3(0.8);
    m.roughness = 1.0;  // matte, like the probe's shading
    scene.materials.push_back(m);
    return materialIndex[name] = int(scene.materials.size() - 1);
  };
  const auto newObject = [&](const std::string& name) {
    scene.objects.emplace_back();
    object = &scene.objects.back();
    object->name = name;
    object->material = material;
    local.clear();
  };

  const char* p = text.data();
  const char* end = p + text.size();
  while (p < end) {
    const char* lineEnd = static_cast<const char*>(std::memchr(p, '\n', end - p));
    if (!lineEnd) lineEnd = end;
    if (lineEnd - p >= 2 && p[0] == 'v' && p[1] == ' ') {
      const char* q = p + 2;
      glm::dvec3 v;
      v.x = parseDouble(q, lineEnd);
      v.y = parseDouble(q, lineEnd);
      v.z = parseDouble(q, lineEnd);
      positions.push_back(v);
    } else if (lineEnd - p >= 2 && p[0] == 'f' && p[1] == ' ') {
      if (!object) newObject("default");
      std::uint32_t corners[64];
      int n = 0;
      const char* q = p + 2;
      while (n < 64) {
        q = skipSpace(q, lineEnd);
        if (q >= lineEnd || *q == '\r') break;
        long index = 0;
        q = std::from_chars(q, lineEnd, index).ptr;
        while (q < lineEnd && *q != ' ' && *q != '\t') ++q;  // skip /vt/vn
        const std::uint32_t global =
            std::uint32_t(index < 0 ? long(positions.size()) + index : index - 1);
        auto [it, inserted] =
            local.try_emplace(global, std::uint32_t(object->mesh.positions.size()));
        if (inserted) object->mesh.positions.push_back(positions[global]);
        corners[n++] = it->second;
      }
      for (int k = 2; k < n; ++k)
        object->mesh.triangles.push_back({corners[0], corners[k - 1], corners[k]});
    } else if (lineEnd - p >= 2 && p[0] == 'o' && p[1] == ' ') {
      newObject(std::string(p + 2, lineEnd));
    } else if (lineEnd - p > 7 && std::strncmp(p, "usemtl ", 7) == 0) {
      material = materialFor(std::string(p + 7, lineEnd));
      if (object) object->material = material;
    } else if (lineEnd - p > 7 && std::strncmp(p, "mtllib ", 7) == 0) {
      const std::string dir = path.substr(0, path.find_last_of('/') + 1);
      colors = readMtl(dir + std::string(p + 7, lineEnd));
    }
    p = lineEnd + 1;
  }
  if (scene.materials.empty()) materialFor("default");
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

// --- Scene variants for the triangle-count scaling -------------------------------------------

std::size_t triangleCount(const scene::Scene& scene) {
  std::size_t n = 0;
  for (const auto& o : scene.objects) n += o.mesh.triangles.size();
  return n;
}

// Every triangle split 1-to-4 at its edge midpoints: four times the triangles, the same
// surface, so the same image.
scene::Scene subdivided(const scene::Scene& in) {
  scene::Scene out = in;
  for (auto& object : out.objects) {
    geometry::TriangleMesh& mesh = object.mesh;
    std::unordered_map<std::uint64_t, std::uint32_t> midpoints;
    const auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
      const std::uint64_t key = std::uint64_t(std::min(a, b)) << 32 | std::max(a, b);
      auto [it, inserted] = midpoints.try_emplace(key, std::uint32_t(mesh.positions.size()));
      if (inserted) mesh.positions.push_back(0.5 * (mesh.positions[a] + mesh.positions[b]));
      return it->second;
    };
    std::vector<glm::uvec3> triangles;
    triangles.reserve(4 * mesh.triangles.size());
    for (const glm::uvec3& t : mesh.triangles) {
      const std::uint32_t ab = midpoint(t.x, t.y), bc = midpoint(t.y, t.z), ca = midpoint(t.z, t.x);
      triangles.push_back({t.x, ab, ca});
      triangles.push_back({ab, t.y, bc});
      triangles.push_back({ca, bc, t.z});
      triangles.push_back({ab, bc, ca});
    }
    mesh.triangles = std::move(triangles);
  }
  return out;
}

// About a tenth of the triangles: a square grid mesh (the probe's terrain) resampled at every
// third row and column, every other object (the probe's spheres) re-tessellated as a coarse
// UV sphere inside its bounding box.
scene::Scene coarsened(const scene::Scene& in) {
  scene::Scene out = in;
  for (auto& object : out.objects) {
    geometry::TriangleMesh& mesh = object.mesh;
    const std::size_t n = std::size_t(std::llround(std::sqrt(double(mesh.positions.size()))));
    geometry::TriangleMesh coarse;
    if (n * n == mesh.positions.size() && mesh.triangles.size() == 2 * (n - 1) * (n - 1)) {
      const std::size_t m = (n + 2) / 3;
      for (std::size_t j = 0; j < m; ++j)
        for (std::size_t i = 0; i < m; ++i)
          coarse.positions.push_back(
              mesh.positions[(j * (n - 1) / (m - 1)) * n + i * (n - 1) / (m - 1)]);
      for (std::uint32_t j = 0; j + 1 < m; ++j)
        for (std::uint32_t i = 0; i + 1 < m; ++i) {
          const std::uint32_t a = j * std::uint32_t(m) + i, b = a + 1, c = a + std::uint32_t(m),
                              d = c + 1;
          coarse.triangles.push_back({a, c, b});
          coarse.triangles.push_back({b, c, d});
        }
    } else {
      glm::dvec3 lo(1e300), hi(-1e300);
      for (const glm::dvec3& p : mesh.positions) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
      }
      const glm::dvec3 c = 0.5 * (lo + hi);
      const double r = 0.5 * (hi.y - lo.y);
      const int rings = 6, segments = 10;
      const double pi = std::numbers::pi;
      coarse.positions.push_back(c + glm::dvec3(0, r, 0));
      for (int k = 1; k < rings; ++k)
        for (int s = 0; s < segments; ++s) {
          const double th = pi * k / rings, ph = 2 * pi * s / segments;
          coarse.positions.push_back(c + r * glm::dvec3(std::sin(th) * std::cos(ph), std::cos(th),
                                                        std::sin(th) * std::sin(ph)));
        }
      coarse.positions.push_back(c - glm::dvec3(0, r, 0));
      const std::uint32_t south = std::uint32_t(coarse.positions.size() - 1);
      const auto ring = [&](int k, int s) {
        return std::uint32_t(1 + (k - 1) * segments + s % segments);
      };
      for (int s = 0; s < segments; ++s)
        coarse.triangles.push_back({0, ring(1, s + 1), ring(1, s)});
      for (int k = 1; k < rings - 1; ++k)
        for (int s = 0; s < segments; ++s) {
          coarse.triangles.push_back({ring(k, s), ring(k, s + 1), ring(k + 1, s)});
          coarse.triangles.push_back({ring(k, s + 1), ring(k + 1, s + 1), ring(k + 1, s)});
        }
      for (int s = 0; s < segments; ++s)
        coarse.triangles.push_back({south, ring(rings - 1, s), ring(rings - 1, s + 1)});
    }
    coarse.name = mesh.name;
    mesh = std::move(coarse);
  }
  return out;
}

// --- Machine load, as the probe measures it ---------------------------------------------------

double busySeconds() {
  unsigned long long u = 0, n = 0, s = 0, idle = 0, w = 0, irq = 0, sirq = 0, st = 0;
  if (FILE* f = std::fopen("/proc/stat", "r")) {
    if (std::fscanf(f, "cpu %llu %llu %llu %llu %llu %llu %llu %llu", &u, &n, &s, &idle, &w, &irq,
                    &sirq, &st) != 8)
      u = n = s = irq = sirq = st = 0;
    std::fclose(f);
  }
  return double(u + n + s + irq + sirq + st) / double(sysconf(_SC_CLK_TCK));
}

double ownCpuSeconds() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return double(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
         1e-6 * double(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
}

double peakRssMegabytes() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return double(ru.ru_maxrss) / 1024.0;  // kilobytes on Linux
}

// Waits (at most maxSeconds) until other processes leave the cores this benchmark uses alone,
// as the probe does before each of its measurements: the foreign load, in cores, must be at
// most the cores not used by our threads plus a small tolerance.
double waitForQuiet(int threads, double maxSeconds) {
  const auto start = std::chrono::steady_clock::now();
  const double allowed = std::max(0L, sysconf(_SC_NPROCESSORS_ONLN) - threads) + 0.12;
  double waited = 0.0;
  while (waited < maxSeconds) {
    const double b0 = busySeconds(), c0 = ownCpuSeconds();
    const auto t0 = std::chrono::steady_clock::now();
    usleep(400000);
    const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (((busySeconds() - b0) - (ownCpuSeconds() - c0)) / dt <= allowed) break;
    usleep(300000);
    waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  return waited;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n == 0 ? 0.0 : n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// --- The reference: the probe's frame, on the same scene, in this process -------------------
//
// The probe's "frame_primary16coh+shadow16" kernel rebuilt here (its camera, 8x8 tiles over
// TBB, 4x4 primary packets with the coherent flag into a hit buffer, then 4x4 sun shadow
// packets from the hits), so that the renderer's direct-light frame can be timed against it
// frame by frame, interleaved, under the same load: a ratio robust to a busy machine, beside
// the ratio to the probe's own figures from another moment.

class ReferenceFrame {
 public:
  ReferenceFrame(const scene::Scene& scene, int threads, int width, int height)
      : arena_(threads), width_(width), height_(height), hits_(std::size_t(width) * height) {
    device_ = rtcNewDevice(nullptr);
    rtcSetDeviceErrorFunction(
        device_,
        [](void*, RTCError code, const char* message) {
          std::fprintf(stderr, "reference: Embree error %d: %s\n", int(code), message);
        },
        nullptr);
    scene_ = rtcNewScene(device_);
    for (const auto& object : scene.objects) {
      const geometry::TriangleMesh& mesh = object.mesh;
      if (mesh.triangles.empty()) continue;
      RTCGeometry g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
      auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0,
                                                            RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                            mesh.positions.size()));
      for (std::size_t i = 0; i < mesh.positions.size(); ++i)
        for (int k = 0; k < 3; ++k) v[3 * i + k] = float(mesh.positions[i][k]);
      auto* index = static_cast<std::uint32_t*>(
          rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                  3 * sizeof(std::uint32_t), mesh.triangles.size()));
      for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
        for (int k = 0; k < 3; ++k) index[3 * t + k] = mesh.triangles[t][k];
      rtcCommitGeometry(g);
      rtcAttachGeometry(scene_, g);
      rtcReleaseGeometry(g);
    }
    arena_.execute([&] { rtcCommitScene(scene_); });
  }
  ~ReferenceFrame() {
    rtcReleaseScene(scene_);
    rtcReleaseDevice(device_);
  }

  // One frame; returns the camera-ray pass's and the whole frame's seconds.
  void render(const path::CameraFrame& f, double fovY, double& primarySeconds,
              double& frameSeconds) {
    const glm::vec3 origin(f.position), gaze(f.gaze), right(f.right), up(f.up);
    const float tanY = float(std::tan(0.5 * fovY * std::numbers::pi / 180.0));
    const float tanX = tanY * float(width_) / float(height_);
    const glm::vec3 sun = glm::normalize(glm::vec3(0.45f, 0.8f, 0.35f));
    const auto dir = [&](int x, int y) {
      const float sx = (2.0f * (float(x) + 0.5f) / float(width_) - 1.0f) * tanX;
      const float sy = (1.0f - 2.0f * (float(y) + 0.5f) / float(height_)) * tanY;
      return glm::normalize(gaze + sx * right + sy * up);
    };
    const int tilesX = width_ / 8, tilesY = height_ / 8;
    const auto t0 = std::chrono::steady_clock::now();
    arena_.execute([&] {
      tbb::parallel_for(
          tbb::blocked_range<int>(0, tilesX * tilesY), [&](const tbb::blocked_range<int>& r) {
            RTCIntersectContext context;
            rtcInitIntersectContext(&context);
            context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
            alignas(64) RTCRayHit16 rh;
            alignas(64) int valid[16];
            for (int k = 0; k < 16; ++k) valid[k] = -1;
            for (int tile = r.begin(); tile < r.end(); ++tile)
              for (int by = (tile / tilesX) * 8; by < (tile / tilesX) * 8 + 8; by += 4)
                for (int bx = (tile % tilesX) * 8; bx < (tile % tilesX) * 8 + 8; bx += 4) {
                  for (int k = 0; k < 16; ++k) {
                    const glm::vec3 d = dir(bx + (k & 3), by + (k >> 2));
                    rh.ray.org_x[k] = origin.x;
                    rh.ray.org_y[k] = origin.y;
                    rh.ray.org_z[k] = origin.z;
                    rh.ray.dir_x[k] = d.x;
                    rh.ray.dir_y[k] = d.y;
                    rh.ray.dir_z[k] = d.z;
                    rh.ray.tnear[k] = 0.0f;
                    rh.ray.tfar[k] = INFINITY;
                    rh.ray.time[k] = 0.0f;
                    rh.ray.mask[k] = ~0u;
                    rh.ray.id[k] = unsigned(k);
                    rh.ray.flags[k] = 0;
                    rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
                    rh.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
                  }
                  rtcIntersect16(valid, scene_, &context, &rh);
                  for (int k = 0; k < 16; ++k)
                    hits_[std::size_t(by + (k >> 2)) * width_ + bx + (k & 3)] =
                        Hit{rh.ray.tfar[k], rh.hit.geomID[k], rh.hit.Ng_x[k], rh.hit.Ng_y[k],
                            rh.hit.Ng_z[k]};
                }
          });
    });
    const auto t1 = std::chrono::steady_clock::now();
    arena_.execute([&] {
      tbb::parallel_for(
          tbb::blocked_range<int>(0, tilesX * tilesY), [&](const tbb::blocked_range<int>& r) {
            RTCIntersectContext context;
            rtcInitIntersectContext(&context);
            alignas(64) RTCRay16 ray;
            alignas(64) int valid[16];
            for (int tile = r.begin(); tile < r.end(); ++tile)
              for (int by = (tile / tilesX) * 8; by < (tile / tilesX) * 8 + 8; by += 4)
                for (int bx = (tile % tilesX) * 8; bx < (tile % tilesX) * 8 + 8; bx += 4) {
                  bool any = false;
                  for (int k = 0; k < 16; ++k) {
                    const int x = bx + (k & 3), y = by + (k >> 2);
                    const Hit& h = hits_[std::size_t(y) * width_ + x];
                    glm::vec3 o(0.0f);
                    valid[k] = 0;
                    if (h.geomID != RTC_INVALID_GEOMETRY_ID) {
                      const glm::vec3 d = dir(x, y);
                      glm::vec3 n = glm::normalize(glm::vec3(h.nx, h.ny, h.nz));
                      if (glm::dot(n, d) > 0.0f) n = -n;
                      o = origin + h.t * d + (1e-3f + 1e-5f * h.t) * n;
                      valid[k] = -1;
                      any = true;
                    }
                    ray.org_x[k] = o.x;
                    ray.org_y[k] = o.y;
                    ray.org_z[k] = o.z;
                    ray.dir_x[k] = sun.x;
                    ray.dir_y[k] = sun.y;
                    ray.dir_z[k] = sun.z;
                    ray.tnear[k] = 0.0f;
                    ray.tfar[k] = INFINITY;
                    ray.time[k] = 0.0f;
                    ray.mask[k] = ~0u;
                    ray.id[k] = unsigned(k);
                    ray.flags[k] = 0;
                  }
                  if (any) rtcOccluded16(valid, scene_, &context, &ray);
                }
          });
    });
    const auto t2 = std::chrono::steady_clock::now();
    primarySeconds = std::chrono::duration<double>(t1 - t0).count();
    frameSeconds = std::chrono::duration<double>(t2 - t0).count();
  }

 private:
  struct Hit {
    float t;
    unsigned geomID;
    float nx, ny, nz;
  };
  tbb::task_arena arena_;
  int width_, height_;
  std::vector<Hit> hits_;
  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
};

// --- The benchmarks ---------------------------------------------------------------------------

struct Config {
  std::string objPath = "/tmp/limit-scene.obj";
  std::string probePath;
  int threads = 2;
  bool quick = false;
  double maxWait = 120.0;  // seconds to wait for a quiet machine before each repetition
  std::string ppmPrefix;   // write each benchmark's last frame as PREFIX<name>.ppm
};
Config g_config;
scene::Scene g_scene;  // the probe's scene with a sun

// Medians over repetitions, for the summary.
std::map<std::string, std::vector<std::map<std::string, double>>> g_results;

// The probe's camera: at (-300, 75, -300) looking at (-100, 0, -100), up +y.
path::CameraFrame probeCamera() {
  path::CameraFrame f;
  f.position = glm::dvec3(-300, 75, -300);
  f.gaze = glm::normalize(glm::dvec3(-100, 0, -100) - f.position);
  f.right = glm::normalize(glm::cross(f.gaze, glm::dvec3(0, 1, 0)));
  f.up = glm::cross(f.right, f.gaze);
  return f;
}
constexpr double kFovY = 45.0;

void addSun(scene::Scene& scene) {
  scene::Light sun;
  sun.type = scene::LightType::Sun;
  // The probe's sun: toward (0.45, 0.8, 0.35); the light travels the other way.
  sun.direction = -glm::normalize(glm::dvec3(0.45, 0.8, 0.35));
  sun.intensity = 3.0;
  sun.angleDegrees = 0.5;
  scene.lights = {sun};
  scene.render.background = glm::dvec3(0.5, 0.7, 1.0);
}

// A quick look at a frame: sRGB-encoded, clipped at 1, 8 bits.
void writePpm(const render::Film& film, const std::string& path) {
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return;
  std::fprintf(f, "P6\n%d %d\n255\n", film.width, film.height);
  for (std::size_t i = 0; i < film.rgba.size(); i += 4)
    for (int c = 0; c < 3; ++c) {
      const double v = std::clamp(double(film.rgba[i + c]), 0.0, 1.0);
      const double e = v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
      std::fputc(int(std::lround(255.0 * e)), f);
    }
  std::fclose(f);
}

void frameBenchmark(benchmark::State& state, const scene::Scene* scene, int width, int height,
                    int spp, int maxBounces, const std::string& name) {
  render::RenderOptions options;
  options.width = width;
  options.height = height;
  options.samplesPerPixel = spp;
  options.maxBounces = maxBounces;
  options.threads = g_config.threads;
  render::Renderer renderer(*scene, options);
  render::Film film;
  renderer.renderFrame(probeCamera(), kFovY, 0, film);  // warm-up: page in the BVH and film
  waitForQuiet(g_config.threads, g_config.maxWait);
  double primarySeconds = 0.0, frameSeconds = 0.0, foreign = 0.0, wall = 0.0, cpu = 0.0;
  double shadowSeconds = 0.0, bounceSeconds = 0.0;
  std::uint64_t primary = 0, rays = 0, shadow = 0, bounce = 0;
  int frame = 1;
  for (auto _ : state) {
    const double b0 = busySeconds(), c0 = ownCpuSeconds();
    const auto t0 = std::chrono::steady_clock::now();
    renderer.renderFrame(probeCamera(), kFovY, frame++, film);
    const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double ownCpu = ownCpuSeconds() - c0;
    foreign += std::max(0.0, (busySeconds() - b0) - ownCpu);
    wall += dt;
    cpu += ownCpu;
    const render::RenderStats stats = renderer.stats();
    primarySeconds += stats.threadSeconds.primary / stats.threads;
    shadowSeconds += stats.threadSeconds.shadow / stats.threads;
    bounceSeconds += stats.threadSeconds.bounce / stats.threads;
    shadow += stats.rays.shadow;
    bounce += stats.rays.bounce;
    frameSeconds += stats.frameSeconds;
    primary += stats.rays.primary;
    rays += stats.rays.total();
    benchmark::DoNotOptimize(film.rgba.data());
  }
  const double n = double(state.iterations());
  const render::RenderStats stats = renderer.stats();
  if (!g_config.ppmPrefix.empty()) {
    std::string file = name;
    std::replace(file.begin(), file.end(), '/', '_');
    writePpm(film, g_config.ppmPrefix + file + ".ppm");
  }
  std::map<std::string, double> r;
  r["ms_per_frame"] = 1e3 * frameSeconds / n;
  // CPU time per frame and thread: what the frame would take on a quiet machine, were the
  // threads never descheduled (robust against other processes, not against shared caches).
  r["cpu_ms_per_frame"] = 1e3 * cpu / n / g_config.threads;
  r["primary_Mrays"] = 1e-6 * double(primary) / primarySeconds;
  r["primary_Mrays_eff"] = 1e-6 * double(primary) / frameSeconds;
  r["shadow_Mrays"] = shadowSeconds > 0.0 ? 1e-6 * double(shadow) / shadowSeconds : 0.0;
  if (bounce > 0) r["bounce_Mrays"] = 1e-6 * double(bounce) / bounceSeconds;
  r["shading_share"] = 1.0 - (primarySeconds + shadowSeconds + bounceSeconds) / frameSeconds;
  r["all_Mrays"] = 1e-6 * double(rays) / frameSeconds;
  r["rays_per_frame_M"] = 1e-6 * double(rays) / n;
  r["shadow_rays_M"] = 1e-6 * double(shadow) / n;
  r["bounce_rays_M"] = 1e-6 * double(bounce) / n;
  r["triangles_M"] = 1e-6 * double(stats.triangles);
  r["build_ms"] = 1e3 * stats.sceneBuildSeconds;
  r["embree_peak_MB"] = double(stats.embreePeakBytes) / (1024.0 * 1024.0);
  r["rss_peak_MB"] = peakRssMegabytes();
  r["foreign_cores"] = foreign / wall;
  for (const auto& [key, value] : r) state.counters[key] = value;
  g_results[name].push_back(r);
}

// The renderer's direct-light frame and the reference frame, alternately, 1280x720.
void versusReferenceBenchmark(benchmark::State& state, const std::string& name) {
  render::RenderOptions options;
  options.width = 1280;
  options.height = 720;
  options.samplesPerPixel = 1;
  options.maxBounces = 0;
  options.threads = g_config.threads;
  render::Renderer renderer(g_scene, options);
  ReferenceFrame reference(g_scene, g_config.threads, 1280, 720);
  render::Film film;
  double refPrimary = 0.0, refFrame = 0.0;
  renderer.renderFrame(probeCamera(), kFovY, 0, film);
  reference.render(probeCamera(), kFovY, refPrimary, refFrame);
  waitForQuiet(g_config.threads, g_config.maxWait);
  std::vector<double> frameRatios, primaryRatios;
  double ours = 0.0, oursPrimary = 0.0, theirs = 0.0, theirsPrimary = 0.0;
  int frame = 1;
  for (auto _ : state) {
    renderer.renderFrame(probeCamera(), kFovY, frame++, film);
    const render::RenderStats stats = renderer.stats();
    reference.render(probeCamera(), kFovY, refPrimary, refFrame);
    const double primary = stats.threadSeconds.primary / stats.threads;
    frameRatios.push_back(stats.frameSeconds / refFrame);
    primaryRatios.push_back(primary / refPrimary);
    ours += stats.frameSeconds;
    oursPrimary += primary;
    theirs += refFrame;
    theirsPrimary += refPrimary;
  }
  const double n = double(state.iterations());
  std::map<std::string, double> r;
  r["ms_per_frame"] = 1e3 * ours / n;
  r["reference_ms"] = 1e3 * theirs / n;
  r["frame_ratio"] = median(frameRatios);
  r["primary_Mrays"] = 1e-6 * 1280 * 720 * n / oursPrimary;
  r["reference_primary_Mrays"] = 1e-6 * 1280 * 720 * n / theirsPrimary;
  r["primary_rate_ratio"] = 1.0 / median(primaryRatios);
  for (const auto& [key, value] : r) state.counters[key] = value;
  g_results[name].push_back(r);
}

void buildBenchmark(benchmark::State& state, const scene::Scene* scene, const std::string& name) {
  render::RenderOptions options;
  options.threads = g_config.threads;
  double buildSeconds = 0.0, foreign = 0.0, wall = 0.0;
  double embreeMB = 0.0;
  waitForQuiet(g_config.threads, g_config.maxWait);
  for (auto _ : state) {
    const double b0 = busySeconds(), c0 = ownCpuSeconds();
    const auto t0 = std::chrono::steady_clock::now();
    render::Renderer renderer(*scene, options);
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    foreign += std::max(0.0, (busySeconds() - b0) - (ownCpuSeconds() - c0));
    buildSeconds += renderer.stats().sceneBuildSeconds;
    embreeMB = double(renderer.stats().embreePeakBytes) / (1024.0 * 1024.0);
  }
  std::map<std::string, double> r;
  r["build_ms"] = 1e3 * buildSeconds / double(state.iterations());
  r["renderer_ms"] = 1e3 * wall / double(state.iterations());
  r["embree_peak_MB"] = embreeMB;
  r["foreign_cores"] = foreign / wall;
  for (const auto& [key, value] : r) state.counters[key] = value;
  g_results[name].push_back(r);
}

double resultMedian(const std::string& name, const std::string& key) {
  std::vector<double> values;
  for (const auto& r : g_results[name])
    if (r.count(key)) values.push_back(r.at(key));
  return median(values);
}

// RESULT|name|key=value|... lines of the probe's output.
std::map<std::string, std::map<std::string, double>> readProbe(const std::string& path) {
  std::map<std::string, std::map<std::string, double>> results;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("RESULT|", 0) != 0) continue;
    std::vector<std::string> fields;
    std::stringstream ss(line);
    std::string field;
    while (std::getline(ss, field, '|')) fields.push_back(field);
    if (fields.size() < 2) continue;
    for (std::size_t i = 2; i < fields.size(); ++i) {
      const std::size_t eq = fields[i].find('=');
      if (eq == std::string::npos) continue;
      results[fields[1]][fields[i].substr(0, eq)] = std::atof(fields[i].c_str() + eq + 1);
    }
  }
  return results;
}

void printSummary() {
  std::printf("\nSUMMARY (medians over repetitions; threads=%d)\n", g_config.threads);
  for (const auto& [name, runs] : g_results) {
    std::printf("  %-14s", name.c_str());
    for (const char* key : {"ms_per_frame",
                            "cpu_ms_per_frame",
                            "reference_ms",
                            "frame_ratio",
                            "reference_primary_Mrays",
                            "primary_rate_ratio",
                            "primary_Mrays",
                            "shadow_Mrays",
                            "bounce_Mrays",
                            "shading_share",
                            "primary_Mrays_eff",
                            "all_Mrays",
                            "rays_per_frame_M",
                            "shadow_rays_M",
                            "bounce_rays_M",
                            "build_ms",
                            "renderer_ms",
                            "triangles_M",
                            "embree_peak_MB",
                            "rss_peak_MB",
                            "foreign_cores"})
      if (runs.front().count(key)) std::printf(" %s=%.2f", key, resultMedian(name, key));
    std::printf("\n");
  }
  if (g_config.probePath.empty()) return;
  const auto probe = readProbe(g_config.probePath);
  const auto get = [&](const char* name, const char* key) {
    const auto it = probe.find(name);
    return it == probe.end() || !it->second.count(key) ? 0.0 : it->second.at(key);
  };
  const double packet = get("primary_rtcIntersect16_4x4_ctxCOHERENT", "Mrays_med");
  const double stream = get("primary_rtcIntersect1M_tile64_COHERENT", "Mrays_med");
  const double probeFrame = get("frame_primary16coh+shadow16_ms", "ms_med");
  const double primary = resultMedian("direct/720p", "primary_Mrays");
  const double frameMs = resultMedian("direct/720p", "ms_per_frame");
  std::printf(
      "PROBE %s: packet16 coherent %.2f Mrays/s (foreign %.2f), stream64 coherent %.2f "
      "Mrays/s, primary+shadow frame %.2f ms (foreign %.2f)\n",
      g_config.probePath.c_str(), packet,
      get("primary_rtcIntersect16_4x4_ctxCOHERENT", "foreign_cores"), stream, probeFrame,
      get("frame_primary16coh+shadow16_ms", "foreign_cores"));
  if (packet > 0)
    std::printf("RATIO primary rays / probe packet16 coherent = %.2f (target >= 0.70)\n",
                primary / packet);
  if (stream > 0)
    std::printf("RATIO primary rays / probe stream64 coherent = %.2f\n", primary / stream);
  if (probeFrame > 0)
    std::printf("RATIO direct-light frame / probe primary+shadow frame = %.2f (target <= 1.5)\n",
                frameMs / probeFrame);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<char*> rest{argv[0]};
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.rfind("--obj=", 0) == 0)
      g_config.objPath = a.substr(6);
    else if (a.rfind("--probe=", 0) == 0)
      g_config.probePath = a.substr(8);
    else if (a.rfind("--threads=", 0) == 0)
      g_config.threads = std::atoi(a.c_str() + 10);
    else if (a == "--quick")
      g_config.quick = true;
    else if (a.rfind("--ppm=", 0) == 0)
      g_config.ppmPrefix = a.substr(6);
    else if (a.rfind("--max-wait=", 0) == 0)
      g_config.maxWait = std::atof(a.c_str() + 11);
    else
      rest.push_back(argv[i]);
  }
  int restCount = int(rest.size());
  benchmark::Initialize(&restCount, rest.data());

  ObjScene obj = readObj(g_config.objPath);
  g_scene = std::move(obj.scene);
  addSun(g_scene);
  std::printf("INFO|obj=%s|objects=%zu|triangles=%zu|read_s=%.2f|rss_after_read_MB=%.1f\n",
              g_config.objPath.c_str(), g_scene.objects.size(), triangleCount(g_scene), obj.seconds,
              peakRssMegabytes());
  static const scene::Scene coarse = coarsened(g_scene);

  const int reps = g_config.quick ? 3 : 7;
  const auto reg = [&](const std::string& name, const scene::Scene* scene, int w, int h, int spp,
                       int bounces, int repetitions) {
    return benchmark::RegisterBenchmark(
               name.c_str(),
               [=](benchmark::State& s) { frameBenchmark(s, scene, w, h, spp, bounces, name); })
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime()
        ->Repetitions(repetitions)
        ->ReportAggregatesOnly(true);
  };
  // The 1 M-triangle scene first, so that rss_peak_MB of these is the 1 M scene's.
  reg("direct/720p", &g_scene, 1280, 720, 1, 0, reps)->MinTime(0.5);
  benchmark::RegisterBenchmark(
      "versus-reference/720p",
      [](benchmark::State& s) { versusReferenceBenchmark(s, "versus-reference/720p"); })
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime()
      ->Iterations(20)
      ->Repetitions(reps)
      ->ReportAggregatesOnly(true);
  reg("path/720p", &g_scene, 1280, 720, 16, 4, g_config.quick ? 1 : 3)->Iterations(1);
  benchmark::RegisterBenchmark("build/1M",
                               [](benchmark::State& s) { buildBenchmark(s, &g_scene, "build/1M"); })
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime()
      ->Iterations(1)
      ->Repetitions(reps)
      ->ReportAggregatesOnly(true);
  reg("direct/1080p", &g_scene, 1920, 1080, 1, 0, reps)->MinTime(0.5);
  reg("direct/2160p", &g_scene, 3840, 2160, 1, 0, g_config.quick ? 3 : 5)->MinTime(0.5);
  reg("direct/0.1M", &coarse, 1280, 720, 1, 0, reps)->MinTime(0.5);
  // Built last: its scene is the largest allocation of the run.
  benchmark::RegisterBenchmark("direct/4M",
                               [](benchmark::State& s) {
                                 static const scene::Scene fine = subdivided(g_scene);
                                 frameBenchmark(s, &fine, 1280, 720, 1, 0, "direct/4M");
                               })
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime()
      ->MinTime(0.5)
      ->Repetitions(g_config.quick ? 3 : 5)
      ->ReportAggregatesOnly(true);

  benchmark::RunSpecifiedBenchmarks();
  printSummary();
  benchmark::Shutdown();
  return 0;
}
