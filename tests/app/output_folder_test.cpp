// End-to-end tests of the output folders of every command that writes a file, run as a user
// runs them: missing folders are created (mkdir -p) and reported once; a folder that cannot be
// one (a file in the way, no permission) is exit 1 before any work, with nothing written; and
// a single rendered frame may go to a name without a frame number.

#include <unistd.h>

#include <gtest/gtest.h>

#include "cli_test_support.h"
#include "tiny_render_scene.h"

namespace {

using namespace flypath::testing;

size_t occurrences(const std::string& text, const std::string& part) {
  size_t count = 0;
  for (size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++count;
  return count;
}

// Every file and folder under `folder`, relative to it.
std::set<std::string> tree(const fs::path& folder) {
  std::set<std::string> names;
  for (const auto& entry : fs::recursive_directory_iterator(folder))
    names.insert(fs::relative(entry.path(), folder).string());
  return names;
}

// The lines of the progress a long command prints while it works (render, preview,
// tessellate): their absence shows that no work was done.
bool showsWork(const std::string& err) {
  for (const char* progress : {"building the scene", "frame ", "triangles", "wrote"})
    if (err.find(progress) != std::string::npos) return true;
  return false;
}

class OutputFolder : public TinyRenderCli {
 protected:
  OutputFolder() : TinyRenderCli({.width = 32, .height = 18, .spp = 1, .bounces = 1}) {}

  // The command line of each command that writes a file, writing to `output` (whose
  // extension is its own: see extension()).
  std::vector<std::string> commandLine(const std::string& command, const fs::path& output) const {
    const std::string scene = (root_ / "scene.yaml").string();
    const std::string path = (root_ / "path.yaml").string();
    if (command == "sample") return {"sample", path, "-o", output.string()};
    if (command == "plot") return {"plot", path, "--scene", scene, "-o", output.string()};
    if (command == "preview")
      return {"preview", scene, path, "-o", output.string(), "--count", "2", "--spp", "1"};
    if (command == "render") return {"render", scene, path, "-o", output.string()};
    return {"tessellate", scene, "-o", output.string()};
  }
  static std::string outputName(const std::string& command) {
    if (command == "sample") return "out.csv";
    if (command == "plot" || command == "preview") return "out.png";
    if (command == "render") return "f_###.png";
    return "out.obj";
  }
  // The files a successful run writes into its output folder.
  static std::set<std::string> writtenFiles(const std::string& command) {
    if (command == "render")
      return {"f_000.png", "f_001.png", "f_002.png", "f_003.png", "f_004.png", "f_005.png"};
    return {outputName(command)};
  }

  const std::vector<std::string> commands_ = {"sample", "plot", "preview", "render", "tessellate"};
};

TEST_F(OutputFolder, EveryCommandCreatesMissingNestedFoldersAndSaysSoOnce) {
  for (const std::string& command : commands_) {
    const fs::path folder = work_ / command / "nested" / "deeper";
    const RunResult r = run(commandLine(command, folder / outputName(command)));
    ASSERT_EQ(r.status, 0) << command << ": " << describe(r);
    std::set<std::string> files;
    for (const auto& entry : fs::directory_iterator(folder))
      files.insert(entry.path().filename().string());
    files.erase(".flypath-manifest.json");  // render's settings record (render_faults_test)
    EXPECT_EQ(files, writtenFiles(command)) << command;
    EXPECT_EQ(occurrences(r.err, "created the folder " + folder.string() + "\n"), 1u)
        << command << ": " << r.err;
    EXPECT_EQ(occurrences(r.err, "created the folder"), 1u) << command << ": " << r.err;

    // The second time the folder exists: nothing to report (render overwrites its frames).
    std::vector<std::string> again = commandLine(command, folder / outputName(command));
    if (command == "render") again.push_back("--overwrite");
    const RunResult second = run(again);
    ASSERT_EQ(second.status, 0) << command << ": " << describe(second);
    EXPECT_EQ(occurrences(second.err, "created the folder"), 0u) << command << ": " << second.err;
  }
}

TEST_F(OutputFolder, QuietCommandsCreateTheFolderSilently) {
  for (const std::string command : {"sample", "render"}) {
    std::vector<std::string> args = commandLine(command, work_ / command / outputName(command));
    args.push_back("-q");
    const RunResult r = run(args);
    ASSERT_EQ(r.status, 0) << command << ": " << describe(r);
    EXPECT_EQ(r.err, "") << command;
    EXPECT_TRUE(fs::is_directory(work_ / command)) << command;
  }
}

TEST_F(OutputFolder, AFileInTheWayIsExit1BeforeAnyWorkAndWritesNothing) {
  writeFile(work_ / "blocker", "not a folder");
  for (const std::string& command : commands_) {
    // The file is the parent itself, and further up the path.
    for (const fs::path& output : {work_ / "blocker" / outputName(command),
                                   work_ / "blocker" / "a" / "b" / outputName(command)}) {
      const RunResult r = run(commandLine(command, output));
      EXPECT_EQ(r.status, 1) << command << ": " << describe(r);
      const std::string file =
          command == "render" ? (output.parent_path() / "f_000.png").string() : output.string();
      EXPECT_EQ(r.err, file + ": error: cannot write the file: " + (work_ / "blocker").string() +
                           " is a file, not a folder\n")
          << command;
      EXPECT_FALSE(showsWork(r.err)) << command << ": " << r.err;
      EXPECT_EQ(r.out, "") << command;
      EXPECT_EQ(tree(work_), std::set<std::string>{"blocker"}) << command;
      EXPECT_EQ(readFile(work_ / "blocker"), "not a folder") << command;
    }
  }
}

// A folder no file can be created in. Root may write anywhere, so as root the commands run
// as the user nobody (through setpriv); without setpriv the test cannot make the folder
// unwritable and skips.
TEST_F(OutputFolder, AnUnwritableParentIsExit1BeforeAnyWorkAndWritesNothing) {
  const fs::path locked = work_ / "locked";
  fs::create_directories(locked);
  fs::permissions(locked, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                              fs::perms::group_exec | fs::perms::others_read |
                              fs::perms::others_exec);
  std::vector<std::string> prefix;
  if (::geteuid() == 0) {
    if (std::system("command -v setpriv >/dev/null 2>&1") != 0)
      GTEST_SKIP() << "running as root and setpriv (util-linux) is not installed, so no folder "
                      "can be made unwritable";
    prefix = {"--reuid=65534", "--regid=65534", "--clear-groups"};
  }
  for (const std::string& command : commands_) {
    for (const bool nested : {false, true}) {
      const fs::path folder = nested ? locked / "new" / "frames" : locked;
      const fs::path output = folder / outputName(command);
      std::vector<std::string> args = commandLine(command, output);
      const RunResult r = prefix.empty() ? run(args) : runAs(prefix, args);
      EXPECT_EQ(r.status, 1) << command << ": " << describe(r);
      const std::string file =
          command == "render" ? (folder / "f_000.png").string() : output.string();
      const std::string reason = nested ? "cannot create the folder " + (locked / "new").string()
                                        : "cannot create a file in the folder " + locked.string();
      EXPECT_EQ(r.err, file + ": error: cannot write the file: " + reason + ": Permission denied\n")
          << command;
      EXPECT_FALSE(showsWork(r.err)) << command << ": " << r.err;
      EXPECT_TRUE(fs::is_empty(locked)) << command;
    }
  }
  fs::permissions(locked, fs::perms::owner_all);
}

TEST_F(OutputFolder, ASingleFrameMayBeWrittenToANameWithoutANumber) {
  const RunResult r =
      run({"render", (root_ / "scene.yaml").string(), (root_ / "path.yaml").string(), "--frames",
           "4", "-o", (work_ / "stills" / "still.png").string(), "-q"});
  ASSERT_EQ(r.status, 0) << describe(r);
  EXPECT_EQ(tree(work_),
            (std::set<std::string>{"stills", "stills/.flypath-manifest.json", "stills/still.png"}));
  // A PNG of the scene's size: its signature, then the IHDR chunk's width and height (big
  // endian; PNG 1.2, 11.2.2). The pixels are compared with a numbered frame's below.
  const std::string png = readFile(work_ / "stills" / "still.png");
  ASSERT_GE(png.size(), 24u);
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(png.substr(12, 4), "IHDR");
  const auto bigEndian = [&](size_t at) {
    return (unsigned(static_cast<unsigned char>(png[at])) << 24) |
           (unsigned(static_cast<unsigned char>(png[at + 1])) << 16) |
           (unsigned(static_cast<unsigned char>(png[at + 2])) << 8) |
           unsigned(static_cast<unsigned char>(png[at + 3]));
  };
  EXPECT_EQ(bigEndian(16), 32u);
  EXPECT_EQ(bigEndian(20), 18u);

  // It is frame 4 exactly as a numbered sequence writes it (every frame's camera differs).
  ASSERT_EQ(run({"render", (root_ / "scene.yaml").string(), (root_ / "path.yaml").string(),
                 "--frames", "4", "-o", (work_ / "seq" / "f_####.png").string(), "-q"})
                .status,
            0);
  EXPECT_EQ(readFile(work_ / "stills" / "still.png"), readFile(work_ / "seq" / "f_0004.png"));

  // Once it exists, the usual protection applies.
  const RunResult again =
      run({"render", (root_ / "scene.yaml").string(), (root_ / "path.yaml").string(), "--frames",
           "4", "-o", (work_ / "stills" / "still.png").string(), "-q"});
  EXPECT_EQ(again.status, 2) << describe(again);
  EXPECT_NE(again.err.find("the frame file exists already"), std::string::npos) << again.err;
}

TEST_F(OutputFolder, SeveralFramesToANameWithoutANumberIsTodaysError) {
  const std::string output = (work_ / "still.png").string();
  const std::string expected = "--output: error: the output pattern '" + output +
                               "' has no frame number placeholder; use #### or %04d\n";
  for (const std::vector<std::string>& selection :
       {std::vector<std::string>{"--frames", "3,4"}, std::vector<std::string>{},
        // Each shard would write the same name: the whole selection counts.
        std::vector<std::string>{"--frames", "3-4", "--shard", "1/2"}}) {
    std::vector<std::string> args = {"render", (root_ / "scene.yaml").string(),
                                     (root_ / "path.yaml").string(), "-o", output};
    args.insert(args.end(), selection.begin(), selection.end());
    const RunResult r = run(args);
    EXPECT_EQ(r.status, 2) << describe(r);
    EXPECT_EQ(r.err, expected);
    EXPECT_TRUE(workFiles().empty());
  }
}

}  // namespace
