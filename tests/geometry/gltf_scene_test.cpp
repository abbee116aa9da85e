// glTF files as scenes (geometry::importGltfScene): the node tree's transforms against
// positions computed by hand, the materials' glTF values read from the JSON, and the checks
// that come before Assimp (JSON syntax, version, required extensions) with their whole texts.

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "core/error.h"
#include "geometry/gltf_facts.h"
#include "geometry/mesh_import.h"
#include "support/gltf_quad.h"

namespace flypath::geometry {
namespace {

namespace fs = std::filesystem;

class GltfScene : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = fs::temp_directory_path() /
              ("flypath_gltf_scene_" +
               std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(folder_);
    fs::create_directories(folder_);
  }
  void TearDown() override { fs::remove_all(folder_); }

  // The whole text of the error importing `file` throws, or "no error".
  std::string errorOf(const fs::path& file) const {
    try {
      importGltfScene(file, where_);
    } catch (const Error& e) {
      return e.what();
    }
    return "no error";
  }

  fs::path folder_;
  const SourceLoc where_{"s.yaml", 4, 5};
};

constexpr char kPlainMaterial[] = R"([{"name": "plain"}])";

// True when `mesh` has a vertex within 1e-6 of `p`.
bool hasVertex(const TriangleMesh& mesh, const glm::dvec3& p) {
  for (const glm::dvec3& q : mesh.positions)
    if (glm::length(q - p) < 1e-6) return true;
  return false;
}

// A parent with translation, rotation (a quaternion: 90 degrees about z) and scale, a child
// with a matrix holding the mesh, and a second root using the same mesh: each vertex lands at
// T R S M v, computed here by hand.
TEST_F(GltfScene, NodeTransformsComposeFromTheRootDown) {
  const std::string nodes = R"([
    {"name": "base", "translation": [1, 2, 3], "rotation": [0, 0, 0.70710678118654752, 0.70710678118654752],
     "scale": [2, 2, 2], "children": [1]},
    {"name": "arm", "matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0.5, 0, 0, 1], "mesh": 0},
    {"name": "twin", "translation": [0, 0, -4], "mesh": 0}])";
  testing::writeGltfFile(folder_ / "nodes.gltf", kPlainMaterial, "[]", nodes, "[0, 2]");
  const ImportedModel model = importGltfScene(folder_ / "nodes.gltf", where_);
  ASSERT_EQ(model.parts.size(), 2u);
  EXPECT_EQ(model.parts[0].node, "arm");
  EXPECT_EQ(model.parts[1].node, "twin");
  // arm: M moves x by 0.5, S doubles, R takes (x, y) to (-y, x), T adds (1, 2, 3):
  // (1, 1, 0) -> (1.5, 1, 0) -> (3, 2, 0) -> (-2, 3, 0) -> (-1, 5, 3), and so on.
  const TriangleMesh& arm = model.parts[0].mesh;
  EXPECT_EQ(arm.positions.size(), 4u);
  EXPECT_TRUE(hasVertex(arm, {-1, 5, 3}));
  EXPECT_TRUE(hasVertex(arm, {3, 1, 3}));   // (-1, -1, 0)
  EXPECT_TRUE(hasVertex(arm, {3, 5, 3}));   // (1, -1, 0): (1.5, -1) -> (3, -2) -> (2, 3)
  EXPECT_TRUE(hasVertex(arm, {-1, 1, 3}));  // (-1, 1, 0): (-0.5, 1) -> (-1, 2) -> (-2, -1)
  for (const glm::dvec3& n : arm.normals) EXPECT_LT(glm::length(n - glm::dvec3(0, 0, 1)), 1e-6);
  const TriangleMesh& twin = model.parts[1].mesh;
  EXPECT_TRUE(hasVertex(twin, {1, 1, -4}));
  EXPECT_TRUE(hasVertex(twin, {-1, -1, -4}));

  // y_up_to_z_up turns the placed vertices: (x, y, z) -> (x, -z, y).
  const ImportedModel turned = importGltfScene(folder_ / "nodes.gltf", where_, true);
  ASSERT_EQ(turned.parts.size(), 2u);
  EXPECT_TRUE(hasVertex(turned.parts[0].mesh, {-1, -3, 5}));
  EXPECT_TRUE(hasVertex(turned.parts[1].mesh, {1, 4, 1}));
  for (const glm::dvec3& n : turned.parts[0].mesh.normals)
    EXPECT_LT(glm::length(n - glm::dvec3(0, -1, 0)), 1e-6);

  // importModel of the same file: one part, the same placed vertices.
  const ImportedModel merged = importModel(folder_ / "nodes.gltf", where_);
  ASSERT_EQ(merged.parts.size(), 1u);
  EXPECT_TRUE(hasVertex(merged.parts[0].mesh, {-1, 5, 3}));
  EXPECT_TRUE(hasVertex(merged.parts[0].mesh, {1, 1, -4}));
}

// Every value of glTF's metallic-roughness material flypath reads, as the file writes it.
TEST_F(GltfScene, MaterialsCarryTheirMapsAlphaSidednessAndTransforms) {
  for (const char* name : {"color.png", "mr.png", "normal.png", "glow.png"})
    std::ofstream(folder_ / name) << "not read by the importer";
  const std::string materials = R"([{"name": "leaf",
    "pbrMetallicRoughness": {"baseColorFactor": [1, 1, 1, 0.75], "metallicFactor": 0.5, "roughnessFactor": 0.25,
      "baseColorTexture": {"index": 0, "extensions": {"KHR_texture_transform":
        {"offset": [0.5, 0], "rotation": 0.25, "scale": [2, 3]}}},
      "metallicRoughnessTexture": {"index": 1}},
    "normalTexture": {"index": 2, "scale": 0.5},
    "emissiveTexture": {"index": 3}, "emissiveFactor": [1, 0.5, 0.25],
    "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 4}},
    "alphaMode": "MASK", "alphaCutoff": 0.3, "doubleSided": true}])";
  const std::string images =
      R"([{"uri": "color.png"}, {"uri": "mr.png"}, {"uri": "normal.png"}, {"uri": "glow.png"}])";
  testing::writeGltfFile(
      folder_ / "leaf.gltf", materials, images, R"([{"mesh": 0}])", "[0]",
      R"("extensionsUsed": ["KHR_texture_transform", "KHR_materials_emissive_strength"],
  "extensionsRequired": ["KHR_texture_transform"],)");
  const ImportedModel model = importGltfScene(folder_ / "leaf.gltf", where_);
  ASSERT_EQ(model.materials.size(), 1u);
  const ImportedMaterial& m = model.materials[0];
  EXPECT_EQ(m.name, "leaf");
  EXPECT_EQ(fs::path(m.colorTexture), folder_ / "color.png");
  EXPECT_EQ(fs::path(m.metallicRoughnessTexture), folder_ / "mr.png");
  EXPECT_EQ(fs::path(m.normalTexture), folder_ / "normal.png");
  EXPECT_EQ(fs::path(m.emissionTexture), folder_ / "glow.png");
  EXPECT_DOUBLE_EQ(m.metallic, 0.5);
  EXPECT_DOUBLE_EQ(m.roughness, 0.25);
  EXPECT_EQ(m.emission, glm::dvec3(4, 2, 1));  // emissiveFactor x emissiveStrength
  EXPECT_EQ(m.alpha, 0.75);
  EXPECT_EQ(m.alphaMode, AlphaMode::Mask);
  EXPECT_DOUBLE_EQ(m.alphaCutoff, 0.3);
  EXPECT_TRUE(m.doubleSided);
  EXPECT_EQ(m.normalScale, 0.5);
  EXPECT_EQ(m.colorTransform.offset, glm::dvec2(0.5, 0));
  EXPECT_EQ(m.colorTransform.rotation, 0.25);
  EXPECT_EQ(m.colorTransform.scale, glm::dvec2(2, 3));
  EXPECT_TRUE(m.normalTransform.identity());

  // The specification's defaults: opaque, cutoff 0.5, single-sided, no transform.
  testing::writeGltfFile(folder_ / "plain.gltf", kPlainMaterial);
  const ImportedMaterial plain = importGltfScene(folder_ / "plain.gltf").materials.at(0);
  EXPECT_EQ(plain.alphaMode, AlphaMode::Opaque);
  EXPECT_EQ(plain.alphaCutoff, 0.5);
  EXPECT_FALSE(plain.doubleSided);
  EXPECT_TRUE(plain.colorTransform.identity());
  EXPECT_EQ(plain.emission, glm::dvec3(0.0));
}

TEST_F(GltfScene, BrokenJsonIsAnErrorAtItsLineAndColumn) {
  const fs::path file = folder_ / "broken.gltf";
  std::ofstream(file) << "{\n  \"asset\": {\"version\": \"2.0\"},\n  \"meshes\": [,]\n}\n";
  EXPECT_EQ(errorOf(file), file.string() +
                               ":3:14: error: the glTF file is not valid JSON: syntax error while "
                               "parsing value - unexpected ','; expected '[', '{', or a literal; "
                               "a .gltf is one JSON object (glTF 2.0)");
  std::ofstream(file, std::ios::trunc) << R"({"asset": {"version": "2.0"}, "meshes": [)";
  EXPECT_EQ(errorOf(file), file.string() +
                               ":1:42: error: the glTF file is not valid JSON: syntax error while "
                               "parsing value - unexpected end of input; expected '[', '{', or a "
                               "literal; a .gltf is one JSON object (glTF 2.0)");
}

TEST_F(GltfScene, RequiredGeometryExtensionsAreRefusedWhereTheFileNamesThem) {
  const fs::path file = folder_ / "draco.gltf";
  testing::writeGltfFile(
      file, kPlainMaterial, "[]", R"([{"mesh": 0}])", "[0]",
      R"("extensionsUsed": ["KHR_draco_mesh_compression", "EXT_meshopt_compression"],
  "extensionsRequired": ["KHR_draco_mesh_compression", "EXT_meshopt_compression"],)");
  const std::string tail =
      "which flypath cannot read; it reads files that require KHR_materials_emissive_strength, "
      "KHR_texture_transform or nothing, so export the file without '";
  EXPECT_EQ(errorOf(file),
            file.string() + ":4:26: error: the glTF file '" + file.string() +
                "' requires the extension 'KHR_draco_mesh_compression' (compressed geometry), " +
                tail + "KHR_draco_mesh_compression'\n" + file.string() +
                ":4:56: error: the glTF file '" + file.string() +
                "' requires the extension 'EXT_meshopt_compression' (compressed geometry), " +
                tail + "EXT_meshopt_compression'");
  // Used but not required: the file has an uncompressed fallback, and loads.
  testing::writeGltfFile(file, kPlainMaterial, "[]", R"([{"mesh": 0}])", "[0]",
                         R"("extensionsUsed": ["KHR_draco_mesh_compression"],)");
  EXPECT_EQ(errorOf(file), "no error");
}

TEST_F(GltfScene, OtherVersionsAndFilesAreLocatedErrors) {
  const fs::path file = folder_ / "old.gltf";
  std::ofstream(file) << "{\n  \"asset\": {\"version\": \"1.0\"}\n}\n";
  EXPECT_EQ(errorOf(file), file.string() + ":2:3: error: the glTF file '" + file.string() +
                               "' is glTF version '1.0'; flypath reads glTF 2.0");
  std::ofstream(file, std::ios::trunc) << "[1, 2]";
  EXPECT_EQ(errorOf(file), file.string() + ":1:1: error: the glTF file '" + file.string() +
                               "' holds JSON that is not an object; a glTF file is one JSON "
                               "object with 'asset', 'meshes', 'nodes', ...");
  const fs::path glb = folder_ / "short.glb";
  std::ofstream(glb) << "glTF";
  EXPECT_EQ(errorOf(glb), "s.yaml:4:5: error: the glTF file '" + glb.string() +
                              "' is not a valid .glb: it is shorter than a .glb header (20 bytes)");
  const fs::path obj = folder_ / "tri.obj";
  std::ofstream(obj) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  EXPECT_EQ(errorOf(obj), "s.yaml:4:5: error: the glTF file '" + obj.string() +
                              "' is not a .gltf or .glb file; a gltf object takes glTF 2.0 files "
                              "(use type: mesh for OBJ and PLY)");
}

}  // namespace
}  // namespace flypath::geometry
