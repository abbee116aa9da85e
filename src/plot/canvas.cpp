#include "plot/canvas.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>

#include "core/atomic_file.h"
#include "core/error.h"

namespace flypath::plot {

namespace {

cairo_status_t appendToString(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

void check(cairo_status_t status, const char* what) {
  if (status != CAIRO_STATUS_SUCCESS)
    throw IoError(SourceLoc{"cairo", 0, 0},
                  std::string(what) + " failed: " + cairo_status_to_string(status));
}

}  // namespace

PlotFormat plotFormatFromPath(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".png") return PlotFormat::Png;
  if (ext == ".svg") return PlotFormat::Svg;
  if (ext == ".pdf") return PlotFormat::Pdf;
  throw Error(SourceLoc{path, 0, 0}, (ext.empty() ? std::string("the file name has no extension")
                                                  : "unknown extension '" + ext + "'") +
                                         "; a plot is written as .png, .svg or .pdf");
}

Canvas::Canvas(PlotFormat format, int width, int height, const std::string& title)
    : format_(format) {
  switch (format) {
    case PlotFormat::Png:
      surface_ = cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height);
      break;
    case PlotFormat::Svg:
      surface_ = cairo_svg_surface_create_for_stream(appendToString, &bytes_, width, height);
      cairo_svg_surface_set_document_unit(surface_, CAIRO_SVG_UNIT_PX);
      break;
    case PlotFormat::Pdf:
      surface_ = cairo_pdf_surface_create_for_stream(appendToString, &bytes_, width, height);
      cairo_pdf_surface_set_metadata(surface_, CAIRO_PDF_METADATA_TITLE, title.c_str());
      cairo_pdf_surface_set_metadata(surface_, CAIRO_PDF_METADATA_CREATOR, "flypath");
      // Cairo would write the current time: fixed dates make the same plot the same file
      // (EXR frames carry a fixed capture date for the same reason).
      cairo_pdf_surface_set_metadata(surface_, CAIRO_PDF_METADATA_CREATE_DATE,
                                     "1970-01-01T00:00:00Z");
      cairo_pdf_surface_set_metadata(surface_, CAIRO_PDF_METADATA_MOD_DATE, "1970-01-01T00:00:00Z");
      break;
  }
  check(cairo_surface_status(surface_), "creating the drawing surface");
  cr_ = cairo_create(surface_);
  check(cairo_status(cr_), "creating the drawing context");
  cairo_set_source_rgb(cr_, 1.0, 1.0, 1.0);
  cairo_paint(cr_);
}

Canvas::~Canvas() {
  if (cr_) cairo_destroy(cr_);
  if (surface_) cairo_surface_destroy(surface_);
}

std::string Canvas::finish() {
  check(cairo_status(cr_), "drawing");
  cairo_surface_flush(surface_);
  if (format_ == PlotFormat::Png) {
    check(cairo_surface_write_to_png_stream(surface_, appendToString, &bytes_), "encoding PNG");
  } else {
    cairo_show_page(cr_);
    cairo_surface_finish(surface_);  // writes the rest of the SVG or PDF document
  }
  check(cairo_surface_status(surface_), "writing the picture");
  return std::move(bytes_);
}

void writeFileWhole(const std::string& path, const std::string& bytes) {
  AtomicFile file(path, /*binary=*/true);
  file.stream().write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  file.commit();
}

namespace {

void selectFont(cairo_t* cr, const TextStyle& style) {
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL,
                         style.bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, style.size);
}

}  // namespace

double textWidth(cairo_t* cr, const std::string& text, const TextStyle& style) {
  selectFont(cr, style);
  cairo_text_extents_t extents;
  cairo_text_extents(cr, text.c_str(), &extents);
  return extents.x_advance;
}

void drawText(cairo_t* cr, const std::string& text, glm::dvec2 at, const TextStyle& style, HAlign h,
              VAlign v) {
  selectFont(cr, style);
  cairo_text_extents_t extents;
  cairo_text_extents(cr, text.c_str(), &extents);
  cairo_font_extents_t font;
  cairo_font_extents(cr, &font);
  double x = at.x;
  if (h == HAlign::Centre) x -= 0.5 * extents.x_advance;
  if (h == HAlign::Right) x -= extents.x_advance;
  double y = at.y;  // the baseline
  // Aligned by the font's ascent and descent, not the string's ink, so labels of one row
  // share a baseline whatever their letters.
  if (v == VAlign::Top) y += font.ascent;
  if (v == VAlign::Middle) y += 0.5 * (font.ascent - font.descent);
  setColor(cr, style.color);
  cairo_move_to(cr, x, y);
  cairo_show_text(cr, text.c_str());
  cairo_new_path(cr);
}

void setColor(cairo_t* cr, const glm::dvec3& rgb, double alpha) {
  cairo_set_source_rgba(cr, rgb.x, rgb.y, rgb.z, alpha);
}

}  // namespace flypath::plot
