#include "image/image_reader.h"

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "image/image_writer.h"
#include "image_test_support.h"

namespace flypath::image {
namespace {

using testing::fileContents;
using testing::TemporaryFolder;
using testing::testFilm;
using testing::writeFileContents;

constexpr int kImageWidth = 64;
constexpr int kImageHeight = 48;

const char* const kNames[] = {"frame.exr", "frame.png", "frame.jpg", "frame.tif"};

TEST(IsCompleteImage, AcceptsCompleteFramesOfTheExpectedSize) {
  TemporaryFolder folder;
  for (const char* name : kNames) {
    const std::string path = folder.file(name);
    writeImage(path, testFilm(kImageWidth, kImageHeight), ImageWriteOptions{}, FrameMetadata{});
    EXPECT_TRUE(isCompleteImage(path, kImageWidth, kImageHeight)) << name;
    const int channels = std::string(name) == "frame.jpg" ? 3 : 4;
    EXPECT_TRUE(isCompleteImage(path, kImageWidth, kImageHeight, channels)) << name;
    EXPECT_FALSE(isCompleteImage(path, kImageWidth, kImageHeight, channels == 3 ? 4 : 3)) << name;
    EXPECT_FALSE(isCompleteImage(path, kImageWidth + 1, kImageHeight)) << name;
    EXPECT_FALSE(isCompleteImage(path, kImageWidth, kImageHeight - 1)) << name;
  }
}

TEST(IsCompleteImage, RejectsMissingAndNonImageFiles) {
  TemporaryFolder folder;
  EXPECT_FALSE(isCompleteImage(folder.file("missing.exr"), kImageWidth, kImageHeight));
  EXPECT_FALSE(isCompleteImage(folder.path().string(), kImageWidth, kImageHeight));  // a folder
  writeFileContents(folder.file("garbage.png"), std::string(5000, 'x'));
  EXPECT_FALSE(isCompleteImage(folder.file("garbage.png"), kImageWidth, kImageHeight));
  writeFileContents(folder.file("empty.exr"), "");
  EXPECT_FALSE(isCompleteImage(folder.file("empty.exr"), kImageWidth, kImageHeight));
}

// What an interrupted writer without the temporary-file discipline would leave: the file
// cut anywhere, from its first bytes to its last.
TEST(IsCompleteImage, RejectsTruncatedFiles) {
  TemporaryFolder folder;
  for (const char* name : kNames) {
    const std::string path = folder.file(name);
    writeImage(path, testFilm(kImageWidth, kImageHeight), ImageWriteOptions{}, FrameMetadata{});
    const std::string whole = fileContents(path);
    const std::string cutPath = folder.file(std::string("cut_") + name);
    for (size_t keep : {size_t{16}, whole.size() / 4, whole.size() / 2, whole.size() - 64,
                        whole.size() - 2, whole.size() - 1}) {
      writeFileContents(cutPath, whole.substr(0, keep));
      EXPECT_FALSE(isCompleteImage(cutPath, kImageWidth, kImageHeight))
          << name << " cut to " << keep << " of " << whole.size() << " bytes";
    }
  }
}

// Small files cut at every byte: no cut is mistaken for a whole file.
TEST(IsCompleteImage, RejectsSmallFilesCutAtEveryByte) {
  TemporaryFolder folder;
  for (const char* name : kNames) {
    const std::string path = folder.file(name);
    writeImage(path, testFilm(6, 5), ImageWriteOptions{}, FrameMetadata{});
    ASSERT_TRUE(isCompleteImage(path, 6, 5)) << name;
    const std::string whole = fileContents(path);
    for (size_t keep = 0; keep < whole.size(); ++keep) {
      // A new file each time: rewriting one in place makes ext4 flush it on every close.
      const std::string cutPath = folder.file("cut_" + std::to_string(keep) + "_" + name);
      writeFileContents(cutPath, whole.substr(0, keep));
      ASSERT_FALSE(isCompleteImage(cutPath, 6, 5))
          << name << " cut to " << keep << " of " << whole.size() << " bytes";
      std::filesystem::remove(cutPath);
    }
  }
}

}  // namespace
}  // namespace flypath::image
