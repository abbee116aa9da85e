# Pictures of paths: the path plot (projections, perspective, strip charts) and the preview
# contact sheet, drawn with Cairo and written as PNG, SVG or PDF. The only module that knows
# Cairo; it stays out of the public headers (linked PRIVATE). No YAML, no Embree.
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
pkg_check_modules(Cairo REQUIRED IMPORTED_TARGET cairo>=1.16 cairo-png cairo-svg cairo-pdf)

add_library(flypath_plot
  canvas.cpp
  colormap.cpp
  contact_sheet.cpp
  nice_ticks.cpp
  draw_primitives.cpp
  path_layers.cpp
  path_plot.cpp
  plot_data.cpp
  plot_layout.cpp
  plot_legend.cpp
  plot_panels.cpp
  plot_samples.cpp
  projection.cpp
  scene_layer.cpp
  scene_raster.cpp
  strip_chart.cpp)
target_include_directories(flypath_plot PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(flypath_plot
  PUBLIC flypath_path flypath_geometry flypath_core flypath_glm
  PRIVATE PkgConfig::Cairo fmt::fmt Threads::Threads flypath_warnings)
