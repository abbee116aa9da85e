#include "geometry/mesh_writer.h"

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "core/error.h"
#include "geometry/mesh_import.h"
#include "geometry/nurbs_shapes.h"
#include "geometry/surface_tessellator.h"

namespace flypath::geometry {
namespace {

namespace fs = std::filesystem;

class MeshWriter : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = fs::temp_directory_path() /
              ("flypath_mesh_writer_test_" +
               std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(folder_);
    fs::create_directories(folder_);
    TessellationOptions options;
    options.tolerance = 1e-2;
    meshes_.push_back(
        tessellate(nurbsSphere(glm::dvec3(0.1, 0.2, 0.3), 1.0 / 3.0), options, "unit sphere").mesh);
    meshes_.push_back(
        tessellate(nurbsTorus(glm::dvec3(2, 0, 0), 1.0, 0.25), options, "torus").mesh);
  }
  void TearDown() override { fs::remove_all(folder_); }

  // Only the file itself is left in the folder: no temporary files.
  void expectOnlyFile(const fs::path& file) {
    int count = 0;
    for (const fs::directory_entry& entry : fs::directory_iterator(folder_)) {
      EXPECT_EQ(entry.path(), file);
      ++count;
    }
    EXPECT_EQ(count, 1);
  }

  fs::path folder_;
  std::vector<TriangleMesh> meshes_;
};

// A strict reader for the OBJ files written here (v/vt/vn/f with equal indices).
std::vector<TriangleMesh> readObj(const fs::path& file) {
  std::ifstream in(file);
  std::vector<TriangleMesh> meshes;
  std::size_t offset = 1;
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::string tag;
    words >> tag;
    if (tag == "o") {
      if (!meshes.empty()) offset += meshes.back().positions.size();
      meshes.emplace_back();
      words >> meshes.back().name;
    } else if (tag == "v" || tag == "vn") {
      std::string x, y, z;
      words >> x >> y >> z;
      (tag == "v" ? meshes.back().positions : meshes.back().normals)
          .push_back(glm::dvec3(std::stod(x), std::stod(y), std::stod(z)));
    } else if (tag == "vt") {
      std::string u, v;
      words >> u >> v;
      meshes.back().uvs.push_back(glm::dvec2(std::stod(u), std::stod(v)));
    } else if (tag == "f") {
      glm::uvec3 t(0);
      for (int k = 0; k < 3; ++k) {
        std::string corner;
        words >> corner;
        std::size_t a = 0, b = 0, c = 0;
        char s1 = 0, s2 = 0;
        std::istringstream(corner) >> a >> s1 >> b >> s2 >> c;
        EXPECT_TRUE(a == b && b == c) << corner;
        t[k] = unsigned(a - offset);
      }
      meshes.back().triangles.push_back(t);
    }
  }
  return meshes;
}

// A strict reader for the binary PLY files written here.
TriangleMesh readBinaryPly(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::string line;
  std::size_t vertices = 0, faces = 0;
  int properties = 0;
  while (std::getline(in, line) && line != "end_header") {
    if (line.rfind("element vertex ", 0) == 0) vertices = std::stoul(line.substr(15));
    if (line.rfind("element face ", 0) == 0) faces = std::stoul(line.substr(13));
    if (line.rfind("property double ", 0) == 0) ++properties;
  }
  EXPECT_EQ(properties, 8);
  TriangleMesh m;
  for (std::size_t i = 0; i < vertices; ++i) {
    double v[8];
    in.read(reinterpret_cast<char*>(v), sizeof v);
    m.positions.push_back(glm::dvec3(v[0], v[1], v[2]));
    m.normals.push_back(glm::dvec3(v[3], v[4], v[5]));
    m.uvs.push_back(glm::dvec2(v[6], v[7]));
  }
  for (std::size_t f = 0; f < faces; ++f) {
    std::uint8_t n = 0;
    std::uint32_t index[3];
    in.read(reinterpret_cast<char*>(&n), 1);
    in.read(reinterpret_cast<char*>(index), sizeof index);
    EXPECT_EQ(n, 3);
    m.triangles.push_back(glm::uvec3(index[0], index[1], index[2]));
  }
  EXPECT_TRUE(in.good());
  in.peek();
  EXPECT_TRUE(in.eof()) << "bytes after the last face";
  return m;
}

void expectSameMesh(const TriangleMesh& read, const TriangleMesh& written) {
  EXPECT_EQ(read.positions, written.positions);
  EXPECT_EQ(read.normals, written.normals);
  EXPECT_EQ(read.uvs, written.uvs);
  EXPECT_EQ(read.triangles, written.triangles);
}

TEST_F(MeshWriter, ObjReadsBackExactly) {
  const fs::path file = folder_ / "out.obj";
  writeMeshes(file, meshes_, meshFileFormatFor(file));
  expectOnlyFile(file);
  const std::vector<TriangleMesh> read = readObj(file);
  ASSERT_EQ(read.size(), 2u);
  EXPECT_EQ(read[0].name, "unit_sphere");
  EXPECT_EQ(read[1].name, "torus");
  for (int k = 0; k < 2; ++k) expectSameMesh(read[k], meshes_[k]);
}

TEST_F(MeshWriter, PlyReadsBackExactly) {
  const fs::path file = folder_ / "out.PLY";
  ASSERT_EQ(meshFileFormatFor(file), MeshFileFormat::kPlyBinary);
  writeMeshes(file, meshes_, MeshFileFormat::kPlyBinary);
  expectOnlyFile(file);
  TriangleMesh both;
  for (const TriangleMesh& m : meshes_) appendMesh(both, m);
  expectSameMesh(readBinaryPly(file), both);
}

// Assimp reads what is written (in single precision, which is what it keeps).
TEST_F(MeshWriter, FilesReadBackThroughTheImporter) {
  TriangleMesh both;
  for (const TriangleMesh& m : meshes_) appendMesh(both, m);
  for (const auto& [name, format] :
       {std::pair{"a.obj", MeshFileFormat::kObj}, std::pair{"b.ply", MeshFileFormat::kPlyBinary},
        std::pair{"c.ply", MeshFileFormat::kPlyAscii}}) {
    const fs::path file = folder_ / name;
    writeMeshes(file, meshes_, format);
    const ImportedMesh read = importMesh(file);
    ASSERT_EQ(read.mesh.triangleCount(), both.triangleCount()) << name;
    // Compare triangle by triangle, corner by corner.
    for (std::size_t t = 0; t < both.triangleCount(); t += 7)
      for (int k = 0; k < 3; ++k) {
        const glm::dvec3 a = read.mesh.positions[read.mesh.triangles[t][k]];
        const glm::dvec3 b = both.positions[both.triangles[t][k]];
        ASSERT_LT(glm::length(a - b), 1e-6) << name << " triangle " << t;
        const glm::dvec3 na = read.mesh.normals[read.mesh.triangles[t][k]];
        const glm::dvec3 nb = both.normals[both.triangles[t][k]];
        ASSERT_LT(glm::length(na - nb), 1e-5) << name << " triangle " << t;
      }
  }
}

TEST_F(MeshWriter, ErrorsLeaveNoFile) {
  EXPECT_THROW(writeMeshes(folder_ / "missing" / "out.obj", meshes_, MeshFileFormat::kObj),
               IoError);
  try {
    meshFileFormatFor("out.stl");
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "out.stl: error: cannot write 'out.stl': the extension '.stl' names no mesh format; "
              "use .obj or .ply");
  }
  std::vector<TriangleMesh> broken = meshes_;
  broken[0].triangles.push_back(glm::uvec3(0, 1, 1u << 30));
  EXPECT_THROW(writeMeshes(folder_ / "broken.obj", broken, MeshFileFormat::kObj), Error);
  EXPECT_TRUE(fs::is_empty(folder_));
  // An existing file is replaced whole.
  std::ofstream(folder_ / "old.obj") << "old contents\n";
  writeMeshes(folder_ / "old.obj", meshes_, MeshFileFormat::kObj);
  expectOnlyFile(folder_ / "old.obj");
  EXPECT_EQ(readObj(folder_ / "old.obj").size(), 2u);
}

}  // namespace
}  // namespace flypath::geometry
