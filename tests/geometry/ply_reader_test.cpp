#include "geometry/ply_reader.h"

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "core/error.h"
#include "geometry/mesh_writer.h"

namespace flypath::geometry {
namespace {

namespace fs = std::filesystem;

class PlyReader : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = fs::temp_directory_path() /
              ("flypath_ply_reader_test_" +
               std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::create_directories(folder_);
  }
  void TearDown() override { fs::remove_all(folder_); }

  fs::path write(const std::string& name, const std::string& bytes) {
    std::ofstream(folder_ / name, std::ios::binary) << bytes;
    return folder_ / name;
  }

  std::string errorOf(const std::string& bytes) {
    const fs::path file = write("bad.ply", bytes);
    try {
      readPlyFile(file, SourceLoc{"s.yaml", 3, 7});
    } catch (const Error& e) {
      return e.what();
    }
    return "no error";
  }

  std::string prefix() const {
    return "s.yaml:3:7: error: cannot load the mesh file '" + (folder_ / "bad.ply").string() +
           "': ";
  }

  fs::path folder_;
};

const std::string kAsciiHeader =
    "ply\nformat ascii 1.0\ncomment two triangles\nelement vertex 4\nproperty float x\n"
    "property float y\nproperty float z\nproperty uchar red\nelement face 1\n"
    "property list uchar int vertex_indices\nend_header\n";

TEST_F(PlyReader, AsciiQuadIsTwoTrianglesWithComputedNormals) {
  const ImportedModel model =
      readPlyFile(write("q.ply", std::string(kAsciiHeader) +
                                     "0 0 0 255\n1 0 0 0\n1 1 0 0\n0 1 0 0\n4 0 1 2 3\n"),
                  {});
  ASSERT_EQ(model.parts.size(), 1u);
  const TriangleMesh& mesh = model.parts[0].mesh;
  ASSERT_EQ(mesh.triangleCount(), 2u);
  EXPECT_EQ(mesh.triangles[0], glm::uvec3(0, 1, 2));
  EXPECT_EQ(mesh.triangles[1], glm::uvec3(0, 2, 3));
  EXPECT_EQ(mesh.positions[2], glm::dvec3(1, 1, 0));
  for (const glm::dvec3& n : mesh.normals) EXPECT_NEAR(n.z, 1.0, 1e-15);
  EXPECT_EQ(model.parts[0].material, -1);
}

// A binary file as flypath tessellate writes it (little endian, double positions, normals,
// texture coordinates) reads back the same mesh, exactly; big endian too.
TEST_F(PlyReader, BinaryRoundTripThroughTheMeshWriter) {
  TriangleMesh mesh;
  mesh.name = "quad";
  mesh.positions = {glm::dvec3(0, 0, 0), glm::dvec3(2, 0, 0), glm::dvec3(2, 1, 0),
                    glm::dvec3(0, 1, 0.5)};
  mesh.uvs = {glm::dvec2(0, 0), glm::dvec2(1, 0), glm::dvec2(1, 1), glm::dvec2(0, 1)};
  mesh.triangles = {glm::uvec3(0, 1, 2), glm::uvec3(0, 2, 3)};
  computeVertexNormals(mesh);
  const fs::path file = folder_ / "quad.ply";
  writeMeshes(file, std::span(&mesh, 1), MeshFileFormat::kPlyBinary);
  const ImportedModel model = readPlyFile(file, {});
  const TriangleMesh& read = model.parts[0].mesh;
  ASSERT_EQ(read.triangles, mesh.triangles);
  ASSERT_EQ(read.positions.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(read.positions[i], mesh.positions[i]) << i;
    EXPECT_EQ(read.normals[i], mesh.normals[i]) << i;
    ASSERT_EQ(read.uvs.size(), 4u);
    EXPECT_EQ(read.uvs[i], mesh.uvs[i]) << i;
  }

  // Big endian, double positions, ushort list counts, uint indices.
  std::string big =
      "ply\nformat binary_big_endian 1.0\nelement vertex 3\nproperty double x\n"
      "property double y\nproperty double z\nelement face 1\n"
      "property list ushort uint vertex_indices\nend_header\n";
  auto putBig = [&](const void* value, std::size_t n) {
    const char* bytes = static_cast<const char*>(value);
    for (std::size_t i = 0; i < n; ++i) big += bytes[n - 1 - i];
  };
  for (double v : {0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 3.0, 0.0}) putBig(&v, 8);
  const std::uint16_t three = 3;
  putBig(&three, 2);
  for (std::uint32_t i : {0u, 1u, 2u}) putBig(&i, 4);
  const ImportedModel bigModel = readPlyFile(write("big.ply", big), {});
  ASSERT_EQ(bigModel.parts[0].mesh.triangleCount(), 1u);
  EXPECT_EQ(bigModel.parts[0].mesh.positions[2], glm::dvec3(0, 3, 0));
}

// Found by fuzzing (tests/fuzz/regressions/mesh_ply/ply-list-count-1e29.ply): a list count
// of 1e29 was converted to a long for the message, undefined behaviour.
TEST_F(PlyReader, ListCountsThatAreNotSmallWholeNumbersAreErrors) {
  const std::string header =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list float int vertex_indices\nend_header\n"
      "0 0 0\n1 0 0\n0 1 0\n";
  EXPECT_EQ(errorOf(header + "1e29 0 1 2\n"),
            prefix() +
                "line 13, column 5: the face element's row 1 of 1: a list of 1e+29 items; a list "
                "holds a whole number of 0 to 1000000");
  EXPECT_EQ(errorOf(header + "2.5 0 1 2\n"),
            prefix() +
                "line 13, column 4: the face element's row 1 of 1: a list of 2.5 items; a list "
                "holds a whole number of 0 to 1000000");
  EXPECT_EQ(errorOf(header + "nan 0 1 2\n"),
            prefix() +
                "line 13, column 4: the face element's row 1 of 1: a list of nan items; a list "
                "holds a whole number of 0 to 1000000");
}

TEST_F(PlyReader, MalformedFilesAreLocatedErrors) {
  EXPECT_EQ(errorOf("ply\nformat ascii 2.0\nend_header\n"),
            prefix() +
                "line 2: 'format ascii 2.0' is not 'format "
                "ascii|binary_little_endian|binary_big_endian 1.0'");
  EXPECT_EQ(
      errorOf(kAsciiHeader + "0 0 0 255\n1 zero 0 0\n"),
      prefix() + "line 13, column 3: the vertex element's row 2 of 4, y: 'zero' is not a number");
  EXPECT_EQ(errorOf(kAsciiHeader + "0 0 0 255\n1 0 0 0\n1 1 0 0\n0 1 0 0\n3 0 1 4\n"),
            prefix() +
                "line 16, column 8: the face element's row 1 of 1 refers to vertex 4; the file "
                "has 4 vertices (0-based)");
  EXPECT_EQ(errorOf(kAsciiHeader + "0 0 0 255\n1 0 0\n"),
            prefix() +
                "line 13, column 6: the vertex element's row 2 of 4, red: the line ends early; "
                "the header promises more values");
  EXPECT_EQ(errorOf(kAsciiHeader + "0 0 0 255\n1 0 0 0\n"),
            prefix() +
                "line 14, column 1: the vertex element's row 3 of 4: the file ends here; the "
                "header promises 4 rows");
  EXPECT_EQ(errorOf("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
                    "property float y\nend_header\n0 0\n"),
            prefix() +
                "line 3: the vertex element has no x, y and z properties; a PLY mesh "
                "needs them");
  EXPECT_EQ(errorOf("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                    "property float y\nproperty float z\nelement face 1\nproperty int size\n"
                    "end_header\n0 0 0\n1 0 0\n0 1 0\n3\n"),
            prefix() +
                "line 7: the face element has no list property vertex_indices (or "
                "vertex_index); a PLY mesh needs one");
  // Binary: the byte where the data ends.
  std::string binary =
      "ply\nformat binary_little_endian 1.0\nelement vertex 2\nproperty float x\n"
      "property float y\nproperty float z\nend_header\n";
  const std::size_t header = binary.size();
  binary.append(12 + 4, '\0');
  EXPECT_EQ(errorOf(binary), prefix() + "byte " + std::to_string(header + 12 + 4) +
                                 ": the vertex element's row 2 of 2, y: the file ends here; the "
                                 "header promises more data");
  // No face at all: the importers' text.
  EXPECT_EQ(errorOf("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
                    "property float y\nproperty float z\nend_header\n0 0 0\n"),
            "s.yaml:3:7: error: the mesh file '" + (folder_ / "bad.ply").string() +
                "' holds no triangles (only points or lines, or nothing); a mesh needs faces");
}

}  // namespace
}  // namespace flypath::geometry
