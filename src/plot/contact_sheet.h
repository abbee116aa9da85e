#pragma once

// `flypath preview`: a contact sheet, frames of a path tiled in a grid, each labelled, under
// a title. Written as PNG, SVG or PDF (the frames embedded as images).

#include <cstdint>
#include <string>
#include <vector>

#include "plot/projection.h"

namespace flypath::plot {

struct SheetTile {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  // 8-bit sRGB, width * height * 3, rows from the top
  std::string label;              // under the tile: "frame 36   1.50 s"
};

struct ContactSheet {
  std::string title;             // the first line above the tiles
  std::string subtitle;          // the second, smaller
  std::vector<SheetTile> tiles;  // all of one size
  int columns = 0;               // 0: about as wide as 16:9
};

struct ContactSheetLayout {
  int columns = 0;
  int rows = 0;
  int width = 0;  // the whole sheet
  int height = 0;
  std::vector<PixelRect> tiles;  // tile k's image, row by row from the top left
};

inline constexpr int kSheetMargin = 12;
inline constexpr int kSheetGap = 8;
inline constexpr int kSheetTitleHeight = 44;
inline constexpr int kSheetLabelHeight = 18;

// The grid for `count` tiles of tileWidth x tileHeight: `columns` of them (0 picks the count
// that makes the sheet closest to 16:9), kSheetGap apart with a kSheetLabelHeight label under
// each, inside a kSheetMargin margin under a kSheetTitleHeight title. Tile pixels land on
// whole pixels. The sheet is at least `minWidth` wide (for its title); the tiles stay at the
// left.
ContactSheetLayout contactSheetLayout(int count, int tileWidth, int tileHeight, int columns = 0,
                                      int minWidth = 0);

// Draws the sheet and writes it to `file` (.png, .svg, .pdf by extension) whole or not at
// all; the sheet is widened to its title, and a label wider than its tile is set smaller or
// shortened with "...". Throws Error located at `file` for an unknown extension, and IoError for an
// unwritable folder or a full disk.
void writeContactSheet(const std::string& file, const ContactSheet& sheet);

}  // namespace flypath::plot
