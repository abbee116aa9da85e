#include "geometry/ply_reader.h"

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "core/error.h"
#include "geometry/mesh_writer.h"
#include "geometry/worker_threads.h"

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

// A big binary file (more rows than one parallel range): read in parallel, it gives the same
// mesh with 1 and 2 threads as the writer wrote (normals renormalized, to the last bit the same
// with either); a quad, or an index out of range, far into the faces sends it the row-by-row
// way, which still reads the quad as two triangles and names the byte just past the bad index
// (where every binary error points).
TEST_F(PlyReader, BigBinaryFilesReadInParallelAndFallBackWhereTheRowsDiffer) {
  TriangleMesh grid;
  grid.name = "grid";
  const int n = 201;  // 201 x 201 vertices, 80,000 triangles
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < n; ++k)
      grid.positions.emplace_back(i * 0.1, k * 0.1, 0.01 * ((i * 7 + k * 3) % 11));
  for (int i = 0; i + 1 < n; ++i)
    for (int k = 0; k + 1 < n; ++k) {
      const unsigned a = unsigned(i * n + k), b = a + 1, c = a + unsigned(n), d = c + 1;
      grid.triangles.emplace_back(a, c, b);
      grid.triangles.emplace_back(b, c, d);
    }
  computeVertexNormals(grid);
  const fs::path file = folder_ / "grid.ply";
  writeMeshes(file, std::span(&grid, 1), MeshFileFormat::kPlyBinary);
  TriangleMesh read[2];
  for (int threads : {1, 2}) {
    WorkerThreads workers(threads);
    workers.run([&] { read[threads - 1] = readPlyFile(file, {}).parts.at(0).mesh; });
    EXPECT_EQ(read[threads - 1].triangles, grid.triangles) << threads << " threads";
    EXPECT_EQ(read[threads - 1].positions, grid.positions) << threads << " threads";
    ASSERT_EQ(read[threads - 1].normals.size(), grid.normals.size());
    for (std::size_t i = 0; i < grid.normals.size(); ++i)
      ASSERT_NEAR(glm::length(read[threads - 1].normals[i] - grid.normals[i]), 0.0, 1e-15) << i;
  }
  EXPECT_EQ(read[1].normals, read[0].normals);

  // The file's bytes: the header, then the vertices (6 doubles each), then the faces (a
  // uchar count and three uint indices each).
  std::string bytes;
  {
    std::ifstream in(file, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  const std::size_t facesAt = bytes.size() - grid.triangles.size() * 13;
  ASSERT_EQ(std::uint8_t(bytes[facesAt]), 3u);
  // Face 70,000 out of range: the row-by-row way names its byte.
  std::string bad = bytes;
  const std::size_t badIndexAt = facesAt + 70000 * 13 + 1 + 4;
  const std::uint32_t huge = 99999999;
  std::memcpy(&bad[badIndexAt], &huge, 4);
  EXPECT_EQ(errorOf(bad), prefix() + "byte " + std::to_string(badIndexAt + 4) +
                              ": the face element's row 70001 of 80000 refers to vertex 99999999; "
                              "the file has 40401 vertices (0-based)");
  // The last face a quad (one more index, the header's count unchanged): two triangles there.
  std::string quad = bytes;
  const std::size_t lastAt = facesAt + (grid.triangles.size() - 1) * 13;
  quad[lastAt] = 4;
  const std::uint32_t extra = 0;
  quad.append(reinterpret_cast<const char*>(&extra), 4);
  const TriangleMesh withQuad = readPlyFile(write("quad.ply", quad), {}).parts.at(0).mesh;
  ASSERT_EQ(withQuad.triangleCount(), grid.triangles.size() + 1);
  EXPECT_EQ(withQuad.triangles[grid.triangles.size() - 1], grid.triangles.back());
  const glm::uvec3 last = grid.triangles.back();
  EXPECT_EQ(withQuad.triangles.back(), glm::uvec3(last.x, last.z, 0));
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
