#include "geometry/obj_reader.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <tuple>

#include <gtest/gtest.h>

#include "core/error.h"
#include "geometry/mesh_file_text.h"

namespace flypath::geometry {
namespace {

namespace fs = std::filesystem;

class ObjReader : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = fs::temp_directory_path() /
              ("flypath_obj_reader_test_" +
               std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::create_directories(folder_);
  }
  void TearDown() override { fs::remove_all(folder_); }

  fs::path write(const std::string& name, const std::string& text) {
    std::ofstream(folder_ / name, std::ios::binary) << text;
    return folder_ / name;
  }

  // The whole error text of reading `text` as an OBJ file, at the scene entry s.yaml:3:7.
  std::string errorOf(const std::string& text) {
    const fs::path file = write("bad.obj", text);
    try {
      readObjFile(file, SourceLoc{"s.yaml", 3, 7}, true);
    } catch (const Error& e) {
      return e.what();
    }
    return "no error";
  }

  std::string prefix() const {
    return "s.yaml:3:7: error: cannot load the mesh file '" + (folder_ / "bad.obj").string() +
           "': ";
  }

  fs::path folder_;
};

// The corners of every triangle by position, in order, for comparing meshes whatever their
// vertex numbering.
std::vector<std::array<glm::dvec3, 3>> cornersOf(const TriangleMesh& mesh) {
  std::vector<std::array<glm::dvec3, 3>> corners;
  for (const glm::uvec3& t : mesh.triangles)
    corners.push_back({mesh.positions[t.x], mesh.positions[t.y], mesh.positions[t.z]});
  return corners;
}

TEST_F(ObjReader, IndexFormsPolygonsAndRelativeIndices) {
  const fs::path file = write("quad.obj",
                              "# a quad and a triangle\n"
                              "v 0 0 0\nv 1 0 0\r\nv 1 1 0\nv 0 1 0 1.0\n"
                              "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
                              "vn 0 0 1\n"
                              "f 1/1/1 2/2/1 3/3/1 4/4/1\n"
                              "v +2 0 0\tv\n"  // trailing junk after a full vertex is an error
                              "");
  EXPECT_THROW(readObjFile(file, {}, false), Error);
  const fs::path good = write("good.obj",
                              "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                              "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
                              "vn 0 0 1\n"
                              "f 1/1/1 2/2/1 3/3/1 4/4/1\n"
                              "v 2 0 0\nv 2 1 0\n"
                              "f -4//-1 -2//-1 -1//-1\n"
                              "o ignored\ng ignored\ns 1\nl 1 2\np 3\n");
  const ImportedModel model = readObjFile(good, {}, false);
  ASSERT_EQ(model.parts.size(), 1u);
  const TriangleMesh& mesh = model.parts[0].mesh;
  ASSERT_EQ(mesh.triangleCount(), 3u);
  EXPECT_FALSE(meshProblem(mesh));
  const auto corners = cornersOf(mesh);
  // The quad as a fan from its first corner.
  EXPECT_EQ(corners[0][0], glm::dvec3(0, 0, 0));
  EXPECT_EQ(corners[0][1], glm::dvec3(1, 0, 0));
  EXPECT_EQ(corners[0][2], glm::dvec3(1, 1, 0));
  EXPECT_EQ(corners[1][2], glm::dvec3(0, 1, 0));
  // Relative indices count back from the latest v: -4 is vertex 3 of 6 (1, 1, 0)... no: the
  // latest is 6, so -4 is 3, -2 is 5, -1 is 6.
  EXPECT_EQ(corners[2][0], glm::dvec3(1, 1, 0));
  EXPECT_EQ(corners[2][1], glm::dvec3(2, 0, 0));
  EXPECT_EQ(corners[2][2], glm::dvec3(2, 1, 0));
  ASSERT_EQ(mesh.uvs.size(), mesh.positions.size());
  for (const glm::dvec3& n : mesh.normals) EXPECT_EQ(n, glm::dvec3(0, 0, 1));
  // The quad's corners keep their texture coordinates: uv = (x, y) there.
  for (int k = 0; k < 3; ++k) {
    const unsigned i = mesh.triangles[0][k];
    EXPECT_EQ(mesh.uvs[i], glm::dvec2(mesh.positions[i].x, mesh.positions[i].y));
  }
}

TEST_F(ObjReader, NormalsAreComputedWhereTheFileHasNone) {
  const ImportedModel model =
      readObjFile(write("t.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 5 5 5\nf 1 2 3\n"), {}, false);
  const TriangleMesh& mesh = model.parts[0].mesh;
  EXPECT_EQ(mesh.vertexCount(), 3u);  // the unused vertex is dropped
  ASSERT_EQ(mesh.normals.size(), 3u);
  for (const glm::dvec3& n : mesh.normals) EXPECT_NEAR(n.z, 1.0, 1e-15);
}

TEST_F(ObjReader, NumbersAsOtherWritersWriteThem) {
  const ImportedModel model =
      readObjFile(write("n.obj",
                        "v .5e1 -.25 +3\nv 1E+0 0 0\nv 0 1.0e-0001 0\nv 1e999 0 0\nf 1 2 3\n"
                        "f 2 3 4\n"),
                  {}, false);
  const TriangleMesh& mesh = model.parts[0].mesh;
  // The triangle with the overflowing (infinite) corner is dropped.
  EXPECT_EQ(model.repair.removedTriangles, 1u);
  ASSERT_EQ(mesh.triangleCount(), 1u);
  EXPECT_EQ(mesh.positions[mesh.triangles[0].x], glm::dvec3(5, -0.25, 3));
  EXPECT_EQ(mesh.positions[mesh.triangles[0].z], glm::dvec3(0, 0.1, 0));
}

TEST_F(ObjReader, MalformedStatementsAreLocatedErrors) {
  EXPECT_EQ(errorOf("v 0 0 0\nv 1 x 0\n"),
            prefix() +
                "line 2, column 5: 'x' is not a number; a vertex is 'v x y z' with an optional w "
                "(or r g b)");
  EXPECT_EQ(errorOf("v 0 0\n"),
            prefix() +
                "line 1, column 6: only 2 numbers; a vertex is 'v x y z' with an optional w (or "
                "r g b)");
  EXPECT_EQ(errorOf("vn 0 0\n"),
            prefix() + "line 1, column 7: only 2 numbers; a normal is 'vn x y z'");
  EXPECT_EQ(errorOf("vt\n"),
            prefix() + "line 1, column 3: only 0 numbers; a texture coordinate is 'vt u [v [w]]'");
  EXPECT_EQ(errorOf("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 0\n"),
            prefix() +
                "line 4, column 7: the face refers to vertex 0; OBJ indices start at 1 (negative "
                "ones count back from the latest v line)");
  EXPECT_EQ(errorOf("v 0 0 0\nv 1 0 0\nv 0 1 0\n\n# comment\nf 1 2 4\n"),
            prefix() +
                "line 6, column 7: the face refers to vertex 4; the file has 3 vertices (v lines)");
  EXPECT_EQ(errorOf("v 0 0 0\nf -2 -1 -1\n"),
            prefix() +
                "line 2, column 3: the face refers to vertex -2 (counting back from the latest), "
                "but 1 vertex comes before it");
  EXPECT_EQ(errorOf("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/2 2/1 3/1\n"),
            prefix() +
                "line 5, column 5: the face refers to texture coordinate 2; the file has 1 "
                "texture coordinate (vt lines)");
  EXPECT_EQ(errorOf("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 three\n"),
            prefix() +
                "line 4, column 7: 'three' is not a face corner; corners are v, v/vt, v//vn or "
                "v/vt/vn with whole numbers");
  EXPECT_EQ(errorOf("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3x\n"),
            prefix() +
                "line 4, column 8: 'x' is not a face corner; corners are v, v/vt, v//vn or "
                "v/vt/vn with whole numbers");
  // No faces, or only degenerate ones: the importers' texts.
  const std::string file = (folder_ / "bad.obj").string();
  EXPECT_EQ(errorOf("v 0 0 0\nl 1 1\n"),
            "s.yaml:3:7: error: the mesh file '" + file +
                "' holds no triangles (only points or lines, or nothing); a mesh needs faces");
  EXPECT_EQ(errorOf("v 0 0 0\nv 1 1 1\nv 2 2 2\nf 1 2 3\n"),
            "s.yaml:3:7: error: the mesh file '" + file +
                "' holds no valid triangle: all 1 are degenerate or have non-finite vertices");
}

TEST_F(ObjReader, MissingAndUnreadableFiles) {
  try {
    readObjFile(folder_ / "none.obj", SourceLoc{"s.yaml", 1, 2}, false);
    ADD_FAILURE() << "no error";
  } catch (const IoError& e) {
    EXPECT_EQ(std::string(e.what()), "s.yaml:1:2: error: cannot read the mesh file '" +
                                         (folder_ / "none.obj").string() +
                                         "': No such file or directory");
  }
}

TEST_F(ObjReader, MaterialsSplitThePartsInTheirOrderOfFirstUse) {
  write("m.mtl",
        "newmtl red\nKd 1 0 0\nnewmtl glow\nKd 0.5 0.5 0.5\nKe 4 2 0\n"
        "newmtl textured\nmap_Kd -s 1 1 1 tex.png\n");
  write("tex.png", "not read here");
  const fs::path file = write("m.obj",
                              "mtllib m.mtl\n"
                              "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n"
                              "f 1 2 3\n"  // before any usemtl: no material
                              "usemtl glow\nf 2 4 3\n"
                              "usemtl red\nf 1 2 4\n"
                              "usemtl undefined\nf 1 4 3\n"  // no MTL defines it: no material
                              "usemtl glow\nf 1 2 3\n"
                              "usemtl textured\nf 3 2 4\n");
  const ImportedModel model = readObjFile(file, {}, true);
  ASSERT_EQ(model.materials.size(), 3u);
  EXPECT_EQ(model.materials[0].name, "glow");
  EXPECT_EQ(model.materials[0].emission, glm::dvec3(4, 2, 0));
  EXPECT_EQ(model.materials[1].name, "red");
  EXPECT_EQ(model.materials[1].color, glm::dvec3(1, 0, 0));
  EXPECT_EQ(fs::path(model.materials[2].colorTexture), folder_ / "tex.png");
  ASSERT_EQ(model.parts.size(), 4u);
  EXPECT_EQ(model.parts[0].material, -1);
  EXPECT_EQ(model.parts[0].mesh.triangleCount(), 2u);  // the first face and "undefined"
  EXPECT_EQ(model.parts[1].material, 0);
  EXPECT_EQ(model.parts[1].mesh.triangleCount(), 2u);
  EXPECT_EQ(model.parts[2].material, 1);
  EXPECT_EQ(model.parts[3].material, 2);
  // Without materials: one part with every face.
  const ImportedModel one = readObjFile(file, {}, false);
  ASSERT_EQ(one.parts.size(), 1u);
  EXPECT_EQ(one.parts[0].mesh.triangleCount(), 6u);

  fs::remove(folder_ / "tex.png");
  try {
    readObjFile(file, SourceLoc{"s.yaml", 2, 3}, true);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "s.yaml:2:3: error: the mesh file '" + file.string() +
                  "': material 'textured' names the texture 'tex.png', which does not exist "
                  "(looked for " +
                  (folder_ / "tex.png").string() +
                  "; texture paths are relative to the mesh file)");
  }
}

TEST_F(ObjReader, YUpToZUpTurnsPositionsAndNormals) {
  const ImportedModel model = readObjFile(
      write("y.obj", "v 0 0 0\nv 1 0 0\nv 0 0 -1\nvn 0 1 0\nf 1//1 2//1 3//1\n"), {}, false, true);
  const TriangleMesh& mesh = model.parts[0].mesh;
  for (const glm::dvec3& n : mesh.normals) EXPECT_EQ(n, glm::dvec3(0, 0, 1));
  std::set<std::tuple<double, double, double>> points;
  for (const glm::dvec3& p : mesh.positions) points.insert({p.x, p.y, p.z});
  EXPECT_TRUE(points.count({0, 1, 0})) << "(0, 0, -1) goes to (0, 1, 0)";
}

// A file of many chunks (several MB), with relative indices and materials that cross the
// chunk boundaries, reads as the same mesh as its small pieces predict: every triangle of a
// grid, with the material its row says.
TEST_F(ObjReader, ChunkedParsingKeepsOrderIndicesAndMaterials) {
  write("g.mtl", "newmtl even\nKd 1 1 1\nnewmtl odd\nKd 0 0 0\n");
  const int n = 300;  // (n + 1)^2 vertices, 2 n^2 triangles; about 4 MB
  std::string text = "mtllib g.mtl\n";
  char line[128];
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      std::snprintf(line, sizeof line, "v %d %d %.17g\n", i, j,
                    std::sin(i * 0.1) * std::cos(j * 0.1));
      text += line;
    }
    if (j == 0) continue;
    // The row's faces with relative indices: the latest vertex is (n, j).
    text += j % 2 ? "usemtl odd\n" : "usemtl even\n";
    for (int i = 0; i < n; ++i) {
      const int a = -(n + 1) - (n + 1 - i), b = a + 1, c = -(n + 1 - i), d = c + 1;
      std::snprintf(line, sizeof line, "f %d %d %d\nf %d %d %d\n", a, b, d, a, d, c);
      text += line;
    }
  }
  ASSERT_GT(mesh_text::lineChunks(text, mesh_text::chunkCountFor(text.size())).size(), 1u);
  const ImportedModel model = readObjFile(write("g.obj", text), {}, true);
  ASSERT_EQ(model.parts.size(), 2u);
  EXPECT_EQ(model.materials[std::size_t(model.parts[0].material)].name, "odd");
  for (const MeshPart& part : model.parts) {
    const bool odd = model.materials[std::size_t(part.material)].name == "odd";
    const TriangleMesh& mesh = part.mesh;
    ASSERT_EQ(mesh.triangleCount(), std::size_t(n * n));  // half the rows each
    EXPECT_FALSE(meshProblem(mesh));
    std::size_t t = 0;
    for (int j = odd ? 1 : 2; j <= n; j += 2)
      for (int i = 0; i < n; ++i, t += 2) {
        const glm::dvec3 a = mesh.positions[mesh.triangles[t].x];
        const glm::dvec3 d = mesh.positions[mesh.triangles[t].z];
        ASSERT_EQ(a.x, i) << "row " << j << " column " << i;
        ASSERT_EQ(a.y, j - 1);
        ASSERT_EQ(d.x, i + 1);
        ASSERT_EQ(d.y, j);
        ASSERT_EQ(a.z, std::sin(i * 0.1) * std::cos((j - 1) * 0.1));
      }
  }
}

TEST(MeshText, LineChunksCoverTheTextInWholeLines) {
  const std::string text = "a\nbb\nccc\ndddd\n\neeeee";
  for (std::size_t count = 1; count <= 12; ++count) {
    const auto chunks = mesh_text::lineChunks(text, count);
    std::size_t at = 0;
    for (const auto& [begin, end] : chunks) {
      EXPECT_EQ(begin, at);
      EXPECT_GT(end, begin);
      EXPECT_TRUE(end == text.size() || text[end - 1] == '\n') << count << " " << end;
      at = end;
    }
    EXPECT_EQ(at, text.size());
  }
}

}  // namespace
}  // namespace flypath::geometry
