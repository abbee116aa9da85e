#include "geometry/ply_header.h"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "core/error.h"
#include "geometry/mesh_import.h"

namespace flypath::geometry {
namespace {

std::string problem(const std::string& text) {
  std::istringstream in(text);
  const std::optional<std::string> found = plyHeaderProblem(in);
  return found ? *found : "none";
}

const std::string kGood =
    "ply\nformat ascii 1.0\ncomment made by hand\nelement vertex 3\nproperty float x\n"
    "property float y\nproperty float z\nelement face 1\nproperty list uchar int "
    "vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";

TEST(PlyHeader, AcceptsWellFormedHeaders) {
  EXPECT_EQ(problem(kGood), "none");
  EXPECT_EQ(problem("ply\r\nformat binary_little_endian 1.0\r\nelement vertex 0\r\n"
                    "property float32 x\r\nend_header\r\n"),
            "none");
}

TEST(PlyHeader, NamesTheBadLine) {
  EXPECT_EQ(problem("plx\n"), "line 1: a PLY file starts with the line 'ply'");
  EXPECT_EQ(problem("ply\nformat ascii 2.0\n"),
            "line 2: 'format ascii 2.0' is not 'format ascii|binary_little_endian|"
            "binary_big_endian 1.0'");
  EXPECT_EQ(problem("ply\nformat ascii 1.0\nproperty float x\n"),
            "line 3: a property before any element");
  EXPECT_EQ(problem("ply\nformat ascii 1.0\nelement vertex -3\n"),
            "line 3: 'element vertex -3' is not 'element NAME COUNT' (COUNT a whole number)");
  // The header that made Assimp loop forever (fuzz_mesh_ply).
  EXPECT_EQ(problem("ply\nformat ascii 1.0\nelement vertex 24\nproperty float x\n"
                    "property float 0 0 0 -1 0\n1 0 1 0 -1 0\n"),
            "line 5: 'property float 0 0 0 -1 0' is not 'property TYPE NAME' or 'property "
            "list COUNT_TYPE TYPE NAME'");
  EXPECT_EQ(problem("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"),
            "the PLY header has no end_header line");
  EXPECT_EQ(problem(std::string("ply\nformat ascii 1.0\ncomment a\0b\n", 33)),
            "line 3: the PLY header holds a NUL byte; it must be text up to end_header");
}

// The regression input itself, through importMesh: a located error at once, no hang.
TEST(PlyHeader, ImportMeshRefusesTheHangingFileWithALocatedError) {
  const std::string file =
      FLYPATH_SOURCE_DIR "/tests/fuzz/regressions/mesh_ply/hang-assimp-header-without-end";
  // importMesh takes .ply files only: copy it under that extension.
  const std::string copy = ::testing::TempDir() + "flypath_hang_header.ply";
  {
    std::ifstream in(file, std::ios::binary);
    std::ofstream out(copy, std::ios::binary);
    out << in.rdbuf();
  }
  try {
    importMesh(copy);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              copy + ": error: cannot load the mesh file '" + copy +
                  "': line 10: 'property float 0 0 0 -1 0' is not 'property TYPE NAME' or "
                  "'property list COUNT_TYPE TYPE NAME'");
  }
  std::remove(copy.c_str());
}

}  // namespace
}  // namespace flypath::geometry
