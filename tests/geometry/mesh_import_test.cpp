#include "geometry/mesh_import.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "core/error.h"
#include "support/gltf_quad.h"

namespace flypath::geometry {
namespace {

namespace fs = std::filesystem;

// The shared test models (never copied into the repository); tests that need them skip
// where they are absent.
fs::path sharedData() {
  return fs::path(FLYPATH_SHARED_DIR) / "data";
}

#define REQUIRE_SHARED_DATA()                                                   \
  if (!fs::is_directory(sharedData()))                                          \
  GTEST_SKIP() << "the shared test models are not at " << sharedData().string() \
               << " (FLYPATH_SHARED_DIR); skipping"

std::string errorText(const fs::path& file, const SourceLoc& where = {}) {
  try {
    importMesh(file, where);
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

// The header's face count, and the number of distinct vertices the faces use, of an ASCII
// PLY file: the reference for what the importer must produce.
struct PlyCounts {
  std::size_t headerVertices = 0;
  std::size_t headerFaces = 0;
  std::size_t usedVertices = 0;
};

PlyCounts readAsciiPlyCounts(const fs::path& file) {
  std::ifstream in(file);
  PlyCounts counts;
  std::string line;
  while (std::getline(in, line) && line != "end_header") {
    std::istringstream words(line);
    std::string a, b;
    std::size_t n = 0;
    if (words >> a >> b >> n && a == "element")
      (b == "vertex" ? counts.headerVertices : counts.headerFaces) = n;
  }
  for (std::size_t i = 0; i < counts.headerVertices; ++i) std::getline(in, line);
  std::set<std::size_t> used;
  for (std::size_t f = 0; f < counts.headerFaces; ++f) {
    std::size_t n = 0, index = 0;
    in >> n;
    for (std::size_t k = 0; k < n; ++k) {
      in >> index;
      used.insert(index);
    }
  }
  counts.usedVertices = used.size();
  return counts;
}

TEST(MeshImport, StanfordBunnyPlyHasTheTrianglesOfItsHeader) {
  REQUIRE_SHARED_DATA();
  const fs::path file = sharedData() / "meshes" / "bun_zipper.ply";
  const PlyCounts expected = readAsciiPlyCounts(file);
  ASSERT_EQ(expected.headerVertices, 35947u);
  ASSERT_EQ(expected.headerFaces, 69451u);
  const ImportedMesh bunny = importMesh(file);
  EXPECT_EQ(bunny.mesh.name, "bun_zipper");
  EXPECT_EQ(bunny.mesh.triangleCount(), expected.headerFaces);
  // Vertices no face uses are not kept.
  EXPECT_EQ(bunny.mesh.vertexCount(), expected.usedVertices);
  EXPECT_FALSE(meshProblem(bunny.mesh)) << *meshProblem(bunny.mesh);
  EXPECT_EQ(bunny.mesh.normals.size(), bunny.mesh.vertexCount());  // generated
  EXPECT_EQ(bunny.repair.removedTriangles, 0u);
}

TEST(MeshImport, StanfordBunnyObjMatchesThePly) {
  REQUIRE_SHARED_DATA();
  const ImportedMesh obj = importMesh(sharedData() / "meshes" / "stanford-bunny.obj");
  std::ifstream in(sharedData() / "meshes" / "stanford-bunny.obj");
  std::size_t faces = 0;
  for (std::string line; std::getline(in, line);) faces += line.rfind("f ", 0) == 0;
  EXPECT_EQ(obj.mesh.triangleCount(), faces);
  EXPECT_EQ(obj.mesh.triangleCount(), 69451u);
  EXPECT_FALSE(meshProblem(obj.mesh));
}

TEST(MeshImport, QuadsAreTriangulatedAndTextureCoordinatesKept) {
  REQUIRE_SHARED_DATA();
  const ImportedMesh quads = importMesh(sharedData() / "meshes" / "spot_quadrangulated.obj");
  const ImportedMesh triangles = importMesh(sharedData() / "meshes" / "spot_triangulated.obj");
  EXPECT_EQ(quads.mesh.triangleCount(), triangles.mesh.triangleCount());
  EXPECT_EQ(quads.mesh.uvs.size(), quads.mesh.vertexCount());
  // The Cornell box: 18 faces (quads, some as two triangles already) make 36 triangles.
  const ImportedMesh box = importMesh(sharedData() / "cornell" / "cornell_box.obj");
  EXPECT_EQ(box.mesh.triangleCount(), 36u);
  EXPECT_FALSE(meshProblem(box.mesh));
}

// Every file of the edge-case collection either loads as a valid mesh or gives a
// flypath::Error; nothing crashes and nothing invalid comes through.
TEST(MeshImport, MalformedFilesGiveErrorsWithoutCrashing) {
  REQUIRE_SHARED_DATA();
  int loaded = 0, rejected = 0;
  for (const char* folder : {"obj", "ply"})
    for (const fs::directory_entry& entry :
         fs::directory_iterator(sharedData() / "edge_cases" / folder)) {
      try {
        const ImportedMesh m = importMesh(entry.path());
        EXPECT_FALSE(meshProblem(m.mesh)) << entry.path() << ": " << *meshProblem(m.mesh);
        EXPECT_GT(m.mesh.triangleCount(), 0u) << entry.path();
        ++loaded;
      } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find(entry.path().string()), std::string::npos) << e.what();
        ++rejected;
      }
    }
  EXPECT_GT(loaded, 10);
  EXPECT_GT(rejected, 5);

  const fs::path objects = sharedData() / "edge_cases" / "obj";
  // NaN and infinite vertices never reach the mesh: their triangles are dropped.
  const ImportedMesh nan = importMesh(objects / "test-nan.obj");
  EXPECT_EQ(nan.repair.removedTriangles, 2u);
  EXPECT_EQ(errorText(objects / "draco_inf_nan.obj"),
            (objects / "draco_inf_nan.obj").string() + ": error: the mesh file '" +
                (objects / "draco_inf_nan.obj").string() +
                "' holds no valid triangle: all 1 are degenerate or have non-finite vertices");
  EXPECT_NE(errorText(objects / "issue-140-zero-face-idx.obj").find("cannot load the mesh file"),
            std::string::npos);
  // Points and lines only (flypath's OBJ reader drops them, as Assimp did).
  EXPECT_EQ(errorText(objects / "points-prim.obj"),
            (objects / "points-prim.obj").string() + ": error: the mesh file '" +
                (objects / "points-prim.obj").string() +
                "' holds no triangles (only points or lines, or nothing); a mesh needs faces");
}

TEST(MeshImport, MissingAndUnreadableFilesAreClearErrors) {
  const fs::path folder = fs::temp_directory_path() / "flypath_mesh_import_test";
  fs::create_directories(folder);
  const SourceLoc where{"scene.yaml", 12, 9};
  EXPECT_EQ(errorText(folder / "missing.obj", where),
            "scene.yaml:12:9: error: the mesh file '" + (folder / "missing.obj").string() +
                "' does not exist; mesh paths are relative to the scene file");
  EXPECT_EQ(errorText(folder, where), "scene.yaml:12:9: error: the mesh file '" + folder.string() +
                                          "' is not a regular file (a folder?)");
  std::ofstream(folder / "model.stl") << "solid x\nendsolid x\n";
  EXPECT_NE(errorText(folder / "model.stl")
                .find("has the extension '.stl'; mesh files must be one of .obj, .ply"),
            std::string::npos);
  std::ofstream(folder / "garbage.ply") << "this is not a ply file\n";
  EXPECT_NE(errorText(folder / "garbage.ply").find("cannot load the mesh file"), std::string::npos);
  std::ofstream(folder / "empty.obj") << "";
  EXPECT_NE(errorText(folder / "empty.obj"), "no error");
  fs::remove_all(folder);
}

TEST(MeshImport, PathsAreRelativeToTheSceneFile) {
  EXPECT_EQ(resolveMeshPath("scenes/demo/scene.yaml", "meshes/bunny.ply"),
            fs::path("scenes/demo/meshes/bunny.ply"));
  EXPECT_EQ(resolveMeshPath("scene.yaml", "bunny.ply"), fs::path("bunny.ply"));
  EXPECT_EQ(resolveMeshPath("scenes/scene.yaml", "/data/bunny.ply"), fs::path("/data/bunny.ply"));
}

// A minimal glTF 2.0 file with one triangle in an embedded buffer.
TEST(MeshImport, GltfLoadsWhereAssimpReadsIt) {
  const std::vector<std::string> extensions = importableExtensions();
  if (std::find(extensions.begin(), extensions.end(), ".gltf") == extensions.end())
    GTEST_SKIP() << "this Assimp reads no glTF";
  const fs::path file = fs::temp_directory_path() / "flypath_triangle_test.gltf";
  // Three float positions (0,0,0) (1,0,0) (0,1,0) then indices 0 1 2 as uint16 (+ padding).
  std::ofstream(file) << R"({
  "asset": {"version": "2.0"},
  "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
  "buffers": [{"byteLength": 44, "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAAAAABAAIAAAA="}],
  "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36},
                  {"buffer": 0, "byteOffset": 36, "byteLength": 6}],
  "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                 "min": [0, 0, 0], "max": [1, 1, 0]},
                {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"}]
})";
  const ImportedMesh m = importMesh(file);
  fs::remove(file);
  ASSERT_EQ(m.mesh.triangleCount(), 1u);
  ASSERT_EQ(m.mesh.vertexCount(), 3u);
  std::set<std::pair<double, double>> corners;
  for (const glm::dvec3& p : m.mesh.positions) corners.insert({p.x, p.y});
  EXPECT_EQ(corners, (std::set<std::pair<double, double>>{{0, 0}, {1, 0}, {0, 1}}));
  EXPECT_NEAR(std::abs(m.mesh.normals[0].z), 1.0, 1e-6);
}

// --- Materials and textures of mesh files ---------------------------------------------------

bool readsGltf() {
  const std::vector<std::string> extensions = importableExtensions();
  return std::find(extensions.begin(), extensions.end(), ".gltf") != extensions.end();
}

TEST(ModelImport, GltfQuadBringsItsMetallicRoughnessMaterialAndTexture) {
  if (!readsGltf()) GTEST_SKIP() << "this Assimp reads no glTF";
  const fs::path folder = fs::temp_directory_path() / "flypath_model_import_gltf";
  fs::create_directories(folder / "textures");
  std::ofstream(folder / "textures" / "checker.png") << "not read by the importer";
  const float factor[4] = {0.5f, 0.25f, 1.0f, 1.0f};
  testing::writeGltfQuad(folder / "quad.gltf", "textures/checker.png", factor, 0.3, 0.7);
  const ImportedModel model = importModel(folder / "quad.gltf");
  ASSERT_EQ(model.materials.size(), 1u);
  const ImportedMaterial& m = model.materials[0];
  EXPECT_EQ(m.name, "quad");
  EXPECT_NEAR(m.color.x, 0.5, 1e-6);
  EXPECT_NEAR(m.color.y, 0.25, 1e-6);
  EXPECT_NEAR(m.color.z, 1.0, 1e-6);
  EXPECT_NEAR(m.metallic, 0.3, 1e-6);
  EXPECT_NEAR(m.roughness, 0.7, 1e-6);
  EXPECT_EQ(fs::path(m.colorTexture), folder / "textures" / "checker.png");
  ASSERT_EQ(model.parts.size(), 1u);
  const TriangleMesh& mesh = model.parts[0].mesh;
  EXPECT_EQ(model.parts[0].material, 0);
  ASSERT_EQ(mesh.triangleCount(), 2u);
  ASSERT_EQ(mesh.uvs.size(), mesh.positions.size());
  // glTF's uv (0, 0), the image's top-left, is at (-1, 1); Assimp hands texture coordinates
  // over in OpenGL's convention (v up), so there v = 1.
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const glm::dvec3& p = mesh.positions[i];
    EXPECT_NEAR(mesh.uvs[i].x, (p.x + 1) / 2, 1e-6) << i;
    EXPECT_NEAR(mesh.uvs[i].y, (p.y + 1) / 2, 1e-6) << i;
  }

  // y_up_to_z_up: (x, y, z) -> (x, -z, y), positions and normals.
  const ImportedModel turned = importModel(folder / "quad.gltf", {}, true);
  for (std::size_t i = 0; i < turned.parts[0].mesh.positions.size(); ++i) {
    const glm::dvec3& p = turned.parts[0].mesh.positions[i];
    EXPECT_NEAR(p.y, 0.0, 1e-12);
    EXPECT_NEAR(turned.parts[0].mesh.normals[i].y, -1.0, 1e-6);
  }
  fs::remove_all(folder);
}

TEST(ModelImport, MissingTextureAndBrokenGltfAreLocatedErrors) {
  if (!readsGltf()) GTEST_SKIP() << "this Assimp reads no glTF";
  const fs::path folder = fs::temp_directory_path() / "flypath_model_import_errors";
  fs::create_directories(folder);
  const float factor[4] = {1, 1, 1, 1};
  testing::writeGltfQuad(folder / "quad.gltf", "missing.png", factor);
  const SourceLoc where{"s.yaml", 4, 5};
  try {
    importModel(folder / "quad.gltf", where);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "s.yaml:4:5: error: the mesh file '" + (folder / "quad.gltf").string() +
                  "': material 'quad' names the texture 'missing.png', which does not exist "
                  "(looked for " +
                  (folder / "missing.png").string() +
                  "; texture paths are relative to the mesh file)");
  }
  std::ofstream(folder / "broken.gltf") << R"({"asset": {"version": "2.0"}, "meshes": [)";
  try {
    importModel(folder / "broken.gltf", where);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    // Located in the glTF file itself (gltf_scene_test.cpp has the other JSON errors).
    EXPECT_EQ(std::string(e.what()),
              (folder / "broken.gltf").string() +
                  ":1:42: error: the glTF file is not valid JSON: syntax error while parsing "
                  "value - unexpected end of input; expected '[', '{', or a literal; a .gltf is "
                  "one JSON object (glTF 2.0)");
  }
  fs::remove_all(folder);
}

// Keenan Crane's Spot with an MTL that names its texture: the material carries map_Kd and
// Kd, and every vertex its texture coordinate.
TEST(ModelImport, SpotObjWithMtlTexture) {
  REQUIRE_SHARED_DATA();
  const fs::path folder = fs::temp_directory_path() / "flypath_model_import_spot";
  fs::create_directories(folder);
  fs::copy_file(sharedData() / "meshes" / "spot_texture.png", folder / "spot_texture.png",
                fs::copy_options::overwrite_existing);
  std::ofstream(folder / "spot.mtl") << "newmtl spot\nKd 0.9 0.8 0.7\nmap_Kd spot_texture.png\n";
  {
    std::ifstream in(sharedData() / "meshes" / "spot_triangulated.obj");
    std::ofstream out(folder / "spot.obj");
    out << "mtllib spot.mtl\nusemtl spot\n" << in.rdbuf();
  }
  const ImportedModel model = importModel(folder / "spot.obj");
  ASSERT_EQ(model.materials.size(), 1u);
  EXPECT_EQ(model.materials[0].name, "spot");
  EXPECT_NEAR(model.materials[0].color.x, 0.9, 1e-6);
  EXPECT_NEAR(model.materials[0].color.z, 0.7, 1e-6);
  EXPECT_EQ(fs::path(model.materials[0].colorTexture), folder / "spot_texture.png");
  ASSERT_EQ(model.parts.size(), 1u);
  EXPECT_EQ(model.parts[0].mesh.triangleCount(), 5856u);
  ASSERT_EQ(model.parts[0].mesh.uvs.size(), model.parts[0].mesh.positions.size());
  // Spot's atlas: coordinates within the image, but for a few hundredths outside its edges.
  for (const glm::dvec2& uv : model.parts[0].mesh.uvs) {
    EXPECT_GE(uv.x, -0.1);
    EXPECT_LE(uv.x, 1.1);
    EXPECT_GE(uv.y, -0.1);
    EXPECT_LE(uv.y, 1.1);
  }
  fs::remove_all(folder);
}

// The files a mesh file pulls in, for the render manifest: an OBJ's MTL files and the map_Kd
// textures in them (resolved against the OBJ's folder, as the reader does; missing ones and
// duplicates left out), a glTF's external buffers and images (percent-decoded uris too; data
// URIs are in the file), nothing for PLY or a glTF whose JSON does not parse.
TEST(ModelImport, ReferencedFilesAreTheOnesTheReadersRead) {
  const fs::path folder = fs::temp_directory_path() / "flypath_model_import_references";
  fs::remove_all(folder);
  fs::create_directories(folder / "lib");
  for (const char* name : {"lib/a.mtl", "wood.png", "my texture.png", "quad.bin"})
    std::ofstream(folder / name) << "x";
  std::ofstream(folder / "lib" / "a.mtl")
      << "newmtl a\nKd 1 1 1\nmap_Kd -s 2 2 1 wood.png\nnewmtl b\nmap_Kd wood.png\n";
  std::ofstream(folder / "m.obj") << "v 0 0 0\n  mtllib lib/a.mtl missing.mtl\nmtllib lib/a.mtl\n"
                                  << "vt 0 0\n# mtllib commented.mtl\nf 1 1 1\n";
  std::vector<std::pair<std::string, fs::path>> got;
  for (const ReferencedFile& f : meshFileReferences(folder / "m.obj"))
    got.emplace_back(f.kind, f.file);
  const std::vector<std::pair<std::string, fs::path>> obj = {
      {"material library", folder / "lib/a.mtl"}, {"texture", folder / "wood.png"}};
  EXPECT_EQ(got, obj);

  std::ofstream(folder / "q.gltf") << R"({"asset": {"version": "2.0"},
    "buffers": [{"byteLength": 4, "uri": "quad.bin"}, {"byteLength": 4, "uri": "data:application/octet-stream;base64,AAAAAA=="}],
    "images": [{"uri": "my%20texture.png"}, {"uri": "gone.png"}, {"bufferView": 0, "mimeType": "image/png"}]})";
  got.clear();
  for (const ReferencedFile& f : meshFileReferences(folder / "q.gltf"))
    got.emplace_back(f.kind, f.file);
  const std::vector<std::pair<std::string, fs::path>> gltf = {
      {"buffer", folder / "quad.bin"}, {"texture", folder / "my texture.png"}};
  EXPECT_EQ(got, gltf);

  std::ofstream(folder / "broken.gltf") << R"({"buffers": [)";
  EXPECT_TRUE(meshFileReferences(folder / "broken.gltf").empty());
  std::ofstream(folder / "m.ply") << "ply\n";
  EXPECT_TRUE(meshFileReferences(folder / "m.ply").empty());
  fs::remove_all(folder);
}

}  // namespace
}  // namespace flypath::geometry
