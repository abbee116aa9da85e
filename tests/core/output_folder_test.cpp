#include "core/output_folder.h"

#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <unistd.h>

#include <gtest/gtest.h>

#include "core/error.h"

namespace flypath {
namespace {

namespace fs = std::filesystem;

class OutputFolderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("flypath_output_folder_test_" + std::to_string(::getpid()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }

  // Everything under root_, relative to it.
  std::set<std::string> tree() const {
    std::set<std::string> names;
    for (const auto& entry : fs::recursive_directory_iterator(root_))
      names.insert(fs::relative(entry.path(), root_).string());
    return names;
  }
  // The whole message of the IoError that preparing `file` throws ("" if none).
  static std::string errorOf(const fs::path& file) {
    try {
      prepareOutputFolder(file.string());
    } catch (const IoError& e) {
      return e.what();
    }
    return "";
  }

  fs::path root_;
};

TEST_F(OutputFolderTest, CreatesMissingFoldersOutermostFirst) {
  const fs::path file = root_ / "a" / "b" / "c" / "f.png";
  const PreparedFolder prepared = prepareOutputFolder(file.string());
  EXPECT_EQ(prepared.folder, (root_ / "a" / "b" / "c").string());
  EXPECT_EQ(prepared.created,
            (std::vector<std::string>{(root_ / "a").string(), (root_ / "a" / "b").string(),
                                      (root_ / "a" / "b" / "c").string()}));
  // The folders and nothing else: the probe file is gone.
  EXPECT_EQ(tree(), (std::set<std::string>{"a", "a/b", "a/b/c"}));
}

TEST_F(OutputFolderTest, KeepsExistingFoldersAndCreatesOnlyTheRest) {
  fs::create_directories(root_ / "a");
  std::ofstream(root_ / "a" / "keep.txt") << "x";
  const PreparedFolder prepared = prepareOutputFolder((root_ / "a" / "b" / "f.csv").string());
  EXPECT_EQ(prepared.created, std::vector<std::string>{(root_ / "a" / "b").string()});
  EXPECT_EQ(tree(), (std::set<std::string>{"a", "a/b", "a/keep.txt"}));

  const PreparedFolder again = prepareOutputFolder((root_ / "a" / "b" / "f.csv").string());
  EXPECT_TRUE(again.created.empty());
  EXPECT_EQ(tree(), (std::set<std::string>{"a", "a/b", "a/keep.txt"}));
}

TEST_F(OutputFolderTest, ABareFileNameIsTheCurrentFolder) {
  const fs::path previous = fs::current_path();
  fs::current_path(root_);
  const PreparedFolder prepared = prepareOutputFolder("f.png");
  fs::current_path(previous);
  EXPECT_EQ(prepared.folder, ".");
  EXPECT_TRUE(prepared.created.empty());
  EXPECT_TRUE(tree().empty());
}

TEST_F(OutputFolderTest, SymbolicLinksToFoldersAreFolders) {
  fs::create_directories(root_ / "real");
  fs::create_directory_symlink(root_ / "real", root_ / "link");
  const PreparedFolder prepared = prepareOutputFolder((root_ / "link" / "x" / "f.png").string());
  EXPECT_EQ(prepared.created, std::vector<std::string>{(root_ / "link" / "x").string()});
  EXPECT_TRUE(fs::is_directory(root_ / "real" / "x"));
}

TEST_F(OutputFolderTest, AFileInTheWayIsAnIoErrorAndLeavesNothing) {
  std::ofstream(root_ / "a") << "x";
  const fs::path file = root_ / "a" / "f.png";
  EXPECT_EQ(errorOf(file), file.string() + ": error: cannot write the file: " +
                               (root_ / "a").string() + " is a file, not a folder");
  // Further up, after a folder this call would have created.
  fs::create_directories(root_ / "d");
  std::ofstream(root_ / "d" / "e") << "x";
  const fs::path deeper = root_ / "d" / "e" / "g" / "f.png";
  EXPECT_EQ(errorOf(deeper), deeper.string() + ": error: cannot write the file: " +
                                 (root_ / "d" / "e").string() + " is a file, not a folder");
  EXPECT_EQ(tree(), (std::set<std::string>{"a", "d", "d/e"}));
}

TEST_F(OutputFolderTest, AFolderThatTakesNoFileIsAnIoErrorAndLeavesNothing) {
  // Root may write into any folder whatever its mode, but not into /proc; others are held by
  // the folder's mode.
  if (::geteuid() == 0) {
    const fs::path file = "/proc/flypath-output-folder-test/f.png";
    EXPECT_EQ(errorOf(file), file.string() +
                                 ": error: cannot write the file: cannot create the folder "
                                 "/proc/flypath-output-folder-test: No such file or directory");
    EXPECT_FALSE(fs::exists("/proc/flypath-output-folder-test"));
    return;
  }
  fs::create_directories(root_ / "locked");
  fs::permissions(root_ / "locked", fs::perms::owner_read | fs::perms::owner_exec);
  const fs::path direct = root_ / "locked" / "f.png";
  EXPECT_EQ(errorOf(direct), direct.string() +
                                 ": error: cannot write the file: cannot create a file in the "
                                 "folder " +
                                 (root_ / "locked").string() + ": Permission denied");
  const fs::path nested = root_ / "locked" / "new" / "f.png";
  EXPECT_EQ(errorOf(nested), nested.string() +
                                 ": error: cannot write the file: cannot create the folder " +
                                 (root_ / "locked" / "new").string() + ": Permission denied");
  fs::permissions(root_ / "locked", fs::perms::owner_all);
  EXPECT_EQ(tree(), std::set<std::string>{"locked"});
}

}  // namespace
}  // namespace flypath
