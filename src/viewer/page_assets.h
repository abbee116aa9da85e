#pragma once

// The files of the path view's page, embedded when flypath is built (embed_page.cmake): the
// page's template, style and script (src/viewer/page/), and three.js r111 with its orbit
// controls from Debian's libjs-three.

#include <string_view>

namespace flypath::viewer {

extern const std::string_view kViewHtml;         // page/view.html, with @NAME@ slots
extern const std::string_view kViewCss;          // page/view.css
extern const std::string_view kViewJs;           // page/view.js
extern const std::string_view kThreeJs;          // three.min.js
extern const std::string_view kOrbitControlsJs;  // examples/js/controls/OrbitControls.js

}  // namespace flypath::viewer
