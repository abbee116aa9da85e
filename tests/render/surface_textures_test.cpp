// render/surface_textures.h and render/tangent_frames.h: KHR_texture_transform's matrix on the
// extension's own example, MikkTSpace-style tangents on planes (tilted, mirrored), and the
// shading normal a normal map gives at texel centres of a tilted plane, front and back.

#include "render/surface_textures.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "render/tangent_frames.h"

namespace flypath::render {
namespace {

namespace fs = std::filesystem;

glm::vec2 lookupAt(const ShadingMaterial::UvMap& map, glm::vec2 uv) {
  return glm::vec2(map.m[0] * uv.x + map.m[1] * uv.y + map.m[2],
                   map.m[3] * uv.x + map.m[4] * uv.y + map.m[5]);
}

TEST(UvMap, IdentityIsTheFlipOfV) {
  const ShadingMaterial::UvMap map = uvMap(scene::Material::TextureTransform{});
  EXPECT_EQ(lookupAt(map, {0.25f, 0.25f}), glm::vec2(0.25f, 0.75f));
}

// The extension's example: "offset [0, 1], rotation pi/2, scale [0.5, 0.5] uses only the
// lower left quadrant of the image, rotated clockwise 90 degrees". glTF's (u, v) corners (v
// down) are the mesh's (u, 1 - v).
TEST(UvMap, TheExtensionsExampleTakesTheLowerLeftQuadrant) {
  scene::Material::TextureTransform transform;
  transform.offset = {0.0, 1.0};
  transform.rotation = std::numbers::pi / 2;
  transform.scale = {0.5, 0.5};
  const ShadingMaterial::UvMap map = uvMap(transform);
  const auto at = [&](float u, float vGltf) { return lookupAt(map, {u, 1.0f - vGltf}); };
  const auto near = [](glm::vec2 a, glm::vec2 b) { return glm::length(a - b) < 1e-6f; };
  EXPECT_TRUE(near(at(0, 0), {0.0f, 1.0f}));  // bottom-left corner of the image
  EXPECT_TRUE(near(at(1, 0), {0.0f, 0.5f}));  // up its left edge
  EXPECT_TRUE(near(at(0, 1), {0.5f, 1.0f}));  // along its bottom edge
  EXPECT_TRUE(near(at(1, 1), {0.5f, 0.5f}));  // the image's centre
}

// A quad (two triangles) in the plane spanned by `du` and `dv` (the positions' change per
// unit u and v), normal n.
struct Quad {
  std::vector<float> positions, normals, uvs;
  std::vector<std::uint32_t> indices = {0, 1, 2, 0, 2, 3};
};

Quad makeQuad(const glm::vec3& du, const glm::vec3& dv, const glm::vec3& n) {
  Quad q;
  const glm::vec2 uv[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (const glm::vec2& t : uv) {
    const glm::vec3 p = t.x * du + t.y * dv;
    q.positions.insert(q.positions.end(), {p.x, p.y, p.z});
    q.normals.insert(q.normals.end(), {n.x, n.y, n.z});
    q.uvs.insert(q.uvs.end(), {t.x, t.y});
  }
  q.positions.push_back(0.0f);  // Embree's padding
  return q;
}

glm::mat3 tilt() {
  return glm::mat3(glm::rotate(glm::mat4(1.0f), 0.7f, glm::normalize(glm::vec3(1, 2, 3))));
}

TEST(VertexTangents, FollowDpDuWithTheHandednessOfDpDv) {
  const glm::mat3 r = tilt();
  const glm::vec3 du = r * glm::vec3(2, 0, 0), dv = r * glm::vec3(0, 3, 0),
                  n = r * glm::vec3(0, 0, 1);
  Quad q = makeQuad(du, dv, n);
  std::vector<float> t =
      vertexTangents(q.positions.data(), q.normals.data(), q.uvs.data(), 4, q.indices.data(), 2);
  for (int v = 0; v < 4; ++v) {
    EXPECT_LT(glm::length(glm::vec3(t[4 * v], t[4 * v + 1], t[4 * v + 2]) - glm::normalize(du)),
              1e-6f);
    EXPECT_EQ(t[4 * v + 3], 1.0f);
  }
  // Mirrored texture coordinates (v running the other way): the handedness flips.
  Quad mirrored = makeQuad(du, -dv, n);
  std::swap(mirrored.indices[1], mirrored.indices[2]);
  std::swap(mirrored.indices[4], mirrored.indices[5]);
  t = vertexTangents(mirrored.positions.data(), mirrored.normals.data(), mirrored.uvs.data(), 4,
                     mirrored.indices.data(), 2);
  for (int v = 0; v < 4; ++v) EXPECT_EQ(t[4 * v + 3], -1.0f);
}

// A 2 x 2 normal map (binary PPM, 8 bits, read as data) on a tilted quad: at each texel's
// centre the shading normal is the texel's decoded normal carried into the quad's frame
// (tangent dp/du, bitangent dp/dv, normal), and on the back of the face its negative.
TEST(TexturedMaterial, NormalMapGivesTheTexelsNormalInTheTangentFrame) {
  const fs::path file = fs::temp_directory_path() / "flypath_normal_map_test.ppm";
  const unsigned char texels[4][3] = {
      {200, 128, 220}, {60, 100, 230}, {128, 220, 200}, {90, 40, 180}};
  {
    std::ofstream out(file, std::ios::binary);
    out << "P6\n2 2\n255\n";
    out.write(reinterpret_cast<const char*>(texels), sizeof texels);
  }
  image::TextureCache textures;
  const int map = textures.open(file.string(), {}, "the normal map", /*linear=*/true);
  const glm::mat3 r = tilt();
  const glm::vec3 du = r * glm::vec3(1, 0, 0), dv = r * glm::vec3(0, 1, 0),
                  n = r * glm::vec3(0, 0, 1);
  Quad q = makeQuad(du, dv, n);
  const std::vector<float> tangents =
      vertexTangents(q.positions.data(), q.normals.data(), q.uvs.data(), 4, q.indices.data(), 2);
  GeometryRecord g;
  g.positions = q.positions.data();
  g.indices = q.indices.data();
  g.normals = q.normals.data();
  g.uvs = q.uvs.data();
  g.tangents = tangents.data();
  g.primitiveCount = 2;
  ShadingMaterial material = makeShadingMaterial(scene::Material{}, "test");
  material.normalTexture = map;
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i) {
      // The texel's centre: s = u, t = 1 - v (rows from the top).
      const float u = (i + 0.5f) / 2.0f, v = 1.0f - (j + 0.5f) / 2.0f;
      // Barycentrics in triangle (0, 1, 2) where u >= v, else in (0, 2, 3).
      const std::uint32_t prim = u >= v ? 0 : 1;
      const float b1 = u >= v ? u - v : u, b2 = u >= v ? v : v - u;
      const unsigned char* t = texels[2 * j + i];
      const glm::vec3 decoded = glm::normalize(glm::vec3(
          2.0f * t[0] / 255.0f - 1.0f, 2.0f * t[1] / 255.0f - 1.0f, 2.0f * t[2] / 255.0f - 1.0f));
      const glm::vec3 expected = r * decoded;
      glm::vec3 ns = n;
      texturedMaterial(textures, material, g, prim, b1, b2, 0.0f, n, ns);
      EXPECT_LT(glm::length(ns - expected), 2e-5f) << "texel " << i << "," << j;
      glm::vec3 back = -n;
      texturedMaterial(textures, material, g, prim, b1, b2, 0.0f, -n, back);
      EXPECT_LT(glm::length(back + expected), 2e-5f) << "back of texel " << i << "," << j;
    }
  fs::remove(file);
}

}  // namespace
}  // namespace flypath::render
