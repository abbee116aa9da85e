#include "image/image_format.h"

#include <string>

#include <gtest/gtest.h>

#include "core/error.h"

namespace flypath::image {
namespace {

std::string formatError(const std::string& path) {
  try {
    imageFormatFromPath(path);
  } catch (const IoError&) {
    return "an IoError, not an input error";
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(ImageFormatFromPath, KnownExtensionsAnyCase) {
  EXPECT_EQ(imageFormatFromPath("out/frame_0001.exr"), ImageFormat::Exr);
  EXPECT_EQ(imageFormatFromPath("out/frame_0001.EXR"), ImageFormat::Exr);
  EXPECT_EQ(imageFormatFromPath("frame.png"), ImageFormat::Png);
  EXPECT_EQ(imageFormatFromPath("frame.Png"), ImageFormat::Png);
  EXPECT_EQ(imageFormatFromPath("frame.jpg"), ImageFormat::Jpeg);
  EXPECT_EQ(imageFormatFromPath("frame.jpeg"), ImageFormat::Jpeg);
  EXPECT_EQ(imageFormatFromPath("frame.JPG"), ImageFormat::Jpeg);
  EXPECT_EQ(imageFormatFromPath("frame.tif"), ImageFormat::Tiff);
  EXPECT_EQ(imageFormatFromPath("frame.tiff"), ImageFormat::Tiff);
  EXPECT_EQ(imageFormatFromPath("a.b/frame_####.TIFF"), ImageFormat::Tiff);
}

TEST(ImageFormatFromPath, UnknownExtensionError) {
  EXPECT_EQ(formatError("out/frame.bmpx"),
            "out/frame.bmpx: error: unknown image extension '.bmpx'; use .exr, .png, .jpg or .tif");
  EXPECT_EQ(formatError("out/frame.exr.gz"),
            "out/frame.exr.gz: error: unknown image extension '.gz'; use .exr, .png, .jpg or .tif");
  EXPECT_EQ(formatError("out.exr/frame"),
            "out.exr/frame: error: the file name has no image extension; use .exr, .png, .jpg or "
            ".tif");
}

TEST(ImageFormat, DisplayFormatsAndNames) {
  EXPECT_FALSE(isDisplayFormat(ImageFormat::Exr));
  EXPECT_TRUE(isDisplayFormat(ImageFormat::Png));
  EXPECT_TRUE(isDisplayFormat(ImageFormat::Jpeg));
  EXPECT_TRUE(isDisplayFormat(ImageFormat::Tiff));
  EXPECT_STREQ(imageFormatName(ImageFormat::Exr), "openexr");
  EXPECT_STREQ(imageFormatName(ImageFormat::Tiff), "tiff");
}

}  // namespace
}  // namespace flypath::image
