#pragma once

// A Cairo drawing that becomes a PNG, SVG or PDF file. Internal to the plot module: the
// Cairo context is declared, not included, so the module's public headers stay free of it.

#include <string>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "plot/plot_format.h"

typedef struct _cairo cairo_t;
typedef struct _cairo_surface cairo_surface_t;

namespace flypath::plot {

class Canvas {
 public:
  // A white canvas of width x height pixels (PNG), or of that many px (SVG) or pt (PDF).
  Canvas(PlotFormat format, int width, int height, const std::string& title);
  ~Canvas();
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  cairo_t* context() const { return cr_; }

  // Ends the drawing and returns the encoded file. Throws IoError with Cairo's message if
  // drawing or encoding failed (out of memory).
  std::string finish();

 private:
  PlotFormat format_;
  std::string bytes_;
  cairo_surface_t* surface_ = nullptr;
  cairo_t* cr_ = nullptr;
};

// Writes `bytes` to `path` whole or not at all (core/atomic_file.h). Throws IoError located
// at `path` if the folder is missing or unwritable, or the disk is full.
void writeFileWhole(const std::string& path, const std::string& bytes);

enum class HAlign { Left, Centre, Right };
enum class VAlign { Top, Middle, Baseline };

struct TextStyle {
  double size = 11.0;
  bool bold = false;
  glm::dvec3 color{0.0};
};

// Draws one line of text in DejaVu Sans (fontconfig's fallback if absent) anchored at `at`.
void drawText(cairo_t* cr, const std::string& text, glm::dvec2 at, const TextStyle& style,
              HAlign h = HAlign::Left, VAlign v = VAlign::Baseline);
// The advance width of `text` in `style`.
double textWidth(cairo_t* cr, const std::string& text, const TextStyle& style);

void setColor(cairo_t* cr, const glm::dvec3& rgb, double alpha = 1.0);

}  // namespace flypath::plot
