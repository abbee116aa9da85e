// glTF files as scenes (geometry::importGltfScene): the node tree's transforms against
// positions computed by hand, the materials' glTF values read from the JSON, and the checks
// that come before Assimp (JSON syntax, version, required extensions) with their whole texts.

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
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

// Assimp 5.2 orders a glTF's materials by first use and drops unused ones, and glTF names may
// be missing or repeated: each part still gets the values of the material its primitive
// names (readScene hands Assimp the materials under index tags, gltf_facts.h).
TEST_F(GltfScene, EachPrimitiveGetsItsOwnMaterialWhateverAssimpsOrder) {
  const std::string materials = R"([{"name": "dup", "alphaMode": "BLEND"},
    {"name": "dup", "doubleSided": true},
    {"alphaMode": "MASK", "alphaCutoff": 0.25}])";
  const std::string nodes =
      R"([{"name": "first", "mesh": 0}, {"name": "second", "mesh": 1, "translation": [0, 0, 5]}])";
  const fs::path file = folder_ / "order.gltf";
  testing::writeGltfFile(file, materials, "[]", nodes, "[0, 1]");
  // Two meshes: the first node's uses material 2, the second's material 1; 0 is unused.
  std::string json;
  {
    std::ifstream in(file);
    json.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  const std::string one = R"("indices": 3, "material": 0}]}])";
  const std::size_t at = json.find(one);
  ASSERT_NE(at, std::string::npos);
  json.replace(at, one.size(),
               R"("indices": 3, "material": 2}]},
    {"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2},
                     "indices": 3, "material": 1}]}])");
  std::ofstream(file, std::ios::trunc) << json;

  const ImportedModel model = importGltfScene(file, where_);
  ASSERT_EQ(model.materials.size(), 2u);  // the unused one is not imported
  ASSERT_EQ(model.parts.size(), 2u);
  EXPECT_EQ(model.parts[0].node, "first");
  EXPECT_EQ(model.parts[1].node, "second");
  const ImportedMaterial& mask = model.materials.at(std::size_t(model.parts[0].material));
  EXPECT_EQ(mask.name, "");
  EXPECT_EQ(mask.alphaMode, AlphaMode::Mask);
  EXPECT_EQ(mask.alphaCutoff, 0.25);
  EXPECT_FALSE(mask.doubleSided);
  const ImportedMaterial& sided = model.materials.at(std::size_t(model.parts[1].material));
  EXPECT_EQ(sided.name, "dup");
  EXPECT_EQ(sided.alphaMode, AlphaMode::Opaque);
  EXPECT_TRUE(sided.doubleSided);

  // type: mesh reads the same file into one part per material, with the same values.
  const ImportedModel merged = importModel(file, where_);
  ASSERT_EQ(merged.parts.size(), 2u);
  for (const MeshPart& part : merged.parts) {
    const ImportedMaterial& m = merged.materials.at(std::size_t(part.material));
    const bool raised = hasVertex(part.mesh, {1, 1, 5});
    EXPECT_EQ(raised, m.doubleSided) << m.name;
    EXPECT_EQ(!raised, m.alphaMode == AlphaMode::Mask) << m.name;
  }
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

// A .glb (binary glTF 2.0: a 12-byte header, the JSON chunk, the BIN chunk) holding the quad
// with its colour image in the BIN chunk too: the JSON is read from its chunk (the material's
// doubleSided and alphaMode come from it), the mesh and the image from the buffer (the image
// written once to $TMPDIR/flypath-textures/, byte for byte); a JSON chunk that does not parse
// is an error at its byte, and a chunk longer than the file is refused before Assimp sees it.
TEST_F(GltfScene, GlbFilesAreReadFromTheirChunks) {
  testing::writeGltfFile(folder_ / "quad.gltf",
                         R"([{"name": "glb", "doubleSided": true, "alphaMode": "MASK",
                             "pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}])",
                         R"([{"bufferView": 4, "mimeType": "image/png"}])");
  std::string json, bin;
  {
    std::ifstream gltfIn(folder_ / "quad.gltf"), binIn(folder_ / "quad.bin", std::ios::binary);
    json.assign(std::istreambuf_iterator<char>(gltfIn), std::istreambuf_iterator<char>());
    bin.assign(std::istreambuf_iterator<char>(binIn), std::istreambuf_iterator<char>());
  }
  ASSERT_EQ(bin.size(), 140u);
  // Stand-in image bytes (the importer does not decode images), 4-byte aligned after the mesh.
  const std::string image = "\x89PNG flypath glb test image bytes";
  const std::string imageOffset = std::to_string(bin.size());
  bin += image;
  const auto replace = [&](const std::string& from, const std::string& to) {
    const std::size_t at = json.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    json.replace(at, from.size(), to);
  };
  // One buffer without a uri (the BIN chunk), and a fifth view for the image.
  replace(R"("byteLength": 140, "uri": "quad.bin")",
          R"("byteLength": )" + std::to_string(bin.size()));
  replace(R"({"buffer": 0, "byteOffset": 128, "byteLength": 12}])",
          R"({"buffer": 0, "byteOffset": 128, "byteLength": 12},
                  {"buffer": 0, "byteOffset": )" +
              imageOffset + R"(, "byteLength": )" + std::to_string(image.size()) + "}]");
  const auto glb = [](std::string chunk, std::string data) {
    while (chunk.size() % 4 != 0) chunk += ' ';
    while (data.size() % 4 != 0) data += '\0';
    std::string out;
    const auto u32 = [&](std::uint32_t v) {
      for (int k = 0; k < 4; ++k) out += char((v >> (8 * k)) & 0xffu);
    };
    out += "glTF";
    u32(2);
    u32(std::uint32_t(12 + 8 + chunk.size() + 8 + data.size()));
    u32(std::uint32_t(chunk.size()));
    u32(0x4E4F534Au);  // JSON
    out += chunk;
    u32(std::uint32_t(data.size()));
    u32(0x004E4942u);  // BIN
    out += data;
    return out;
  };
  fs::remove(folder_ / "quad.bin");  // nothing but the .glb is read
  std::ofstream(folder_ / "quad.glb", std::ios::binary) << glb(json, bin);

  const ImportedModel model = importGltfScene(folder_ / "quad.glb", where_);
  ASSERT_EQ(model.parts.size(), 1u);
  EXPECT_TRUE(hasVertex(model.parts[0].mesh, {1, 1, 0}));
  EXPECT_TRUE(hasVertex(model.parts[0].mesh, {-1, -1, 0}));
  ASSERT_EQ(model.materials.size(), 1u);
  const ImportedMaterial& material = model.materials[0];
  EXPECT_EQ(material.name, "glb");
  EXPECT_TRUE(material.doubleSided);  // from the JSON chunk
  EXPECT_EQ(material.alphaMode, AlphaMode::Mask);
  const fs::path texture = material.colorTexture;
  EXPECT_EQ(texture.parent_path(), fs::temp_directory_path() / "flypath-textures");
  EXPECT_EQ(texture.extension(), ".png");
  std::ifstream written(texture, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(written)),
                          std::istreambuf_iterator<char>());
  EXPECT_EQ(bytes, image);

  std::ofstream(folder_ / "broken.glb", std::ios::binary) << glb("{\"asset\": [}", bin);
  EXPECT_EQ(errorOf(folder_ / "broken.glb"),
            "s.yaml:4:5: error: the glTF file '" + (folder_ / "broken.glb").string() +
                "': its JSON chunk does not parse at byte 11: syntax error while parsing value - "
                "unexpected '}'; expected '[', '{', or a literal");
  std::string truncated = glb(json, bin);
  truncated.resize(40);
  std::ofstream(folder_ / "cut.glb", std::ios::binary) << truncated;
  EXPECT_EQ(errorOf(folder_ / "cut.glb"), "s.yaml:4:5: error: the glTF file '" +
                                              (folder_ / "cut.glb").string() +
                                              "' is not a valid .glb: its JSON chunk claims " +
                                              std::to_string((json.size() + 3) / 4 * 4) +
                                              " bytes but the file has only 20 after the header");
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
