#pragma once

// `flypath plot`: one picture of a camera path to check it before rendering. Three
// orthographic views and a perspective view (plot_layout.h) with
//   - the curve coloured by speed (colormap.h) and a colour bar;
//   - the control polygon, and the control points as circles whose area grows with the
//     weight (NURBS);
//   - knots (where the polynomial pieces join) as small black diamonds, the start and end;
//   - frame ticks with frame numbers every `tickEvery` frames;
//   - gaze arrows (red) and up glyphs (blue) every `gazeEvery` frames in the orthographic
//     views, camera frustums at the same frames in the perspective view;
//   - frames whose gaze is a limit direction (vanishing velocity) ringed in orange, stretches
//     whose up vector was not level (near-vertical gaze) underlaid in pink, and a gaze that
//     jumps more than 45 degrees in one frame marked with a red cross (also in the charts);
//   - the scene's objects, their triangles flat-shaded in greys, outlined by their bounds,
//     and the look-at point;
//   - strip charts of speed and curvature over time;
//   - a title with the path file, the curve, its length, the duration and the frame count.

#include <string>
#include <vector>

#include "geometry/triangle_mesh.h"
#include "path/camera_path.h"
#include "path/frame_sampler.h"
#include "plot/plot_layout.h"

namespace flypath::plot {

struct PlotObject {
  std::string name;
  const geometry::TriangleMesh* mesh = nullptr;  // world space
};

struct PathPlotInput {
  std::string pathFile;  // as the user named it, for the title
  const path::CameraPath* path = nullptr;
  const path::SampledPath* sampled = nullptr;
  std::string sceneFile;              // empty without a scene
  std::vector<PlotObject> objects;    // the scene's, drawn behind the path
  double frustumAspect = 16.0 / 9.0;  // the frame's width / height, for the frustums
};

struct PathPlotOptions {
  int width = 1600;  // pixels (PNG), px (SVG) or pt (PDF)
  int height = 1200;
  int gazeEvery = 0;  // gaze arrows every K frames; 0: about 12 along the path
  int tickEvery = 0;  // numbered frame ticks every K frames; 0: about 16 along the path
};

// The layout the plot of `input` at `options`' size uses (for tests, and for anyone who wants
// to find a world point in the picture).
PathPlotLayout pathPlotLayout(const PathPlotInput& input, const PathPlotOptions& options);

// The frame steps a plot uses: the options' when given, else a nice step (1, 2, 5, 10, ...)
// giving about `target` marks along the path.
int gazeStep(const PathPlotOptions& options, int frameCount);
int tickStep(const PathPlotOptions& options, int frameCount);

// Throws Error located at "--size" if the size is below kMinPlotWidth x kMinPlotHeight or a
// side above kMaxPlotSide, or at
// "--every" / "--ticks" if a step is negative.
void validatePlotOptions(const PathPlotOptions& options);

// Draws the plot and writes it to `file` in the format of its extension (.png, .svg, .pdf),
// whole or not at all. Throws Error located at `file` for an unknown extension, as
// validatePlotOptions for bad options, and IoError for an unwritable folder or a full disk.
void writePathPlot(const std::string& file, const PathPlotInput& input,
                   const PathPlotOptions& options);

}  // namespace flypath::plot
