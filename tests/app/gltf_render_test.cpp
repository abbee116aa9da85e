// End-to-end tests of glTF scenes through `flypath render` and `flypath tessellate`: the maps
// of glTF's metallic-roughness material (texture transforms, cut-outs, single-sided faces,
// normal maps, metallic-roughness and emissive textures) against closed forms or reference
// renders, the whole-scene `gltf` object, determinism, and bad input with whole error texts.

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_test_support.h"
#include "support/gltf_quad.h"

namespace flypath::testing {
namespace {

// Looks at the origin from 3 units along -y (a quad turned z-up faces it), 50 degree fov.
constexpr char kFrontPath[] =
    "fps: 10\nframes: 2\ncurve: {type: bezier, points: [[-0.001, -3, 0], [0.001, -3, 0]]}\n"
    "camera: {look: {at: [0, 0, 0]}, fov: 50}\n";

// An 8-bit PNG of `channels` channels whose texel (x, y) (y down from the top) is texel(x, y).
void writePng(const fs::path& file, int size, int channels,
              const std::function<std::vector<unsigned char>(int, int)>& texel) {
  std::vector<unsigned char> data;
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const std::vector<unsigned char> t = texel(x, y);
      data.insert(data.end(), t.begin(), t.end());
    }
  auto out = OIIO::ImageOutput::create(file.string());
  ASSERT_TRUE(out);
  OIIO::ImageSpec spec(size, size, channels, OIIO::TypeDesc::UINT8);
  // The texels as given (OIIO would take colour with alpha as premultiplied and divide it).
  spec.attribute("oiio:UnassociatedAlpha", 1);
  ASSERT_TRUE(out->open(file.string(), spec));
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, data.data()));
  ASSERT_TRUE(out->close());
}

// Red top-left, green top-right, blue bottom-left, grey 128 bottom-right.
std::vector<unsigned char> quadrantTexel(int x, int y) {
  const bool right = x >= 32, bottom = y >= 32;
  if (!right && !bottom) return {255, 0, 0};
  if (right && !bottom) return {0, 255, 0};
  if (!right && bottom) return {0, 0, 255};
  return {128, 128, 128};
}

constexpr double kGrey128 = 0.21586050011389926;  // sRGB 128 decoded (IEC 61966-2-1)

struct Frame {
  int width = 0, height = 0, channels = 0;
  std::vector<float> pixels;
  float at(int x, int y, int c) const {
    return pixels[(std::size_t(y) * width + x) * channels + c];
  }
};

Frame readFrame(const fs::path& file) {
  Frame frame;
  auto in = OIIO::ImageInput::open(file.string());
  if (!in) return frame;
  frame.width = in->spec().width;
  frame.height = in->spec().height;
  frame.channels = in->spec().nchannels;
  frame.pixels.resize(std::size_t(frame.width) * frame.height * frame.channels);
  in->read_image(0, 0, 0, frame.channels, OIIO::TypeDesc::FLOAT, frame.pixels.data());
  return frame;
}

// The quad's quadrant (qx, qy: 0 left/top, 1 right/bottom) as pixels of a 32 x 32 frame whose
// camera, 3 units away with a 50 degree fov, sees the quad's +-1 square centred: every pixel
// well inside it (a texel and a pixel from the quadrant's edges).
std::vector<std::pair<int, int>> quadrantPixels(int qx, int qy) {
  const double halfQuad = 16.0 / (3.0 * std::tan(25.0 * std::numbers::pi / 180.0));
  std::vector<std::pair<int, int>> out;
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      const double fx = (x + 0.5 - 16.0) / halfQuad, fy = (y + 0.5 - 16.0) / halfQuad;
      const bool inX = qx == 0 ? (fx > -0.85 && fx < -0.15) : (fx > 0.15 && fx < 0.85);
      const bool inY = qy == 0 ? (fy > -0.85 && fy < -0.15) : (fy > 0.15 && fy < 0.85);
      if (inX && inY) out.emplace_back(x, y);
    }
  return out;
}

double quadrantMean(const Frame& frame, int qx, int qy, int c) {
  double sum = 0.0;
  const auto pixels = quadrantPixels(qx, qy);
  for (const auto& [x, y] : pixels) sum += frame.at(x, y, c);
  return pixels.empty() ? -1.0 : sum / double(pixels.size());
}

class GltfRender : public FlypathCli {
 protected:
  RunResult render(const fs::path& folder, std::vector<std::string> extra = {},
                   const std::string& scene = "scene.yaml",
                   const std::string& pattern = "f_###.exr") const {
    fs::create_directories(folder);
    std::vector<std::string> args = {
        "render", (root_ / scene).string(),    (root_ / "path.yaml").string(),
        "-o",     (folder / pattern).string(), "-q"};
    if (std::find(extra.begin(), extra.end(), "--frames") == extra.end())
      extra.push_back("--frames"), extra.push_back("0");
    args.insert(args.end(), extra.begin(), extra.end());
    return run(args);
  }
  std::map<std::string, std::string> contents(const fs::path& folder) const {
    std::map<std::string, std::string> files;
    if (!fs::is_directory(folder)) return files;
    for (const auto& entry : fs::directory_iterator(folder))
      if (entry.path().filename() != ".flypath-manifest.json")
        files[entry.path().filename().string()] = readFile(entry.path());
    return files;
  }
  // scene.yaml with one gltf/mesh object and these render settings and lights.
  void writeScene(const std::string& object, const std::string& render,
                  const std::string& more = "environment: {color: [1, 1, 1]}\n",
                  const std::string& name = "scene.yaml") const {
    writeFile(root_ / name, "render: {" + render + "}\n" + more + "objects:\n  - " + object + "\n");
  }
};

// KHR_texture_transform's offset moves the image by half its width: the quadrants swap left
// and right, in their sRGB-decoded colours.
TEST_F(GltfRender, TextureTransformOffsetMovesTheTexture) {
  writePng(root_ / "quadrants.png", 64, 3, quadrantTexel);
  writeGltfFile(root_ / "quad.gltf", R"([{"name": "moved", "pbrMetallicRoughness": {
      "metallicFactor": 0, "roughnessFactor": 1,
      "baseColorTexture": {"index": 0, "extensions": {"KHR_texture_transform": {"offset": [0.5, 0]}}}}}])",
                R"([{"uri": "quadrants.png"}])", R"([{"mesh": 0}])", "[0]",
                R"("extensionsUsed": ["KHR_texture_transform"],)");
  writeScene("{type: gltf, file: quad.gltf, y_up_to_z_up: true}",
             "width: 32, height: 32, spp: 64, max_bounces: 0");
  writeFile(root_ / "path.yaml", kFrontPath);
  const RunResult r = render(work_);
  ASSERT_EQ(r.status, 0) << describe(r);
  const Frame frame = readFrame(work_ / "f_000.exr");
  ASSERT_EQ(frame.width, 32);
  // Green top-left, red top-right, grey bottom-left, blue bottom-right.
  EXPECT_NEAR(quadrantMean(frame, 0, 0, 1), 1.0, 0.1);
  EXPECT_EQ(quadrantMean(frame, 0, 0, 0), 0.0);
  EXPECT_NEAR(quadrantMean(frame, 1, 0, 0), 1.0, 0.1);
  EXPECT_EQ(quadrantMean(frame, 1, 0, 1), 0.0);
  EXPECT_NEAR(quadrantMean(frame, 0, 1, 1), kGrey128, 0.04 * kGrey128);
  EXPECT_NEAR(quadrantMean(frame, 1, 1, 2), 1.0, 0.1);
  EXPECT_EQ(quadrantMean(frame, 1, 1, 0), 0.0);
}

// alphaMode MASK: where the colour texture's alpha (x baseColorFactor's) is below alphaCutoff
// the camera sees the sky through the quad, exactly; elsewhere the quad.
TEST_F(GltfRender, AlphaMaskCutsOutWhereTheTextureIsTransparent) {
  // Left half transparent red, right half opaque grey; alpha 100/255 = 0.39 at the bottom
  // right, which the cutoff 0.5 cuts and 0.3 keeps.
  writePng(root_ / "leaf.png", 64, 4, [](int x, int y) -> std::vector<unsigned char> {
    if (x < 32) return {255, 0, 0, 0};
    return {128, 128, 128, (unsigned char)(y < 32 ? 255 : 100)};
  });
  const auto material = [](const std::string& cutoff) {
    return R"([{"name": "leaf", "alphaMode": "MASK", "alphaCutoff": )" + cutoff +
           R"(, "pbrMetallicRoughness": {"metallicFactor": 0, "roughnessFactor": 1,
               "baseColorTexture": {"index": 0}}}])";
  };
  writeGltfFile(root_ / "leaf.gltf", material("0.5"), R"([{"uri": "leaf.png"}])");
  writeGltfFile(root_ / "low.gltf", material("0.3"), R"([{"uri": "leaf.png"}])");
  const std::string sky = "environment: {color: [0.25, 0.5, 1]}\n";
  writeScene("{type: gltf, file: leaf.gltf, y_up_to_z_up: true}",
             "width: 32, height: 32, spp: 64, max_bounces: 0", sky);
  writeScene("{type: gltf, file: low.gltf, y_up_to_z_up: true}",
             "width: 32, height: 32, spp: 64, max_bounces: 0", sky, "low.yaml");
  writeFile(root_ / "path.yaml", kFrontPath);
  ASSERT_EQ(render(work_ / "half").status, 0);
  ASSERT_EQ(render(work_ / "low", {}, "low.yaml").status, 0);
  const Frame half = readFrame(work_ / "half" / "f_000.exr");
  const Frame low = readFrame(work_ / "low" / "f_000.exr");
  const float sky3[3] = {0.25f, 0.5f, 1.0f};
  for (int qy = 0; qy < 2; ++qy)
    for (const auto& [x, y] : quadrantPixels(0, qy))
      for (int c = 0; c < 3; ++c) {
        EXPECT_EQ(half.at(x, y, c), sky3[c]) << "cut-out pixel " << x << "," << y;
        EXPECT_EQ(low.at(x, y, c), sky3[c]) << "cut-out pixel " << x << "," << y;
      }
  for (int c = 0; c < 3; ++c) {
    // Opaque top right: the grey albedo under the sky.
    EXPECT_NEAR(quadrantMean(half, 1, 0, c), kGrey128 * sky3[c], 0.05 * kGrey128 * sky3[c]);
    // Bottom right: cut by 0.5, kept by 0.3.
    for (const auto& [x, y] : quadrantPixels(1, 1)) EXPECT_EQ(half.at(x, y, c), sky3[c]);
    EXPECT_NEAR(quadrantMean(low, 1, 1, c), kGrey128 * sky3[c], 0.05 * kGrey128 * sky3[c]);
  }
}

// doubleSided false: seen from behind the quad is not there (the sky, exactly); from the
// front it is; doubleSided true shows it from behind too.
TEST_F(GltfRender, SingleSidedFacesVanishFromBehind) {
  const auto material = [](bool doubleSided) {
    return std::string(R"([{"name": "sheet", "doubleSided": )") + (doubleSided ? "true" : "false") +
           R"(, "pbrMetallicRoughness": {"baseColorFactor": [0.5, 0.5, 0.5, 1],
               "metallicFactor": 0, "roughnessFactor": 1}}])";
  };
  writeGltfFile(root_ / "single.gltf", material(false));
  writeGltfFile(root_ / "double.gltf", material(true));
  const std::string settings = "width: 32, height: 32, spp: 64, max_bounces: 0";
  writeScene("{type: gltf, file: single.gltf, y_up_to_z_up: true}", settings);
  writeScene("{type: gltf, file: double.gltf, y_up_to_z_up: true}", settings,
             "environment: {color: [1, 1, 1]}\n", "double.yaml");
  // The quad, turned z-up, faces -y: the camera at +y sees its back.
  writeFile(root_ / "path.yaml", kFrontPath);
  ASSERT_EQ(render(work_ / "front").status, 0);
  writeFile(root_ / "path.yaml",
            "fps: 10\nframes: 2\ncurve: {type: bezier, points: [[0.001, 3, 0], [-0.001, 3, 0]]}\n"
            "camera: {look: {at: [0, 0, 0]}, fov: 50}\n");
  ASSERT_EQ(render(work_ / "back").status, 0);
  ASSERT_EQ(render(work_ / "double", {}, "double.yaml").status, 0);
  const Frame front = readFrame(work_ / "front" / "f_000.exr");
  const Frame back = readFrame(work_ / "back" / "f_000.exr");
  const Frame twoSided = readFrame(work_ / "double" / "f_000.exr");
  for (int q = 0; q < 4; ++q) {
    EXPECT_NEAR(quadrantMean(front, q % 2, q / 2, 0), 0.5, 0.05);
    EXPECT_NEAR(quadrantMean(twoSided, q % 2, q / 2, 0), 0.5, 0.05);
    for (const auto& [x, y] : quadrantPixels(q % 2, q / 2))
      EXPECT_EQ(back.at(x, y, 0), 1.0f) << "pixel " << x << "," << y << " shows the back";
  }
}

// A bumped plane under a sun: each quadrant of the normal map tilts the normal 30 degrees
// toward +x, -x, +y or -y (glTF's tangent space: x along u, y toward the image's top), and
// the Lambertian radiance a E max(0, n'.l) / pi follows the decoded normal n' exactly.
TEST_F(GltfRender, NormalMapsBendTheShadingNormalAsTheMapSays) {
  const double tilt = 30.0 * std::numbers::pi / 180.0;
  const auto encode = [](double v) { return (unsigned char)std::lround((v + 1.0) * 0.5 * 255.0); };
  const double s = std::sin(tilt), c = std::cos(tilt);
  // Quadrants: top-left +x, top-right -x, bottom-left +y, bottom-right -y.
  const double normals[4][3] = {{s, 0, c}, {-s, 0, c}, {0, s, c}, {0, -s, c}};
  writePng(root_ / "bumps.png", 64, 3, [&](int x, int y) -> std::vector<unsigned char> {
    const double* n = normals[(y >= 32 ? 2 : 0) + (x >= 32 ? 1 : 0)];
    return {encode(n[0]), encode(n[1]), encode(n[2])};
  });
  writeGltfFile(root_ / "bumpy.gltf", R"([{"name": "bumpy", "normalTexture": {"index": 0},
      "pbrMetallicRoughness": {"baseColorFactor": [0.5, 0.5, 0.5, 1], "metallicFactor": 0,
                               "roughnessFactor": 1}}])",
                R"([{"uri": "bumps.png"}])");
  // The quad in its own coordinates: the xy plane, facing +z; u along +x, the image's top
  // toward +y. A sun 40 degrees from the zenith, from azimuth 30 degrees; no sky.
  const double phi = 40.0 * std::numbers::pi / 180.0, beta = 30.0 * std::numbers::pi / 180.0;
  const double l[3] = {std::sin(phi) * std::cos(beta), std::sin(phi) * std::sin(beta),
                       std::cos(phi)};
  writeScene("{type: gltf, file: bumpy.gltf}",
             "width: 32, height: 32, spp: 4, max_bounces: 0, background: [0, 0, 0]",
             "lights:\n  - {type: sun, direction: [" + std::to_string(-l[0]) + ", " +
                 std::to_string(-l[1]) + ", " + std::to_string(-l[2]) +
                 "], intensity: 3, angle: 0}\n");
  writeFile(root_ / "path.yaml",
            "fps: 10\nframes: 2\ncurve: {type: bezier, points: [[-0.001, 0, 3], [0.001, 0, 3]]}\n"
            "camera: {look: {at: [0, 0, 0]}, fov: 50, up: [0, 1, 0]}\n");
  const RunResult r = render(work_);
  ASSERT_EQ(r.status, 0) << describe(r);
  const Frame frame = readFrame(work_ / "f_000.exr");
  // std::to_string's 6 decimals are the direction the renderer got.
  double d[3] = {std::stod(std::to_string(-l[0])), std::stod(std::to_string(-l[1])),
                 std::stod(std::to_string(-l[2]))};
  const double dl = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  for (int q = 0; q < 4; ++q) {
    double n[3], length = 0.0;
    for (int k = 0; k < 3; ++k) {
      n[k] = 2.0 * (encode(normals[q][k]) / 255.0) - 1.0;  // as flypath decodes the 8 bits
      length += n[k] * n[k];
    }
    double cosine = 0.0;
    for (int k = 0; k < 3; ++k) cosine += -n[k] / std::sqrt(length) * d[k] / dl;
    const double expected = 0.5 * 3.0 * cosine / std::numbers::pi;
    for (const auto& [x, y] : quadrantPixels(q % 2, q / 2))
      EXPECT_NEAR(frame.at(x, y, 0), expected, 2e-3 * expected)
          << "quadrant " << q << " pixel " << x << "," << y;
  }
}

// metallicRoughnessTexture: green scales roughness, blue metallic. Its halves render exactly
// as the untextured materials with those factors (the same random numbers per pixel).
TEST_F(GltfRender, MetallicRoughnessMapScalesTheFactors) {
  writePng(root_ / "mr.png", 64, 3, [](int x, int) -> std::vector<unsigned char> {
    return x < 32 ? std::vector<unsigned char>{0, 255, 0} : std::vector<unsigned char>{0, 255, 255};
  });
  const auto material = [](const std::string& metallic, bool map) {
    return R"([{"name": "m", "pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.5, 0.2, 1],
        "metallicFactor": )" +
           metallic + R"(, "roughnessFactor": 1)" +
           (map ? R"(, "metallicRoughnessTexture": {"index": 0})" : "") + "}}]";
  };
  writeGltfFile(root_ / "mapped.gltf", material("1", true), R"([{"uri": "mr.png"}])");
  writeGltfFile(root_ / "dielectric.gltf", material("0", false));
  writeGltfFile(root_ / "metal.gltf", material("1", false));
  const std::string settings = "width: 32, height: 32, spp: 8, max_bounces: 2";
  writeScene("{type: gltf, file: mapped.gltf, y_up_to_z_up: true}", settings);
  writeScene("{type: gltf, file: dielectric.gltf, y_up_to_z_up: true}", settings,
             "environment: {color: [1, 1, 1]}\n", "dielectric.yaml");
  writeScene("{type: gltf, file: metal.gltf, y_up_to_z_up: true}", settings,
             "environment: {color: [1, 1, 1]}\n", "metal.yaml");
  writeFile(root_ / "path.yaml", kFrontPath);
  ASSERT_EQ(render(work_ / "mapped").status, 0);
  ASSERT_EQ(render(work_ / "dielectric", {}, "dielectric.yaml").status, 0);
  ASSERT_EQ(render(work_ / "metal", {}, "metal.yaml").status, 0);
  const Frame mapped = readFrame(work_ / "mapped" / "f_000.exr");
  const Frame dielectric = readFrame(work_ / "dielectric" / "f_000.exr");
  const Frame metal = readFrame(work_ / "metal" / "f_000.exr");
  double difference = 0.0;
  for (int q = 0; q < 4; ++q)
    for (const auto& [x, y] : quadrantPixels(q % 2, q / 2))
      for (int ch = 0; ch < 3; ++ch) {
        const Frame& reference = q % 2 == 0 ? dielectric : metal;
        EXPECT_NEAR(mapped.at(x, y, ch), reference.at(x, y, ch), 2e-3 * reference.at(x, y, ch))
            << "pixel " << x << "," << y;
        difference += std::abs(dielectric.at(x, y, ch) - metal.at(x, y, ch));
      }
  EXPECT_GT(difference, 1.0);  // the two references differ: the comparison means something
}

// emissiveTexture x emissiveFactor x KHR_materials_emissive_strength, seen directly: the
// texture's decoded sRGB times 2, to the half float's precision.
TEST_F(GltfRender, EmissiveTextureTimesFactorAndStrength) {
  writePng(root_ / "quadrants.png", 64, 3, quadrantTexel);
  writeGltfFile(root_ / "glow.gltf", R"([{"name": "glow", "emissiveFactor": [1, 1, 1],
      "emissiveTexture": {"index": 0},
      "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 2}},
      "pbrMetallicRoughness": {"baseColorFactor": [0, 0, 0, 1], "metallicFactor": 0}}])",
                R"([{"uri": "quadrants.png"}])", R"([{"mesh": 0}])", "[0]",
                R"("extensionsUsed": ["KHR_materials_emissive_strength"],)");
  writeScene("{type: gltf, file: glow.gltf, y_up_to_z_up: true}",
             "width: 32, height: 32, spp: 4, max_bounces: 0, background: [0, 0, 0]", "");
  writeFile(root_ / "path.yaml", kFrontPath);
  const RunResult r = render(work_);
  ASSERT_EQ(r.status, 0) << describe(r);
  const Frame frame = readFrame(work_ / "f_000.exr");
  const double expected[4][3] = {
      {2, 0, 0}, {0, 2, 0}, {0, 0, 2}, {2 * kGrey128, 2 * kGrey128, 2 * kGrey128}};
  for (int q = 0; q < 4; ++q)
    for (const auto& [x, y] : quadrantPixels(q % 2, q / 2))
      for (int ch = 0; ch < 3; ++ch)
        EXPECT_NEAR(frame.at(x, y, ch), expected[q][ch], 1e-3) << q << " " << x << "," << y;
}

// The whole-scene object: one object per node, named after it, each placed by its node's
// world transform, then y_up_to_z_up, then the object's transform; no materials: section.
TEST_F(GltfRender, GltfObjectKeepsItsNodesAndPlacesThem) {
  const std::string nodes = R"([
    {"name": "base", "translation": [1, 2, 3], "rotation": [0, 0, 0.70710678118654752, 0.70710678118654752],
     "scale": [2, 2, 2], "children": [1]},
    {"name": "arm", "matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0.5, 0, 0, 1], "mesh": 0},
    {"name": "twin", "translation": [0, 0, -4], "mesh": 0}])";
  writeGltfFile(root_ / "rig.gltf", R"([{"name": "paint", "doubleSided": true}])", "[]", nodes,
                "[0, 2]");
  writeFile(root_ / "scene.yaml",
            "objects:\n  - {type: gltf, name: rig, file: rig.gltf, y_up_to_z_up: true,\n"
            "     transform: {translate: [10, 0, 0]}}\n");
  const RunResult r = run({"tessellate", (root_ / "scene.yaml").string(), "-o",
                           (work_ / "rig.obj").string(), "--ascii"});
  ASSERT_EQ(r.status, 0) << describe(r);
  EXPECT_NE(r.out.find("rig/arm"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("rig/twin"), std::string::npos) << r.out;
  const std::string obj = readFile(work_ / "rig.obj");
  EXPECT_NE(obj.find("o rig/arm\n"), std::string::npos);
  EXPECT_NE(obj.find("o rig/twin\n"), std::string::npos);
  // arm's (1, 1, 0) -> (-1, 5, 3) by the nodes, (-1, -3, 5) turned z-up, (9, -3, 5) moved;
  // twin's (1, 1, 0) -> (1, 1, -4) -> (1, 4, 1) -> (11, 4, 1). (float32 positions.)
  const auto hasVertex = [&](double x, double y, double z) {
    for (const std::string& line : lines(obj)) {
      if (line.rfind("v ", 0) != 0) continue;
      const auto f = split(line.substr(2), ' ');
      if (f.size() == 3 && std::abs(parseNumber(f[0]) - x) < 1e-5 &&
          std::abs(parseNumber(f[1]) - y) < 1e-5 && std::abs(parseNumber(f[2]) - z) < 1e-5)
        return true;
    }
    return false;
  };
  EXPECT_TRUE(hasVertex(9, -3, 5)) << obj;
  EXPECT_TRUE(hasVertex(11, 4, 1)) << obj;
  EXPECT_TRUE(hasVertex(13, -3, 1));  // arm's (-1, -1, 0) -> (3, 1, 3) -> (3, -3, 1) -> moved
}

// Every glTF map at once, with an environment map: threads 1 and 2 give the same bytes.
TEST_F(GltfRender, EveryMapIsByteIdenticalAcrossThreads) {
  writePng(root_ / "leaf.png", 64, 4, [](int x, int y) -> std::vector<unsigned char> {
    return {(unsigned char)(4 * x), (unsigned char)(4 * y), 90,
            (unsigned char)((x / 8 + y / 8) % 2 ? 255 : 0)};
  });
  writePng(root_ / "bumps.png", 64, 3, [](int x, int y) -> std::vector<unsigned char> {
    return {(unsigned char)(128 + 60 * std::sin(x * 0.4)),
            (unsigned char)(128 + 60 * std::cos(y * 0.3)), 230};
  });
  writePng(root_ / "mr.png", 64, 3, [](int x, int y) -> std::vector<unsigned char> {
    return {0, (unsigned char)(4 * x), (unsigned char)(4 * y)};
  });
  writeGltfFile(root_ / "all.gltf", R"([{"name": "all", "alphaMode": "MASK", "doubleSided": false,
      "normalTexture": {"index": 1, "scale": 0.8}, "emissiveTexture": {"index": 0},
      "emissiveFactor": [0.2, 0.2, 0.2],
      "pbrMetallicRoughness": {"baseColorTexture": {"index": 0}, "metallicRoughnessTexture": {"index": 2}}}])",
                R"([{"uri": "leaf.png"}, {"uri": "bumps.png"}, {"uri": "mr.png"}])");
  {
    std::vector<float> sky(32 * 16 * 3, 0.4f);
    sky[3 * (3 * 32 + 9)] = 400.0f;
    auto out = OIIO::ImageOutput::create((root_ / "sky.exr").string());
    ASSERT_TRUE(out);
    ASSERT_TRUE(
        out->open((root_ / "sky.exr").string(), OIIO::ImageSpec(32, 16, 3, OIIO::TypeDesc::FLOAT)));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, sky.data()));
    ASSERT_TRUE(out->close());
  }
  writeFile(root_ / "scene.yaml",
            "render: {width: 40, height: 24, spp: 4, max_bounces: 3}\n"
            "environment: {file: sky.exr, rotation: 30}\n"
            "objects:\n  - {type: gltf, file: all.gltf, y_up_to_z_up: true}\n"
            "  - {type: sphere, center: [0.3, 0.8, 0], radius: 0.4}\n");
  writeFile(root_ / "path.yaml", kFrontPath);
  ASSERT_EQ(render(work_ / "one", {"--threads", "1", "--frames", "0-1"}).status, 0);
  ASSERT_EQ(render(work_ / "two", {"--threads", "2", "--frames", "0-1"}).status, 0);
  const auto one = contents(work_ / "one");
  EXPECT_EQ(one.size(), 2u);
  EXPECT_EQ(one, contents(work_ / "two"));
}

// --- The real reader: Blender's glTF importer opens the files these tests write ----------

// The glTF files of the tests above as Blender 3.4 imports them (tests/app/
// blender_gltf_check.py): the node tree's vertices where flypath puts them with
// y_up_to_z_up (Blender turns y-up to z-up the same way), and the materials' cut-out,
// culling, images, normal map and texture transform. Skips without Blender
// (FLYPATH_BLENDER names another binary).
TEST_F(GltfRender, BlenderImportsTheGltfFilesAsFlypathReadsThem) {
  const char* named = std::getenv("FLYPATH_BLENDER");
  const std::string blender = named ? named : "blender";
  if (std::system(("command -v " + shellQuote(blender) + " >/dev/null 2>&1").c_str()) != 0)
    GTEST_SKIP() << "Blender is not installed (apt-get install blender, or set FLYPATH_BLENDER); "
                    "the glTF files were not opened in Blender";
  const std::string nodes = R"([
    {"name": "base", "translation": [1, 2, 3], "rotation": [0, 0, 0.70710678118654752, 0.70710678118654752],
     "scale": [2, 2, 2], "children": [1]},
    {"name": "arm", "matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0.5, 0, 0, 1], "mesh": 0},
    {"name": "twin", "translation": [0, 0, -4], "mesh": 0}])";
  writeGltfFile(root_ / "rig.gltf", R"([{"name": "paint", "doubleSided": true}])", "[]", nodes,
                "[0, 2]");
  writePng(root_ / "leaf.png", 64, 4, [](int x, int) -> std::vector<unsigned char> {
    return {200, 100, 50, (unsigned char)(x < 32 ? 0 : 255)};
  });
  writePng(root_ / "bumps.png", 64, 3, [](int, int) -> std::vector<unsigned char> {
    return {150, 128, 240};
  });
  writeGltfFile(root_ / "leaf.gltf", R"([{"name": "leaf", "alphaMode": "MASK", "alphaCutoff": 0.3,
      "normalTexture": {"index": 1},
      "pbrMetallicRoughness": {"baseColorTexture": {"index": 0, "extensions":
          {"KHR_texture_transform": {"offset": [0.5, 0]}}}}}])",
                R"([{"uri": "leaf.png"}, {"uri": "bumps.png"}])", R"([{"mesh": 0}])", "[0]",
                R"("extensionsUsed": ["KHR_texture_transform"],)");
  const std::string command =
      shellQuote(blender) + " -b --factory-startup --python " +
      shellQuote(std::string(FLYPATH_SOURCE_DIR) + "/tests/app/blender_gltf_check.py") + " -- " +
      shellQuote((root_ / "rig.gltf").string()) + " " + shellQuote((root_ / "leaf.gltf").string()) +
      " > " + shellQuote((root_ / "io" / "blender.txt").string()) + " 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << readFile(root_ / "io" / "blender.txt");
  std::vector<nlohmann::json> reports;
  for (const std::string& line : lines(readFile(root_ / "io" / "blender.txt")))
    if (line.rfind("FLYPATH_GLTF ", 0) == 0)
      reports.push_back(nlohmann::json::parse(line.substr(13)));
  ASSERT_EQ(reports.size(), 2u) << readFile(root_ / "io" / "blender.txt");

  // The node tree: Blender's world-space vertices are flypath's (y_up_to_z_up: true).
  std::map<std::string, nlohmann::json> objects;
  for (const nlohmann::json& object : reports[0]["objects"]) objects[object["name"]] = object;
  ASSERT_EQ(objects.size(), 2u) << reports[0].dump();
  const auto hasVertex = [](const nlohmann::json& object, double x, double y, double z) {
    for (const nlohmann::json& v : object["vertices"])
      if (std::abs(v[0].get<double>() - x) < 1e-5 && std::abs(v[1].get<double>() - y) < 1e-5 &&
          std::abs(v[2].get<double>() - z) < 1e-5)
        return true;
    return false;
  };
  ASSERT_TRUE(objects.count("arm") && objects.count("twin")) << reports[0].dump();
  EXPECT_TRUE(hasVertex(objects["arm"], -1, -3, 5)) << objects["arm"].dump();
  EXPECT_TRUE(hasVertex(objects["arm"], 3, -3, 1)) << objects["arm"].dump();
  EXPECT_TRUE(hasVertex(objects["twin"], 1, 4, 1)) << objects["twin"].dump();
  EXPECT_EQ(reports[0]["materials"][0]["backface_culling"], false);  // doubleSided true

  // The material: a cut-out at 0.3, culled back faces, both images, a normal map node and
  // the texture transform's mapping node.
  ASSERT_EQ(reports[1]["materials"].size(), 1u) << reports[1].dump();
  const nlohmann::json& leaf = reports[1]["materials"][0];
  EXPECT_EQ(leaf["blend_method"], "CLIP");
  EXPECT_NEAR(leaf["alpha_threshold"].get<double>(), 0.3, 1e-6);
  EXPECT_EQ(leaf["backface_culling"], true);
  EXPECT_EQ(leaf["images"].size(), 2u) << leaf.dump();
  EXPECT_EQ(leaf["image_sizes"], nlohmann::json::parse("[[64, 64]]")) << leaf.dump();
  EXPECT_EQ(leaf["normal_map"], true);
  EXPECT_EQ(leaf["mapping"], true);
}

// --- Bad input: located errors, exit 2, nothing written ----------------------------------

TEST_F(GltfRender, RequiredDracoCompressionExitsWith2AndWritesNothing) {
  writeGltfFile(root_ / "draco.gltf", R"([{"name": "d"}])", "[]", R"([{"mesh": 0}])", "[0]",
                R"("extensionsUsed": ["KHR_draco_mesh_compression"],
  "extensionsRequired": ["KHR_draco_mesh_compression"],)");
  writeScene("{type: gltf, file: draco.gltf}", "width: 8, height: 8");
  writeFile(root_ / "path.yaml", kFrontPath);
  const RunResult r = render(work_);
  EXPECT_EQ(r.status, 2) << describe(r);
  const std::string file = (root_ / "draco.gltf").string();
  EXPECT_EQ(r.err, file + ":4:26: error: the glTF file '" + file +
                       "' requires the extension 'KHR_draco_mesh_compression' (compressed "
                       "geometry), which flypath cannot read; it reads files that require "
                       "KHR_materials_emissive_strength, KHR_texture_transform or nothing, so "
                       "export the file without 'KHR_draco_mesh_compression'\n");
  EXPECT_TRUE(contents(work_).empty());
}

TEST_F(GltfRender, BrokenGltfJsonExitsWith2AndWritesNothing) {
  writeFile(root_ / "broken.gltf",
            "{\n  \"asset\": {\"version\": \"2.0\"},\n  \"nodes\": [{]\n}\n");
  writeScene("{type: mesh, file: broken.gltf}", "width: 8, height: 8");
  writeFile(root_ / "path.yaml", kFrontPath);
  const RunResult r = render(work_);
  EXPECT_EQ(r.status, 2) << describe(r);
  EXPECT_EQ(r.err, (root_ / "broken.gltf").string() +
                       ":3:14: error: the glTF file is not valid JSON: syntax error while parsing "
                       "object key - unexpected ']'; expected string literal; a .gltf is one JSON "
                       "object (glTF 2.0)\n");
  EXPECT_TRUE(contents(work_).empty());
}

TEST_F(GltfRender, MissingNormalMapExitsWith2AndWritesNothing) {
  writeGltfFile(root_ / "quad.gltf", R"([{"name": "bumpy", "normalTexture": {"index": 0}}])",
                R"([{"uri": "maps/normal.png"}])");
  writeScene("{type: gltf, file: quad.gltf}", "width: 8, height: 8");
  writeFile(root_ / "path.yaml", kFrontPath);
  const RunResult r = render(work_);
  EXPECT_EQ(r.status, 2) << describe(r);
  EXPECT_EQ(r.err, (root_ / "scene.yaml").string() + ":4:5: error: the mesh file '" +
                       (root_ / "quad.gltf").string() +
                       "': material 'bumpy' names the texture 'maps/normal.png', which does not "
                       "exist (looked for " +
                       (root_ / "maps/normal.png").string() +
                       "; texture paths are relative to the mesh file)\n");
  EXPECT_TRUE(contents(work_).empty());
}

TEST_F(GltfRender, GltfObjectOfAnObjFileIsALocatedError) {
  writeFile(root_ / "tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  writeScene("{type: gltf, file: tri.obj}", "width: 8, height: 8");
  writeFile(root_ / "path.yaml", kFrontPath);
  const RunResult r = render(work_);
  EXPECT_EQ(r.status, 2) << describe(r);
  EXPECT_EQ(r.err, (root_ / "scene.yaml").string() +
                       ":4:24: error: objects[0].file 'tri.obj' is not a glTF file; a gltf object "
                       "takes a .gltf or .glb file (OBJ and PLY files are type: mesh)\n");
  EXPECT_TRUE(contents(work_).empty());
}

// Settings-safe resume covers the files a scene pulls in: a glTF's buffer and image, an OBJ's
// MTL file and its map_Kd texture, a texture the scene's materials name. Each is in the
// manifest, by its path from the scene's folder; editing any one makes --resume refuse,
// naming it, and touches nothing; the file as it was resumes again.
TEST_F(GltfRender, ResumeRefusesWhenAFileTheScenePullsInIsEdited) {
  fs::create_directories(root_ / "maps");
  writePng(root_ / "maps" / "checker.png", 64, 3, quadrantTexel);
  const auto flat = [](unsigned char v) {
    return [v](int, int) -> std::vector<unsigned char> { return {v, v, v}; };
  };
  writePng(root_ / "wood.png", 8, 3, flat(200));
  writePng(root_ / "tile.png", 8, 3, flat(60));
  const float white[4] = {1, 1, 1, 1};
  writeGltfQuad(root_ / "quad.gltf", "maps/checker.png", white);
  writeFile(root_ / "tri.obj",
            "mtllib tri.mtl\nv -1 -1 -2\nv 1 -1 -2\nv 0 1 -2\nvt 0 0\nvt 1 0\nvt 0.5 1\n"
            "usemtl wood\nf 1/1 2/2 3/3\n");
  writeFile(root_ / "tri.mtl", "newmtl wood\nKd 1 1 1\nmap_Kd wood.png\n");
  writeFile(root_ / "scene.yaml", R"(render: {width: 16, height: 16, spp: 1, max_bounces: 1}
environment: {color: [1, 1, 1]}
materials:
  tiled: {color: {texture: tile.png}}
objects:
  - {type: gltf, name: quad, file: quad.gltf, y_up_to_z_up: true}
  - {type: mesh, file: tri.obj, y_up_to_z_up: true}
  - {type: plane, point: [0, 3, 0], normal: [0, -1, 0], size: 10, material: tiled}
)");
  writeFile(root_ / "path.yaml", kFrontPath);
  const fs::path folder = work_ / "frames";
  const std::vector<std::string> frames = {"--frames", "0-1"};
  ASSERT_EQ(render(folder, frames, "scene.yaml", "f_###.png").status, 0);
  const std::string manifest = readFile(folder / ".flypath-manifest.json");
  for (const char* input :
       {"\"buffer quad.bin\"", "\"texture maps/checker.png\"", "\"material library tri.mtl\"",
        "\"texture wood.png\"", "\"texture tile.png\""})
    EXPECT_NE(manifest.find(input), std::string::npos) << input << " in\n" << manifest;

  std::vector<std::string> resume = frames;
  resume.push_back("--resume");
  struct Edit {
    fs::path file;
    std::string name;  // as the refusal names it
    std::function<void()> edit;
  };
  const std::vector<Edit> edits = {
      {root_ / "quad.bin", "buffer quad.bin",
       [&] {
         // The quad's first vertex moved: a different mesh in the same buffer layout.
         std::string bin = readFile(root_ / "quad.bin");
         bin[0] ^= 0x01;
         writeFile(root_ / "quad.bin", bin);
       }},
      {root_ / "maps" / "checker.png", "texture maps/checker.png",
       [&] { writePng(root_ / "maps" / "checker.png", 64, 3, flat(10)); }},
      {root_ / "tri.mtl", "material library tri.mtl",
       [&] { writeFile(root_ / "tri.mtl", "newmtl wood\nKd 0.5 1 1\nmap_Kd wood.png\n"); }},
      {root_ / "wood.png", "texture wood.png",
       [&] { writePng(root_ / "wood.png", 8, 3, flat(90)); }},
      {root_ / "tile.png", "texture tile.png",
       [&] { writePng(root_ / "tile.png", 8, 3, flat(250)); }},
  };
  const std::map<std::string, std::string> before = contents(folder);
  ASSERT_EQ(before.size(), 2u);
  for (const Edit& e : edits) {
    const std::string original = readFile(e.file);
    e.edit();
    ASSERT_NE(readFile(e.file), original) << e.name;
    const RunResult refused = render(folder, resume, "scene.yaml", "f_###.png");
    EXPECT_EQ(refused.status, 2) << e.name << "\n" << describe(refused);
    const std::string expected = (folder / ".flypath-manifest.json").string() +
                                 ": error: the frames in this folder were rendered with other "
                                 "settings: the " +
                                 e.name + "'s contents (fingerprint ";
    EXPECT_EQ(refused.err.substr(0, expected.size()), expected) << refused.err;
    EXPECT_EQ(lines(refused.err).size(), 1u) << refused.err;
    EXPECT_TRUE(contents(folder) == before) << e.name;
    EXPECT_EQ(readFile(folder / ".flypath-manifest.json"), manifest);
    writeFile(e.file, original);
    const RunResult resumed = render(folder, resume, "scene.yaml", "f_###.png");
    EXPECT_EQ(resumed.status, 0) << e.name << "\n" << describe(resumed);
  }
}

}  // namespace
}  // namespace flypath::testing
