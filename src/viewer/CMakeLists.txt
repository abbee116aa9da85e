# The browser view of a path: one self-contained HTML file with three.js, the sampled
# cameras and the (decimated) scene inside. The only module that knows three.js and the page.
#
# The page's own files (page/view.html, view.css, view.js) and three.js r111 from Debian's
# libjs-three (three.min.js, examples/js/controls/OrbitControls.js) are embedded into the
# program when it is built (embed_page.cmake), so `flypath` writes a view with nothing
# installed beside it and every view a build writes carries the same scripts.
set(FLYPATH_THREE_JS_DIR "/usr/share/javascript/three" CACHE PATH
    "three.js r111 as Debian's libjs-three installs it")
set(three_js "${FLYPATH_THREE_JS_DIR}/three.min.js")
set(orbit_controls "${FLYPATH_THREE_JS_DIR}/examples/js/controls/OrbitControls.js")
foreach(file IN ITEMS "${three_js}" "${orbit_controls}")
  if(NOT EXISTS "${file}")
    message(FATAL_ERROR "${file} not found: install Debian's libjs-three (tools/setup.sh does)")
  endif()
endforeach()

set(page_files
  "${CMAKE_CURRENT_SOURCE_DIR}/page/view.html"
  "${CMAKE_CURRENT_SOURCE_DIR}/page/view.css"
  "${CMAKE_CURRENT_SOURCE_DIR}/page/view.js")
set(page_assets "${CMAKE_CURRENT_BINARY_DIR}/page_assets.cpp")
add_custom_command(
  OUTPUT "${page_assets}"
  COMMAND ${CMAKE_COMMAND}
    "-DOUTPUT=${page_assets}"
    "-DNAMES=kViewHtml;kViewCss;kViewJs;kThreeJs;kOrbitControlsJs"
    "-DFILES=${page_files};${three_js};${orbit_controls}"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/embed_page.cmake"
  DEPENDS ${page_files} "${three_js}" "${orbit_controls}"
    "${CMAKE_CURRENT_SOURCE_DIR}/embed_page.cmake"
  COMMENT "Embedding the path view's page and three.js"
  VERBATIM)

add_library(flypath_viewer
  base64.cpp
  html_view.cpp
  view_data.cpp
  "${page_assets}")
target_include_directories(flypath_viewer PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(flypath_viewer
  PUBLIC flypath_path flypath_geometry flypath_core flypath_glm
  PRIVATE flypath_plot nlohmann_json::nlohmann_json fmt::fmt flypath_warnings)
target_compile_definitions(flypath_viewer PRIVATE FLYPATH_VERSION="${PROJECT_VERSION}")
