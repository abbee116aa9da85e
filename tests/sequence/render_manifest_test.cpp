#include "sequence/render_manifest.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

#include <gtest/gtest.h>

#include "core/error.h"
#include "sequence_test_support.h"

namespace flypath::sequence {
namespace {

namespace fs = std::filesystem;
using testing::errorText;

RenderManifest example() {
  RenderManifest manifest;
  manifest.version = "0.1.0";
  manifest.pattern = "frame_####.exr";
  manifest.inputs = {{"scene", fingerprint("scene text")}, {"path", fingerprint("path text")}};
  manifest.settings = {{"size", "64x36"}, {"spp", "2"}, {"bounces", "4"}};
  manifest.notes = {{"embree_isa", "avx2"}};
  return manifest;
}

class ManifestFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = fs::temp_directory_path() /
              ("flypath_manifest_test_" + std::to_string(::getpid()) + "_" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(folder_);
    fs::create_directories(folder_);
  }
  void TearDown() override { fs::remove_all(folder_); }
  std::string manifestBytes() const {
    std::ifstream in(folder_ / kManifestFileName, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }
  fs::path folder_;
};

TEST(Fingerprint, Is32HexDigitsAndTellsBytesApart) {
  const std::string a = fingerprint("spp: 2");
  EXPECT_EQ(a.size(), 32u);
  EXPECT_EQ(a.find_first_not_of("0123456789abcdef"), std::string::npos);
  EXPECT_EQ(a, fingerprint("spp: 2"));
  EXPECT_NE(a, fingerprint("spp: 3"));
  EXPECT_NE(fingerprint(""), fingerprint(std::string(1, '\0')));
  // FNV-1a 64 of "" is its offset basis: the first half is the standard hash.
  EXPECT_EQ(fingerprint("").substr(0, 16), "cbf29ce484222325");
  // FNV-1a 64 of "a" (the published test vector).
  EXPECT_EQ(fingerprint("a").substr(0, 16), "af63dc4c8601ec8c");
}

// A file is read in pieces (1 MB), and its fingerprint is that of its whole contents.
TEST(Fingerprint, OfAFileIsOfItsBytesWhateverItsSize) {
  const fs::path file = fs::temp_directory_path() / "flypath_fingerprint_test.bin";
  for (std::size_t size : {std::size_t(0), std::size_t(1) << 20, (std::size_t(5) << 20) + 7}) {
    std::string bytes(size, '\0');
    for (std::size_t i = 0; i < size; ++i) bytes[i] = char((i * 2654435761u) >> 13);
    std::ofstream(file, std::ios::binary) << bytes;
    EXPECT_EQ(fileFingerprint(file), fingerprint(bytes)) << size;
  }
  fs::remove(file);
  EXPECT_THROW(fileFingerprint(file), IoError);
}

TEST(ManifestChanges, NamesEveryChangedSettingWithOldAndNewValue) {
  const RenderManifest before = example();
  EXPECT_TRUE(manifestChanges(before, before).empty());
  RenderManifest now = before;
  now.settings[1].second = "4";
  now.notes = {{"embree_isa", "sse4.2"}};  // notes are not compared
  EXPECT_EQ(manifestChanges(before, now), std::vector<std::string>{"spp 2 → 4"});
  now.inputs[0].second = fingerprint("edited scene");
  now.version = "0.2.0";
  now.settings.emplace_back("alpha", "no");
  const std::vector<std::string> expected = {"flypath version 0.1.0 → 0.2.0",
                                             "the scene's contents (fingerprint " +
                                                 before.inputs[0].second.substr(0, 8) + "… → " +
                                                 now.inputs[0].second.substr(0, 8) + "…)",
                                             "spp 2 → 4", "alpha (none) → no"};
  EXPECT_EQ(manifestChanges(before, now), expected);
}

TEST_F(ManifestFolder, WritesReadsAndKeepsAnExistingOne) {
  EXPECT_FALSE(readManifest(folder_).has_value());
  EXPECT_TRUE(publishManifest(folder_, example(), false).empty());
  EXPECT_EQ(manifestBytes(), manifestText(example()));
  const std::optional<RenderManifest> read = readManifest(folder_);
  ASSERT_TRUE(read.has_value());
  EXPECT_EQ(manifestText(*read), manifestText(example()));
  // A second writer with the same settings agrees; one with others is told what differs and
  // the file stays as it was.
  EXPECT_TRUE(publishManifest(folder_, example(), false).empty());
  RenderManifest other = example();
  other.settings[0].second = "128x72";
  EXPECT_EQ(publishManifest(folder_, other, false),
            std::vector<std::string>{"size 64x36 → 128x72"});
  EXPECT_EQ(manifestBytes(), manifestText(example()));
  // Replacing is explicit.
  EXPECT_TRUE(publishManifest(folder_, other, true).empty());
  EXPECT_EQ(manifestBytes(), manifestText(other));
  // No temporary file is left behind.
  size_t files = 0;
  for (const auto& entry : fs::directory_iterator(folder_)) {
    (void)entry;
    ++files;
  }
  EXPECT_EQ(files, 1u);
}

TEST_F(ManifestFolder, ABrokenManifestIsALocatedError) {
  std::ofstream(folder_ / kManifestFileName) << "{\"spp\": 2}";
  EXPECT_EQ(errorText([&] { readManifest(folder_); }),
            (folder_ / kManifestFileName).string() +
                ": error: this is not a flypath manifest (it should hold the settings the "
                "folder's frames were rendered with); remove it, or render with --overwrite");
}

// Many processes publishing at once into one folder (shards starting together on a shared
// disk): exactly one file, whole, and every writer agrees with it.
TEST_F(ManifestFolder, ConcurrentWritersAgreeOnOneWholeFile) {
  for (int round = 0; round < 5; ++round) {
    fs::remove(folder_ / kManifestFileName);
    std::vector<pid_t> children;
    for (int k = 0; k < 8; ++k) {
      const pid_t pid = ::fork();
      ASSERT_GE(pid, 0);
      if (pid == 0) {
        int status = 0;
        try {
          status = publishManifest(folder_, example(), false).empty() ? 0 : 3;
        } catch (...) {
          status = 4;
        }
        ::_exit(status);
      }
      children.push_back(pid);
    }
    for (pid_t pid : children) {
      int status = 0;
      ASSERT_EQ(::waitpid(pid, &status, 0), pid);
      EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "round " << round;
    }
    EXPECT_EQ(manifestBytes(), manifestText(example())) << "round " << round;
    size_t files = 0;
    for (const auto& entry : fs::directory_iterator(folder_)) {
      (void)entry;
      ++files;
    }
    EXPECT_EQ(files, 1u) << "round " << round;
  }
}

}  // namespace
}  // namespace flypath::sequence
