#pragma once

// `flypath plot PATH [--scene SCENE] -o view.html`: an interactive 3D view of a camera path in
// the browser, in one self-contained HTML file (three.js, the page, the cameras and the scene
// inside; nothing loaded from anywhere, which the page's content security policy enforces).
//
// The page (src/viewer/page/view.js) draws the scene's triangles (decimated to a budget) in
// their materials' colours under a simple sun; the curve coloured by speed (viridis), the
// dashed control polygon and control points, knots, numbered frame ticks, gaze arrows (red),
// up glyphs (blue) and camera frustums every K frames; orbit, pan and zoom; a time slider
// and a play button moving a camera marker along the path; "look through the camera", which
// shows the scene from the path's camera at the slider's frame (its fov, the window's
// aspect); keys: space plays and pauses, the arrows step one frame, C toggles the camera; the
// frame, time, speed and fov of the frame. The URL fragment selects the state: #frame=40,
// #frame=40&view=camera (the window filled by the camera's view, only a frame label).

#include <cstddef>
#include <string>
#include <vector>

#include "viewer/view_data.h"

namespace flypath::viewer {

// True for a file name ending in .html or .htm (case-insensitive): a path view.
bool isHtmlViewPath(const std::string& file);

// The page for `data`, complete: the template with its style, data, three.js and script in
// their slots. `title` is plain text (escaped here).
std::string htmlViewPage(const ViewData& data, const std::string& title);

struct HtmlViewReport {
  std::size_t bytes = 0;  // of the file
  std::size_t inputTriangles = 0;
  std::size_t outputTriangles = 0;
  double errorEstimate = 0.0;
  std::vector<std::string> clusteredObjects;
  int gazeEvery = 1;
  int tickEvery = 1;
};

// Builds the view of `input` and writes it to `file`, whole or not at all (AtomicFile).
// Throws IoError if the folder is missing or unwritable or the disk is full.
HtmlViewReport writeHtmlView(const std::string& file, const ViewInput& input,
                             const ViewOptions& options);

}  // namespace flypath::viewer
