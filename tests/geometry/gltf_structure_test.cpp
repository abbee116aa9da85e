// The structural checks of a glTF file before Assimp reads it (geometry/gltf_structure.h):
// each case breaks one rule of the glTF 2.0 specification in a small triangle file and asserts
// the whole error text, located at its line and column (at the file for a .glb). Most of them
// are what the mesh_gltf fuzz target found crashing Assimp 5.2
// (tests/fuzz/regressions/mesh_gltf/); the valid variants load, with the values they hold.

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/error.h"
#include "geometry/gltf_json_path.h"
#include "geometry/mesh_import.h"

namespace flypath::geometry {
namespace {

namespace fs = std::filesystem;

// A triangle (0,0,0) (1,0,0) (0,1,0) with 16-bit indices, all in one data: URI buffer of 72
// bytes: positions at 0 (36 bytes), indices 0 1 2 at 36 (6), the bytes 00 02 00 00 at 44 (for
// sparse indices: 0 and 2 as UNSIGNED_BYTE, 512 as UNSIGNED_SHORT), and the vectors (5,0,0)
// (0,5,0) at 48 (24, for sparse values). Line 8 is the positions' accessor.
constexpr char kTriangle[] = R"({
  "asset": {"version": "2.0"},
  "scene": 0,
  "scenes": [{"nodes": [0]}],
  "nodes": [{"name": "tri", "mesh": 0}],
  "meshes": [{"name": "tri", "primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
  "accessors": [
    {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
    {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"}
  ],
  "bufferViews": [
    {"buffer": 0, "byteLength": 36},
    {"buffer": 0, "byteOffset": 36, "byteLength": 6},
    {"buffer": 0, "byteOffset": 44, "byteLength": 2},
    {"buffer": 0, "byteOffset": 48, "byteLength": 24}
  ],
  "buffers": [{"byteLength": 72, "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAAAAABAAIAAAAAAgAAAACgQAAAAAAAAAAAAAAAAAAAoEAAAAAA"}]
}
)";

constexpr char kPositions[] =
    R"({"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"})";

class GltfStructure : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = fs::temp_directory_path() /
              ("flypath_gltf_structure_" +
               std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(folder_);
    fs::create_directories(folder_);
    file_ = folder_ / "t.gltf";
  }
  void TearDown() override { fs::remove_all(folder_); }

  // kTriangle with `from` (which must occur once) replaced by `to`.
  static std::string with(const std::string& from, const std::string& to,
                          std::string text = kTriangle) {
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    EXPECT_EQ(text.find(from, at + 1), std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return text;
  }

  // The whole error text of importing `bytes` written as `file` (default t.gltf), or "no error".
  std::string errorOf(const std::string& bytes) const { return errorOf(bytes, file_); }
  static std::string errorOf(const std::string& bytes, const fs::path& file) {
    std::ofstream(file, std::ios::trunc | std::ios::binary) << bytes;
    try {
      importGltfScene(file, {});
    } catch (const Error& e) {
      return e.what();
    }
    return "no error";
  }

  // file:line:col: error: for messages.
  std::string at(int line, int column) const {
    return file_.string() + ":" + std::to_string(line) + ":" + std::to_string(column) + ": error: ";
  }

  fs::path folder_, file_;
};

bool hasVertex(const ImportedModel& model, const glm::dvec3& p) {
  for (const MeshPart& part : model.parts)
    for (const glm::dvec3& q : part.mesh.positions)
      if (glm::length(q - p) < 1e-6) return true;
  return false;
}

TEST_F(GltfStructure, TheTriangleLoads) {
  EXPECT_EQ(errorOf(kTriangle), "no error");
  const ImportedModel model = importGltfScene(file_, {});
  ASSERT_EQ(model.parts.size(), 1u);
  EXPECT_EQ(model.parts[0].mesh.triangles.size(), 1u);
  EXPECT_TRUE(hasVertex(model, {1, 0, 0}));
}

// The fuzzer's first finding (regressions/mesh_gltf/segv-assimp-sparse-accessor-without-
// bufferview): Assimp 5.2 dereferences the views of a sparse accessor's indices and values
// without looking.
TEST_F(GltfStructure, SparseIndicesAndValuesNeedTheirBufferViews) {
  const std::string sparse =
      with(kPositions, R"({"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
     "sparse": {"count": 1, "indices": {"componentType": 5121}, "values": {"byteOffset": 0}}})");
  EXPECT_EQ(errorOf(sparse),
            at(9, 40) +
                "accessors[0].sparse.indices has no 'bufferView', which a sparse accessor's "
                "indices must have (glTF 2.0 §3.6.2.3)\n" +
                at(9, 75) +
                "accessors[0].sparse.values has no 'bufferView', which a sparse accessor's values "
                "must have (glTF 2.0 §3.6.2.3)");
}

// Sparse indices are read with their own component type, below the accessor's count.
TEST_F(GltfStructure, SparseIndicesAreBelowTheCountAndTheirTypeIsHonoured) {
  const auto sparse = [&](const std::string& indexType, int count) {
    return with(
        kPositions,
        R"({"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "sparse": {"count": )" +
            std::to_string(count) + R"(, "indices": {"bufferView": 2, "componentType": )" +
            indexType + R"(}, "values": {"bufferView": 3}}})");
  };
  // The bytes 00 02 as one UNSIGNED_SHORT: 512, beyond the 3 vertices.
  EXPECT_EQ(errorOf(sparse("5123", 1)),
            at(8, 108) +
                "accessors[0].sparse.indices holds the index 512 (entry 0), but the accessor has 3 "
                "elements; sparse indices are below the accessor's count (glTF 2.0 §3.6.2.3)");
  // As UNSIGNED_BYTEs 0 and 2: vertices 0 and 2 become (5,0,0) and (0,5,0).
  EXPECT_EQ(errorOf(sparse("5121", 2)), "no error");
  const ImportedModel model = importGltfScene(file_, {});
  EXPECT_TRUE(hasVertex(model, {5, 0, 0}));
  EXPECT_TRUE(hasVertex(model, {1, 0, 0}));
  EXPECT_TRUE(hasVertex(model, {0, 5, 0}));
  EXPECT_FALSE(hasVertex(model, {0, 0, 0}));
  // More entries than the views hold, and more than the accessor has.
  EXPECT_EQ(errorOf(sparse("5121", 3)),
            at(8, 108) +
                "accessors[0].sparse.indices reads 3 bytes from byte 0 of bufferViews[2], which "
                "has 2 bytes; sparse indices lie within their bufferView (glTF 2.0 §3.6.2.3)\n" +
                at(8, 160) +
                "accessors[0].sparse.values reads 36 bytes from byte 0 of bufferViews[3], which "
                "has 24 bytes; sparse values lie within their bufferView (glTF 2.0 §3.6.2.3)");
  EXPECT_EQ(errorOf(sparse("5121", 4)),
            at(8, 94) +
                "accessors[0].sparse.count is 4, more than the accessor's 3 elements; a sparse "
                "accessor replaces some of its elements (glTF 2.0 §3.6.2.3)");
}

TEST_F(GltfStructure, ByteRangesLieWithinTheirViewsAndBuffers) {
  EXPECT_EQ(errorOf(with(R"("count": 3, "type": "VEC3")", R"("count": 4, "type": "VEC3")")),
            at(8, 5) +
                "accessors[0] reads 4 elements of 12 bytes from byte 0, to byte 48 of "
                "bufferViews[0], which has 36 bytes; an accessor's elements lie within its "
                "bufferView (glTF 2.0 §3.6.2.4)");
  EXPECT_EQ(errorOf(with(R"({"buffer": 0, "byteOffset": 48, "byteLength": 24})",
                         R"({"buffer": 0, "byteOffset": 52, "byteLength": 24})")),
            at(15, 5) +
                "bufferViews[3] spans bytes 52 to 76 of buffers[0], which has 72 bytes; a "
                "bufferView lies within its buffer (glTF 2.0 §3.6.1.1)");
  EXPECT_EQ(errorOf(with(R"("byteLength": 72)", R"("byteLength": 80)")),
            at(17, 30) +
                "buffers[0].byteLength is 80, but its data: URI holds 72 bytes; the data must be "
                "at least byteLength long (glTF 2.0 §3.6.1.1)");
  EXPECT_EQ(errorOf(with("base64,AAAA", "base64,AAAAA")),
            at(17, 41) +
                "buffers[0].uri is a data: URI that is not valid base64 (its length is not a "
                "multiple of 4); data URIs are 'data:<media type>;base64,<base64 data>' (glTF 2.0 "
                "§3.6.1.1)");
}

TEST_F(GltfStructure, EveryIndexNamesAnEntry) {
  EXPECT_EQ(errorOf(with(R"({"POSITION": 0}, "indices": 1})",
                         R"({"POSITION": 0}, "indices": 7, "material": 0})")),
            at(6, 88) +
                "meshes[0].primitives[0].indices is 7, which names no entry: the file's "
                "accessors are 0 to 1 (glTF 2.0 §3.7.2.1)\n" +
                at(6, 103) +
                "meshes[0].primitives[0].material is 0, which names no entry: the file has no "
                "materials (glTF 2.0 §3.7.2.1)");
  EXPECT_EQ(errorOf(with(R"("scene": 0)", R"("scene": -1)")),
            at(3, 12) +
                "scene is -1; it must be an index into scenes (the file's scenes are 0 to 0) "
                "(glTF 2.0 §3.5.1)");
}

TEST_F(GltfStructure, TypesAndValuesAreThoseOfTheSpecification) {
  EXPECT_EQ(errorOf(with(R"("componentType": 5126, "count": 3, "type": "VEC3"})",
                         R"("componentType": 5124, "count": 3.5, "type": "VEC5"})")),
            at(8, 40) +
                "accessors[0].componentType is 5124; it must be one of 5120 (BYTE), 5121 "
                "(UNSIGNED_BYTE), 5122 (SHORT), 5123 (UNSIGNED_SHORT), 5125 (UNSIGNED_INT), 5126 "
                "(FLOAT) (glTF 2.0 §3.6.2)\n" +
                at(8, 55) +
                "accessors[0].count is 3.5; it must be an integer from 1 to 4294967295 (glTF 2.0 "
                "§3.6.2)\n" +
                at(8, 68) +
                "accessors[0].type is the string \"VEC5\"; it must be one of SCALAR, VEC2, VEC3, "
                "VEC4, MAT2, MAT3, MAT4 (glTF 2.0 §3.6.2)");
  // Assimp 5.2 reads a mesh's name as a string without looking.
  EXPECT_EQ(errorOf(with(R"([{"name": "tri", "primitives")", R"([{"name": 7, "primitives")")),
            at(6, 23) + "meshes[0].name is 7; it must be a string (glTF 2.0 §3.7.2.1)");
}

TEST_F(GltfStructure, AttributesHaveTheirTypesAndOneCount) {
  EXPECT_EQ(errorOf(with(R"({"POSITION": 0})", R"({"POSITION": 0, "NORMAL": 1, "COLOUR": 0})")),
            at(6, 99) +
                "meshes[0].primitives[0].attributes has the attribute 'COLOUR'; attributes are "
                "POSITION, NORMAL, TANGENT, TEXCOORD_n, COLOR_n, JOINTS_n, WEIGHTS_n or names "
                "starting with '_' (glTF 2.0 §3.7.2.1)\n" +
                at(6, 86) +
                "meshes[0].primitives[0].attributes.NORMAL names accessors[1], a SCALAR of 5123 "
                "(UNSIGNED_SHORT); NORMAL takes a VEC3 of 5126 (FLOAT) (glTF 2.0 §3.7.2.1)");
  const std::string twoCounts = with(
      R"({"POSITION": 0})", R"({"POSITION": 0, "_ID": 1, "TEXCOORD_0": 2})",
      with(
          R"("byteLength": 24})", R"("byteLength": 24}, {"buffer": 0, "byteLength": 16})",
          with(
              R"("type": "SCALAR"})",
              R"("type": "SCALAR"}, {"bufferView": 4, "componentType": 5126, "count": 2, "type": "VEC2"})")));
  EXPECT_EQ(errorOf(twoCounts),
            at(6, 100) +
                "meshes[0].primitives[0].attributes.TEXCOORD_0 has 2 elements, but POSITION has 3; "
                "all attributes of a primitive have the same count (glTF 2.0 §3.7.2.1)");
}

// Assimp 5.2 makes count - 2 faces of a strip without looking at the count.
TEST_F(GltfStructure, PrimitivesHaveEnoughVerticesForTheirMode) {
  EXPECT_EQ(
      errorOf(with(R"("indices": 1})", R"("indices": 1, "mode": 5})",
                   with(R"("count": 3, "type": "SCALAR")", R"("count": 2, "type": "SCALAR")"))),
      at(6, 45) +
          "meshes[0].primitives[0] draws 2 vertices as TRIANGLE_STRIP; that mode needs at "
          "least 3 (glTF 2.0 §3.7.2.1)");
  // A primitive without positions draws nothing: left out, the others load.
  EXPECT_EQ(errorOf(with(
                R"([{"attributes": {"POSITION": 0}, "indices": 1}])",
                R"([{"attributes": {"_ID": 1}}, {"attributes": {"POSITION": 0}, "indices": 1}])")),
            "no error");
}

// Assimp 5.2 dereferences a skin's inverseBindMatrices, which glTF makes optional, without
// looking (regressions/mesh_gltf/segv-assimp-skin-without-inverse-bind-matrices): flypath
// renders the static scene and hands Assimp no skins, animations or cameras.
TEST_F(GltfStructure, SkinsAnimationsAndCamerasAreLeftOut) {
  const std::string skinned = with(
      R"([{"name": "tri", "mesh": 0}])",
      R"([{"name": "tri", "mesh": 0, "skin": 0, "camera": 0}],
  "skins": [{"joints": [0]}], "cameras": [{"type": "perspective", "perspective": {"yfov": 1, "znear": 0.1}}],
  "animations": [{"channels": [{"sampler": 5, "target": {"node": 0, "path": "rotation"}}], "samplers": []}])");
  EXPECT_EQ(errorOf(skinned), "no error");
  EXPECT_TRUE(hasVertex(importGltfScene(file_, {}), {1, 0, 0}));
}

TEST_F(GltfStructure, NodesFormTrees) {
  EXPECT_EQ(
      errorOf(with(
          R"([{"name": "tri", "mesh": 0}])",
          R"([{"name": "tri", "mesh": 0, "children": [1, 2]}, {"children": [2]}, {"children": [1]}])")),
      at(5, 75) +
          "nodes[1].children[0] is node 2, already a child of nodes[0]; a node has one "
          "parent at most (nodes form trees) (glTF 2.0 §3.5.2)\n" +
          at(5, 94) +
          "nodes[2].children[0] is node 1, already a child of nodes[0]; a node has one "
          "parent at most (nodes form trees) (glTF 2.0 §3.5.2)");
  EXPECT_EQ(errorOf(with(R"([{"name": "tri", "mesh": 0}])",
                         R"([{"name": "tri", "mesh": 0}, {"children": [2]}, {"children": [1]}])")),
            at(5, 54) +
                "nodes[1] is its own ancestor (its children lead back to it); nodes form trees "
                "(glTF 2.0 §3.5.2)");
  EXPECT_EQ(errorOf(with(R"("scenes": [{"nodes": [0]}])", R"("scenes": [{"nodes": [0, 1, 1]}])",
                         with(R"([{"name": "tri", "mesh": 0}])",
                              R"([{"name": "tri", "mesh": 0, "children": [1]}, {}])"))),
            at(4, 28) +
                "scenes[0].nodes[1] is node 1, a child of nodes[0]; a scene lists root nodes "
                "(glTF 2.0 §3.5.1)\n" +
                at(4, 31) +
                "scenes[0].nodes[2] lists node 1 again; a scene lists each root once (glTF 2.0 "
                "§3.5.1)");
}

// Assimp 5.2 reads KHR_texture_transform's offset[0] and offset[1] without looking.
TEST_F(GltfStructure, MaterialTextureReferencesAreChecked) {
  const std::string material = with(R"("buffers")",
                                    R"("extensionsUsed": ["KHR_texture_transform"],
  "materials": [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0,
    "extensions": {"KHR_texture_transform": {"offset": []}}}}, "emissiveTexture": {"index": 1}}],
  "textures": [{"source": 0}], "images": [{"uri": "a.png", "bufferView": 0}],
  "buffers")");
  EXPECT_EQ(errorOf(material),
            at(19, 56) +
                "materials[0].pbrMetallicRoughness.baseColorTexture.extensions."
                "KHR_texture_transform.offset is an array of 0 values; it must be an array of 2 "
                "numbers (glTF 2.0 extension KHR_texture_transform)\n" +
                at(19, 93) +
                "materials[0].emissiveTexture.index is 1, which names no entry: the file's "
                "textures are 0 to 0 (glTF 2.0 §3.9.2)");
}

TEST_F(GltfStructure, NumbersBeyondDoubleAndDeepNestingAreRefused) {
  EXPECT_EQ(errorOf(with(R"("scene": 0)", R"("scene": 0, "extras": 1e400)")),
            at(3, 25) + "the glTF file '" + file_.string() +
                "' holds JSON flypath cannot read: number overflow parsing '1e400'; numbers must "
                "be within the range of a double");
  EXPECT_EQ(errorOf(with(R"("scene": 0)", R"("scene": 0, "extras": )" + std::string(70, '[') +
                                              std::string(70, ']'))),
            at(3, 88) +
                "the glTF file's JSON nests objects and arrays more than 64 deep here; flypath "
                "reads glTF JSON up to that depth");
}

// A .glb's problems are located at the file (its JSON chunk has no lines to point at); its
// first buffer is the BIN chunk, which must hold byteLength bytes.
TEST_F(GltfStructure, GlbBuffersComeFromTheBinChunk) {
  const auto glb = [](std::string json, std::string bin, std::uint32_t binClaim) {
    while (json.size() % 4 != 0) json += ' ';
    std::string out = "glTF";
    const auto u32 = [&](std::uint32_t v) {
      for (int k = 0; k < 4; ++k) out += char((v >> (8 * k)) & 0xffu);
    };
    u32(2);
    u32(std::uint32_t(12 + 8 + json.size() + 8 + bin.size()));
    u32(std::uint32_t(json.size()));
    u32(0x4E4F534Au);
    out += json;
    u32(binClaim);
    u32(0x004E4942u);
    out += bin;
    return out;
  };
  const std::string json = with(
      R"({"byteLength": 72, "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAAAAABAAIAAAAAAgAAAACgQAAAAAAAAAAAAAAAAAAAoEAAAAAA"})",
      R"({"byteLength": 72})");
  std::string bin(72, '\0');
  const float one = 1.0f;
  std::memcpy(&bin[12], &one, 4);
  std::memcpy(&bin[28], &one, 4);
  const std::uint16_t indices[] = {0, 1, 2};
  std::memcpy(&bin[36], indices, 6);
  const fs::path file = folder_ / "t.glb";
  const auto errorOfGlb = [&](const std::string& bytes) { return errorOf(bytes, file); };
  EXPECT_EQ(errorOfGlb(glb(json, bin, 72)), "no error");
  EXPECT_EQ(errorOfGlb(glb(json, bin.substr(0, 64), 64)),
            file.string() +
                ": error: buffers[0].byteLength is 72, but the BIN chunk holds 64 bytes; the chunk "
                "must be at least as long (glTF 2.0 §4.4.3.3)");
  EXPECT_EQ(errorOfGlb(glb(json, bin, 4000000000u)),
            file.string() + ": error: the glTF file '" + file.string() +
                "' is not a valid .glb: its BIN chunk claims 4000000000 bytes but the file has "
                "only 72 after the chunk's header");
}

// Real exporters' files pass the checks: Spot (the shared textured model) exported by Blender
// 3.4's glTF exporter as .glb, as .gltf with its .bin and image beside it, and as a .gltf with
// everything in data: URIs, under a parent node, loads the same from all three, textured.
TEST_F(GltfStructure, BlenderExportsOfSpotLoad) {
  const fs::path shared = fs::path(FLYPATH_SHARED_DIR) / "data" / "meshes";
  if (!fs::is_regular_file(shared / "spot_triangulated.obj"))
    GTEST_SKIP() << "the shared test models are not at " << shared.string()
                 << " (FLYPATH_SHARED_DIR); skipping";
  if (std::system("command -v blender >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "Blender is not installed (apt-get install blender): its glTF exports of "
                    "Spot are not checked";
  const std::string script = R"(import bpy, sys
shared, out = sys.argv[sys.argv.index("--") + 1:]
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.import_scene.obj(filepath=shared + "/spot_triangulated.obj")
spot = bpy.context.selected_objects[0]
material = bpy.data.materials.new("spot")
material.use_nodes = True
image = material.node_tree.nodes.new("ShaderNodeTexImage")
image.image = bpy.data.images.load(shared + "/spot_texture.png")
material.node_tree.links.new(image.outputs["Color"],
                             material.node_tree.nodes["Principled BSDF"].inputs["Base Color"])
spot.data.materials.clear()
spot.data.materials.append(material)
bpy.ops.object.empty_add(location=(1, 2, 3))
spot.parent = bpy.context.object
for name, kind in (("spot.glb", "GLB"), ("spot.gltf", "GLTF_SEPARATE"),
                   ("embedded.gltf", "GLTF_EMBEDDED")):
    bpy.ops.export_scene.gltf(filepath=out + "/" + name, export_format=kind)
)";
  std::ofstream(folder_ / "export.py") << script;
  const std::string command = "timeout 300 blender -b --factory-startup --python '" +
                              (folder_ / "export.py").string() + "' -- '" + shared.string() +
                              "' '" + folder_.string() + "' >'" +
                              (folder_ / "blender.txt").string() + "' 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << "see " << (folder_ / "blender.txt").string();
  std::vector<glm::dvec3> first;
  for (const char* name : {"spot.glb", "spot.gltf", "embedded.gltf"}) {
    SCOPED_TRACE(name);
    const ImportedModel model = importGltfScene(folder_ / name, {});
    ASSERT_EQ(model.parts.size(), 1u);
    EXPECT_EQ(model.parts[0].mesh.triangles.size(), 5856u);
    ASSERT_EQ(model.materials.size(), 1u);
    EXPECT_EQ(model.materials[0].name, "spot");
    EXPECT_FALSE(model.materials[0].colorTexture.empty());
    // Blender's z-up (1, 2, 3) is glTF's (1, 3, -2): Spot stands about it.
    glm::dvec3 low(1e300), high(-1e300);
    for (const glm::dvec3& p : model.parts[0].mesh.positions) {
      low = glm::min(low, p);
      high = glm::max(high, p);
    }
    EXPECT_GT(high.x, 1.0);
    EXPECT_LT(low.x, 1.0);
    EXPECT_GT(low.y, 2.0);
    if (first.empty()) {
      first = model.parts[0].mesh.positions;
    } else {
      EXPECT_EQ(model.parts[0].mesh.positions, first);
    }
  }
}

TEST(GltfJsonPath, FindsTheLastValueOfAPathInTheText) {
  const std::string text = R"({"a": [1, {"b": "x\"]"}, [2, 3]], "a": [4, {"b": 5}]})";
  const JsonPath b = JsonPath() / "a" / 1 / "b";
  EXPECT_EQ(b.text(), "a[1].b");
  EXPECT_EQ(b.offsetIn(text), text.find("5"));
  EXPECT_EQ((JsonPath() / "a" / 5).offsetIn(text), std::string::npos);
  EXPECT_EQ(JsonPath().text(), "the top level");
  EXPECT_EQ(jsonNestingBeyond("[[[\"[[[[\"]]]", 3), std::string::npos);
  EXPECT_EQ(jsonNestingBeyond("[[[[]]]]", 3), 3u);
}

}  // namespace
}  // namespace flypath::geometry
