#pragma once

// The picture formats of plots and contact sheets.

#include <string>

namespace flypath::plot {

enum class PlotFormat { Png, Svg, Pdf };

// The format of a picture file by its extension, case-insensitive: .png, .svg or .pdf.
// Throws Error located at `path` for anything else.
PlotFormat plotFormatFromPath(const std::string& path);

}  // namespace flypath::plot
