#include "plot/contact_sheet.h"

#include <algorithm>
#include <cmath>

#include <cairo.h>

#include "core/error.h"
#include "plot/canvas.h"

namespace flypath::plot {

ContactSheetLayout contactSheetLayout(int count, int tileWidth, int tileHeight, int columns,
                                      int minWidth) {
  ContactSheetLayout layout;
  count = std::max(count, 1);
  const int cellW = tileWidth + kSheetGap;
  const int cellH = tileHeight + kSheetLabelHeight + kSheetGap;
  if (columns <= 0) {
    double best = 1e300;
    for (int c = 1; c <= count; ++c) {
      const int r = (count + c - 1) / c;
      // The whole sheet's aspect, margins and title included.
      const double aspect = static_cast<double>(2 * kSheetMargin + c * cellW - kSheetGap) /
                            (2 * kSheetMargin + kSheetTitleHeight + r * cellH - kSheetGap);
      const double misfit = std::abs(std::log(aspect / (16.0 / 9.0)));
      if (misfit < best - 1e-12) best = misfit, columns = c;
    }
  }
  layout.columns = std::min(columns, count);
  layout.rows = (count + layout.columns - 1) / layout.columns;
  layout.width = std::max(2 * kSheetMargin + layout.columns * cellW - kSheetGap, minWidth);
  layout.height = 2 * kSheetMargin + kSheetTitleHeight + layout.rows * cellH - kSheetGap;
  for (int k = 0; k < count; ++k) {
    const int col = k % layout.columns;
    const int row = k / layout.columns;
    layout.tiles.push_back({static_cast<double>(kSheetMargin + col * cellW),
                            static_cast<double>(kSheetMargin + kSheetTitleHeight + row * cellH),
                            static_cast<double>(tileWidth), static_cast<double>(tileHeight)});
  }
  return layout;
}

namespace {

// The tile as a Cairo image (native-endian 0xffRRGGBB words).
cairo_surface_t* tileSurface(const SheetTile& tile) {
  cairo_surface_t* surface =
      cairo_image_surface_create(CAIRO_FORMAT_RGB24, tile.width, tile.height);
  cairo_surface_flush(surface);
  unsigned char* data = cairo_image_surface_get_data(surface);
  const int stride = cairo_image_surface_get_stride(surface);
  if (data == nullptr) return surface;  // creation failed; Cairo reports it on use
  for (int y = 0; y < tile.height; ++y) {
    auto* row = reinterpret_cast<std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
    const std::uint8_t* src = tile.rgb.data() + static_cast<size_t>(y) * tile.width * 3;
    for (int x = 0; x < tile.width; ++x, src += 3)
      row[x] = 0xff000000u | (std::uint32_t(src[0]) << 16) | (std::uint32_t(src[1]) << 8) | src[2];
  }
  cairo_surface_mark_dirty(surface);
  return surface;
}

// The widest of the title lines, measured on a scratch surface before the sheet exists.
int titleWidth(const ContactSheet& sheet, const TextStyle& title, const TextStyle& subtitle) {
  cairo_surface_t* scratch = cairo_image_surface_create(CAIRO_FORMAT_A8, 1, 1);
  cairo_t* cr = cairo_create(scratch);
  const double width =
      std::max(textWidth(cr, sheet.title, title), textWidth(cr, sheet.subtitle, subtitle));
  cairo_destroy(cr);
  cairo_surface_destroy(scratch);
  return static_cast<int>(std::ceil(width)) + 2 * kSheetMargin;
}

// `text` in `style`, at most `width` wide: smaller down to 8 points, then cut with "...".
std::pair<std::string, TextStyle> fitLabel(cairo_t* cr, std::string text, TextStyle style,
                                           double width) {
  while (style.size > 8.0 && textWidth(cr, text, style) > width) style.size -= 0.5;
  if (textWidth(cr, text, style) <= width) return {text, style};
  while (!text.empty() && textWidth(cr, text + "...", style) > width) text.pop_back();
  return {text + "...", style};
}

}  // namespace

void writeContactSheet(const std::string& file, const ContactSheet& sheet) {
  const PlotFormat format = plotFormatFromPath(file);
  if (sheet.tiles.empty())
    throw Error(SourceLoc{file, 0, 0}, "a contact sheet needs at least one frame");
  const int tileW = sheet.tiles.front().width;
  const int tileH = sheet.tiles.front().height;
  const TextStyle titleStyle{16.0, true, glm::dvec3(0.12)};
  const TextStyle subtitleStyle{11.0, false, glm::dvec3(0.4)};
  const ContactSheetLayout layout =
      contactSheetLayout(static_cast<int>(sheet.tiles.size()), tileW, tileH, sheet.columns,
                         titleWidth(sheet, titleStyle, subtitleStyle));
  Canvas canvas(format, layout.width, layout.height, sheet.title);
  cairo_t* cr = canvas.context();
  const glm::dvec3 ink(0.12);
  drawText(cr, sheet.title, {double(kSheetMargin), double(kSheetMargin)}, titleStyle, HAlign::Left,
           VAlign::Top);
  drawText(cr, sheet.subtitle, {double(kSheetMargin), kSheetMargin + 22.0}, subtitleStyle,
           HAlign::Left, VAlign::Top);
  for (size_t k = 0; k < sheet.tiles.size(); ++k) {
    const SheetTile& tile = sheet.tiles[k];
    if (tile.width != tileW || tile.height != tileH ||
        tile.rgb.size() != static_cast<size_t>(tileW) * tileH * 3)
      throw Error(SourceLoc{file, 0, 0}, "contact sheet tiles differ in size");
    const PixelRect& r = layout.tiles[k];
    cairo_surface_t* image = tileSurface(tile);
    cairo_set_source_surface(cr, image, r.x, r.y);
    // Whole-pixel placement and no filtering: the PNG holds the frames' own pixels.
    cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_NEAREST);
    cairo_rectangle(cr, r.x, r.y, r.width, r.height);
    cairo_fill(cr);
    cairo_surface_destroy(image);
    const auto [label, style] = fitLabel(cr, tile.label, TextStyle{11.0, false, ink}, r.width);
    drawText(cr, label, {r.x + 1.0, r.bottom() + 3.0}, style, HAlign::Left, VAlign::Top);
  }
  writeFileWhole(file, canvas.finish());
}

}  // namespace flypath::plot
