#include "plot/contact_sheet.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "plot_test_support.h"

namespace flypath::plot {
namespace {

using testing::TempFolder;

TEST(ContactSheetLayout, TwelveWideFramesMakeFourColumnsOfThree) {
  const ContactSheetLayout layout = contactSheetLayout(12, 320, 180);
  EXPECT_EQ(layout.columns, 4);
  EXPECT_EQ(layout.rows, 3);
  EXPECT_EQ(layout.width, 2 * kSheetMargin + 4 * (320 + kSheetGap) - kSheetGap);
  EXPECT_EQ(layout.height, 2 * kSheetMargin + kSheetTitleHeight +
                               3 * (180 + kSheetLabelHeight + kSheetGap) - kSheetGap);
  ASSERT_EQ(layout.tiles.size(), 12u);
  // Row by row from the top left, on whole pixels.
  EXPECT_EQ(layout.tiles[0].x, kSheetMargin);
  EXPECT_EQ(layout.tiles[0].y, kSheetMargin + kSheetTitleHeight);
  EXPECT_EQ(layout.tiles[1].x, kSheetMargin + 320 + kSheetGap);
  EXPECT_EQ(layout.tiles[4].y,
            kSheetMargin + kSheetTitleHeight + 180 + kSheetLabelHeight + kSheetGap);
  EXPECT_EQ(layout.tiles[11].right(), layout.width - kSheetMargin);
  EXPECT_EQ(layout.tiles[11].bottom() + kSheetLabelHeight, layout.height - kSheetMargin);
}

TEST(ContactSheetLayout, ColumnsAsAskedAndNeverMoreThanTiles) {
  EXPECT_EQ(contactSheetLayout(12, 320, 180, 2).columns, 2);
  EXPECT_EQ(contactSheetLayout(12, 320, 180, 2).rows, 6);
  EXPECT_EQ(contactSheetLayout(3, 320, 180, 8).columns, 3);
  EXPECT_EQ(contactSheetLayout(1, 320, 180).columns, 1);
  EXPECT_EQ(contactSheetLayout(7, 320, 180).rows * contactSheetLayout(7, 320, 180).columns >= 7,
            true);
  // The whole sheet, margins and title included, is what comes closest to 16:9: three small
  // frames in one row (232 x 122, 1.90) rather than two rows (160 x 184, 0.87).
  EXPECT_EQ(contactSheetLayout(3, 64, 36).columns, 3);
  // Tall frames go in more columns than wide ones.
  EXPECT_GT(contactSheetLayout(12, 90, 160).columns, contactSheetLayout(12, 320, 180).columns);
}

// A tile of a colour gradient, different per tile, so every pixel is identifiable.
SheetTile gradientTile(int k, int w, int h) {
  SheetTile tile;
  tile.width = w;
  tile.height = h;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      tile.rgb.insert(tile.rgb.end(),
                      {std::uint8_t(40 * k), std::uint8_t(3 * x), std::uint8_t(5 * y)});
  tile.label = "frame " + std::to_string(k);
  return tile;
}

TEST(ContactSheet, PngHoldsEveryFramesOwnPixelsWhereTheLayoutPutsThem) {
  ContactSheet sheet;
  sheet.title = "scene along path";
  sheet.subtitle = "5 of 100 frames";
  for (int k = 0; k < 5; ++k) sheet.tiles.push_back(gradientTile(k, 64, 36));
  TempFolder folder;
  writeContactSheet(folder.file("sheet.png"), sheet);
  const testing::Picture picture = testing::readPicture(folder.file("sheet.png"));
  const ContactSheetLayout layout = contactSheetLayout(5, 64, 36);
  ASSERT_EQ(picture.width, layout.width);
  ASSERT_EQ(picture.height, layout.height);
  for (int k = 0; k < 5; ++k) {
    const PixelRect& r = layout.tiles[size_t(k)];
    int wrong = 0;
    for (int y = 0; y < 36; ++y)
      for (int x = 0; x < 64; ++x)
        if (picture.rgb(int(r.x) + x, int(r.y) + y) != glm::dvec3(40 * k, 3 * x, 5 * y)) ++wrong;
    EXPECT_EQ(wrong, 0) << "tile " << k;
    // Its label is under it: dark text pixels in the label band.
    int ink = 0;
    for (int y = int(r.bottom()); y < int(r.bottom()) + kSheetLabelHeight; ++y)
      for (int x = int(r.x); x < int(r.right()); ++x)
        if (picture.rgb(x, y).x < 128.0) ++ink;
    EXPECT_GT(ink, 20) << "tile " << k << " has no label";
  }
}

TEST(ContactSheet, ALongTitleWidensTheSheetAndLongLabelsFitTheirTiles) {
  ContactSheet sheet;
  sheet.title = "a title much wider than two small frames side by side on the sheet";
  for (int k = 0; k < 2; ++k) {
    sheet.tiles.push_back(gradientTile(k, 40, 30));
    sheet.tiles.back().label = "frame 12345   1234.56 s and more words than fit";
  }
  TempFolder folder;
  writeContactSheet(folder.file("sheet.png"), sheet);
  const testing::Picture picture = testing::readPicture(folder.file("sheet.png"));
  const ContactSheetLayout grid = contactSheetLayout(2, 40, 30, 2);
  EXPECT_GT(picture.width, grid.width + 200) << "as wide as the title";
  EXPECT_EQ(picture.height, grid.height);
  // Each label stays inside its tile's column: the gap between the tiles' label bands (and
  // everything right of the second) is blank.
  for (int y = int(grid.tiles[0].bottom()); y < int(grid.tiles[0].bottom()) + kSheetLabelHeight;
       ++y) {
    for (int x = int(grid.tiles[0].right()) + 1; x < int(grid.tiles[1].x) - 1; ++x)
      EXPECT_EQ(picture.rgb(x, y), glm::dvec3(255.0)) << x << ", " << y;
    for (int x = int(grid.tiles[1].right()) + 2; x < picture.width; ++x)
      EXPECT_EQ(picture.rgb(x, y), glm::dvec3(255.0)) << x << ", " << y;
  }
}

TEST(ContactSheet, SvgAndPdfEmbedTheFrames) {
  ContactSheet sheet;
  sheet.title = "t";
  for (int k = 0; k < 2; ++k) sheet.tiles.push_back(gradientTile(k, 16, 9));
  TempFolder folder;
  writeContactSheet(folder.file("sheet.svg"), sheet);
  writeContactSheet(folder.file("sheet.pdf"), sheet);
  const std::string svg = testing::readBytes(folder.file("sheet.svg"));
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("<image"), std::string::npos);
  EXPECT_EQ(testing::readBytes(folder.file("sheet.pdf")).substr(0, 5), "%PDF-");
}

TEST(ContactSheet, BadInputIsAnErrorAndWritesNothing) {
  TempFolder folder;
  ContactSheet sheet;
  EXPECT_THROW(writeContactSheet(folder.file("empty.png"), sheet), Error);
  sheet.tiles.push_back(gradientTile(0, 16, 9));
  sheet.tiles.push_back(gradientTile(1, 8, 9));
  EXPECT_THROW(writeContactSheet(folder.file("ragged.png"), sheet), Error);
  sheet.tiles.pop_back();
  EXPECT_THROW(writeContactSheet(folder.file("sheet.exr"), sheet), Error);
  EXPECT_THROW(writeContactSheet(folder.file("missing/sheet.png"), sheet), IoError);
  EXPECT_TRUE(folder.entries().empty());
}

}  // namespace
}  // namespace flypath::plot
