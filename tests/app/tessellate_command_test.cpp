// End-to-end tests of `flypath tessellate`: the mesh file it writes, the table it prints, and
// bad input that leaves nothing behind.

#include <gtest/gtest.h>

#include "cli_test_support.h"

namespace {

using namespace flypath::testing;

std::string exampleScene(const std::string& name) {
  return std::string(FLYPATH_SOURCE_DIR) + "/scenes/" + name;
}

// The numbers on the table row of `object` in `flypath tessellate` output: triangles,
// vertices, max deviation.
std::vector<double> tableRow(const std::string& out, const std::string& object) {
  for (const std::string& line : lines(out)) {
    std::istringstream in(line);
    std::string name, kind;
    double triangles = 0, vertices = 0, deviation = 0;
    if (in >> name >> kind >> triangles >> vertices >> deviation && name == object)
      return {triangles, vertices, deviation};
  }
  return {};
}

using TessellateCommand = FlypathCli;

TEST_F(TessellateCommand, WritesOneObjPerSceneObjectAndPrintsTheTable) {
  const fs::path obj = work_ / "torus.obj";
  const RunResult r = run({"tessellate", exampleScene("torus.yaml"), "-o", obj.string()});
  ASSERT_EQ(r.status, 0) << describe(r);
  const std::vector<double> torus = tableRow(r.out, "torus");
  ASSERT_EQ(torus.size(), 3u) << r.out;
  EXPECT_GT(torus[0], 1000);
  // scenes/torus.yaml asks for a tolerance of 0.002.
  EXPECT_GT(torus[2], 0.0);
  EXPECT_LE(torus[2], 0.002);
  const std::vector<double> plane = tableRow(r.out, "objects[1]");
  ASSERT_EQ(plane.size(), 3u) << r.out;
  EXPECT_EQ(plane[0], 2);

  // The file: one `o` per object, and as many `f` lines as the table's triangles.
  const std::string text = readFile(obj);
  size_t objects = 0, faces = 0, vertices = 0;
  for (const std::string& line : lines(text)) {
    objects += line.rfind("o ", 0) == 0;
    faces += line.rfind("f ", 0) == 0;
    vertices += line.rfind("v ", 0) == 0;
  }
  EXPECT_EQ(objects, 2u);
  EXPECT_EQ(faces, static_cast<size_t>(torus[0] + plane[0]));
  EXPECT_EQ(vertices, static_cast<size_t>(torus[1] + plane[1]));
  EXPECT_NE(text.find("o torus\n"), std::string::npos);
  EXPECT_EQ(workFiles(), (std::set<std::string>{"torus.obj"}));
}

TEST_F(TessellateCommand, WritesPly) {
  const fs::path ply = work_ / "vase.ply";
  const RunResult r = run({"tessellate", exampleScene("vase.yaml"), "-o", ply.string(), "--ascii"});
  ASSERT_EQ(r.status, 0) << describe(r);
  const std::string text = readFile(ply);
  EXPECT_EQ(text.rfind("ply\nformat ascii 1.0\n", 0), 0u) << text.substr(0, 200);
}

TEST_F(TessellateCommand, EveryBundledSceneTessellatesWithinItsTolerances) {
  for (const std::string scene : {"nurbs_sphere.yaml", "terrain.yaml", "demo.yaml"}) {
    const RunResult r =
        run({"tessellate", exampleScene(scene), "-o", (work_ / "out.ply").string(), "-q"});
    ASSERT_EQ(r.status, 0) << scene << "\n" << describe(r);
    EXPECT_EQ(r.err, "") << scene;
  }
}

TEST_F(TessellateCommand, BadSceneExitsWith2AndWritesNothing) {
  const fs::path scene = root_ / "bad.yaml";
  writeFile(scene,
            "objects:\n  - {type: nurbs_patch, points: [[[0,0,0], [0,1,0]], [[1,0,0]]],"
            " tessellation: {tolerance: 0}}\n");
  const RunResult r = run({"tessellate", scene.string(), "-o", (work_ / "out.obj").string()});
  EXPECT_EQ(r.status, 2) << describe(r);
  EXPECT_NE(r.err.find(scene.string() + ":2:54: error: objects[0].points[1] has 1 points"),
            std::string::npos)
      << r.err;
  EXPECT_TRUE(workFiles().empty());
}

TEST_F(TessellateCommand, UnknownExtensionExitsWith2BeforeAnyWork) {
  const RunResult r =
      run({"tessellate", exampleScene("torus.yaml"), "-o", (work_ / "out.stl").string()});
  EXPECT_EQ(r.status, 2) << describe(r);
  EXPECT_NE(r.err.find("out.stl"), std::string::npos) << r.err;
  EXPECT_TRUE(workFiles().empty());
}

TEST_F(TessellateCommand, OutputFolderThatIsAFileExitsWith1BeforeAnyWork) {
  writeFile(work_ / "no", "");
  const fs::path output = work_ / "no" / "such" / "out.obj";
  const RunResult r = run({"tessellate", exampleScene("torus.yaml"), "-o", output.string()});
  EXPECT_EQ(r.status, 1) << describe(r);
  EXPECT_EQ(r.err, output.string() + ": error: cannot write the file: " + (work_ / "no").string() +
                       " is a file, not a folder\n");
  EXPECT_EQ(r.out, "");  // no table: nothing was tessellated
  EXPECT_EQ(workFiles(), std::set<std::string>{"no"});
}

}  // namespace
