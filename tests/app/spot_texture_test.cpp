// Keenan Crane's Spot (../shared/data) with an MTL that names its texture (map_Kd), rendered
// by the real binary (flypath's own OBJ reader, the TextureSystem): at every pixel the ratio
// of the textured frame to the untextured one (the same paths, the same random numbers;
// Lambertian, so the ratio is the albedo the renderer looked up) is the texture's colour
// where the pinhole camera's ray through the pixel centre hits the mesh, computed here by ray
// casting the imported mesh and reading the PNG bilinearly, decoded from sRGB. Compared where
// that is the pixel's whole footprint: inside the silhouette, where the texture is smooth
// across the pixel. Skips where the shared models are absent.

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <OpenImageIO/imageio.h>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "cli_test_support.h"
#include "geometry/mesh_import.h"

namespace flypath::testing {
namespace {

fs::path sharedMeshes() {
  return fs::path(FLYPATH_SHARED_DIR) / "data" / "meshes";
}

std::vector<float> readRgb(const fs::path& file, int& width, int& height, int& channels) {
  auto in = OIIO::ImageInput::open(file.string());
  if (!in) return {};
  width = in->spec().width;
  height = in->spec().height;
  channels = in->spec().nchannels;
  std::vector<float> pixels(std::size_t(width) * height * channels);
  in->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, pixels.data());
  return pixels;
}

double srgbToLinear(double e) {
  return e <= 0.04045 ? e / 12.92 : std::pow((e + 0.055) / 1.055, 2.4);
}

class SpotTexture : public FlypathCli {};

TEST_F(SpotTexture, MtlMapKdIsTheAlbedoWhereThePinholeRaysHitSpot) {
  if (!fs::is_regular_file(sharedMeshes() / "spot_triangulated.obj"))
    GTEST_SKIP() << "Spot is not at " << sharedMeshes().string()
                 << " (FLYPATH_SHARED_DIR); the MTL texture render was not tested";
  fs::copy_file(sharedMeshes() / "spot_texture.png", root_ / "spot_texture.png");
  const std::string obj = readFile(sharedMeshes() / "spot_triangulated.obj");
  writeFile(root_ / "spot.obj", "mtllib spot.mtl\nusemtl spot\n" + obj);
  writeFile(root_ / "spot.mtl", "newmtl spot\nKd 1 1 1\nmap_Kd spot_texture.png\n");
  writeFile(root_ / "plain.obj", "mtllib plain.mtl\nusemtl spot\n" + obj);
  writeFile(root_ / "plain.mtl", "newmtl spot\nKd 1 1 1\n");
  const std::string settings =
      "render: {width: 96, height: 96, spp: 16, max_bounces: 0}\n"
      "environment: {color: [1, 1, 1]}\nobjects:\n";
  writeFile(root_ / "textured.yaml", settings + "  - {type: mesh, file: spot.obj}\n");
  writeFile(root_ / "plain.yaml", settings + "  - {type: mesh, file: plain.obj}\n");
  writeFile(root_ / "path.yaml",
            "fps: 10\nframes: 2\ncurve: {type: bezier, points: [[1.6, 0.5, 1.8], [1.601, 0.5, "
            "1.8]]}\ncamera: {look: {at: [0, 0.1, 0]}, fov: 40, up: [0, 1, 0]}\n");
  for (const char* scene : {"textured", "plain"}) {
    const RunResult r = run({"render", (root_ / (std::string(scene) + ".yaml")).string(),
                             (root_ / "path.yaml").string(), "-o",
                             (work_ / scene / "f_#.exr").string(), "--frames", "0", "-q"});
    ASSERT_EQ(r.status, 0) << describe(r);
  }
  int w = 0, h = 0, c = 0;
  const std::vector<float> textured = readRgb(work_ / "textured" / "f_0.exr", w, h, c);
  const std::vector<float> plain = readRgb(work_ / "plain" / "f_0.exr", w, h, c);
  ASSERT_EQ(w, 96);

  // Frame 0's camera as `flypath sample` gives it.
  const RunResult sampled = run({"sample", (root_ / "path.yaml").string()});
  ASSERT_EQ(sampled.status, 0) << describe(sampled);
  const std::vector<std::string> row = split(lines(sampled.out).at(1), ',');
  const glm::dvec3 eye(parseNumber(row[4]), parseNumber(row[5]), parseNumber(row[6]));
  const glm::dvec3 gaze =
      glm::normalize(glm::dvec3(parseNumber(row[7]), parseNumber(row[8]), parseNumber(row[9])));
  const glm::dvec3 right = glm::normalize(glm::cross(
      gaze, glm::dvec3(parseNumber(row[10]), parseNumber(row[11]), parseNumber(row[12]))));
  const glm::dvec3 up = glm::cross(right, gaze);
  const double tanHalf = std::tan(20.0 * std::acos(-1.0) / 180.0);

  // The mesh as flypath imports it (texture coordinates with v up), and the texture.
  const geometry::ImportedModel model = geometry::importModel(root_ / "spot.obj");
  ASSERT_EQ(model.parts.size(), 1u);
  const geometry::TriangleMesh& mesh = model.parts[0].mesh;
  int tw = 0, th = 0, tc = 0;
  const std::vector<float> texture = readRgb(root_ / "spot_texture.png", tw, th, tc);
  ASSERT_EQ(tw, 1024);
  // Bilinear between texel centres, periodic, then decoded (as the TextureSystem filters).
  const auto lookup = [&](double s, double t, int ch) {
    const double x = s * tw - 0.5, y = t * th - 0.5;
    const int x0 = int(std::floor(x)), y0 = int(std::floor(y));
    const double fx = x - x0, fy = y - y0;
    const auto texel = [&](int i, int j) {
      i = ((i % tw) + tw) % tw;
      j = ((j % th) + th) % th;
      return double(texture[(std::size_t(j) * tw + i) * tc + ch]);
    };
    return srgbToLinear((1 - fx) * (1 - fy) * texel(x0, y0) + fx * (1 - fy) * texel(x0 + 1, y0) +
                        (1 - fx) * fy * texel(x0, y0 + 1) + fx * fy * texel(x0 + 1, y0 + 1));
  };

  // Where the centre ray of each pixel hits Spot (the nearest hit, Moeller-Trumbore), and the
  // texture coordinates there.
  std::vector<char> hit(std::size_t(w) * h, 0);
  std::vector<glm::dvec2> uvAt(std::size_t(w) * h);
  for (int py = 0; py < h; ++py)
    for (int px = 0; px < w; ++px) {
      const double sx = (2.0 * (px + 0.5) / w - 1.0) * tanHalf;
      const double sy = (1.0 - 2.0 * (py + 0.5) / h) * tanHalf;
      const glm::dvec3 d = glm::normalize(gaze + sx * right + sy * up);
      double best = std::numeric_limits<double>::infinity();
      for (const glm::uvec3& t : mesh.triangles) {
        const glm::dvec3 a = mesh.positions[t.x], e1 = mesh.positions[t.y] - a,
                         e2 = mesh.positions[t.z] - a;
        const glm::dvec3 p = glm::cross(d, e2);
        const double det = glm::dot(e1, p);
        if (std::abs(det) < 1e-14) continue;
        const glm::dvec3 o = eye - a;
        const double b1 = glm::dot(o, p) / det;
        const glm::dvec3 q = glm::cross(o, e1);
        const double b2 = glm::dot(d, q) / det;
        const double dist = glm::dot(e2, q) / det;
        if (b1 < 0 || b2 < 0 || b1 + b2 > 1 || dist <= 0 || dist >= best) continue;
        best = dist;
        uvAt[std::size_t(py) * w + px] =
            (1 - b1 - b2) * mesh.uvs[t.x] + b1 * mesh.uvs[t.y] + b2 * mesh.uvs[t.z];
      }
      hit[std::size_t(py) * w + px] = std::isfinite(best);
    }

  // Pixels inside Spot's silhouette (their 8 neighbours hit it too: no sample of theirs sees
  // the sky) where the texture is smooth across the pixel (the neighbours' centre lookups
  // within 0.05 of its own), so the pixel's filtered footprint is the centre's colour.
  int smooth = 0, matches = 0, interior = 0, telling = 0, tellingMatches = 0;
  double worst = 0.0;
  for (int py = 1; py + 1 < h; ++py)
    for (int px = 1; px + 1 < w; ++px) {
      bool inside = true;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) inside &= hit[std::size_t(py + dy) * w + px + dx] != 0;
      const std::size_t i = (std::size_t(py) * w + px) * c;
      if (!inside || plain[i] < 0.05f) continue;
      ++interior;
      const glm::dvec2 uv = uvAt[std::size_t(py) * w + px];
      bool flat = true;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const glm::dvec2 n = uvAt[std::size_t(py + dy) * w + px + dx];
          for (int ch = 0; ch < 3; ++ch)
            flat &= std::abs(lookup(n.x, 1.0 - n.y, ch) - lookup(uv.x, 1.0 - uv.y, ch)) < 0.05;
        }
      if (!flat) continue;
      ++smooth;
      bool match = true, tells = false;
      for (int ch = 0; ch < 3; ++ch) {
        const double ratio = textured[i + ch] / plain[i + ch];
        const double expected = lookup(uv.x, 1.0 - uv.y, ch);
        worst = std::max(worst, std::abs(ratio - expected));
        match &= std::abs(ratio - expected) < 0.03;
        // The texture read upside down (v not flipped) would give another colour here.
        tells |= std::abs(lookup(uv.x, uv.y, ch) - expected) > 0.1;
      }
      matches += match;
      telling += tells;
      tellingMatches += tells && match;
    }
  ASSERT_GT(interior, 2000) << "Spot should fill much of the frame";
  ASSERT_GT(smooth, interior / 2) << smooth << " smooth of " << interior << " interior pixels";
  EXPECT_GT(matches, 0.98 * smooth) << matches << " of " << smooth << " pixels; worst " << worst;
  // The test can tell: in many of them the texture read upside down differs by more than
  // 0.1, and there too the frame has the right colour.
  EXPECT_GT(telling, smooth / 10) << telling << " of " << smooth;
  EXPECT_GT(tellingMatches, 0.98 * telling) << tellingMatches << " of " << telling;
}

}  // namespace
}  // namespace flypath::testing
