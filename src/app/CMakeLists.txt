# The command-line program. Commands are a library so tests can drive them in-process.
add_library(flypath_app
  asset_commands.cpp
  auto_exposure.cpp
  command_support.cpp
  diagnostics_output.cpp
  explicit_path.cpp
  export_command.cpp
  path_commands.cpp
  plot_command.cpp
  preview_command.cpp
  render_command.cpp
  render_manifest_check.cpp
  frame_progress.cpp
  render_budget.cpp
  render_plan.cpp
  render_video.cpp
  scene_commands.cpp
  sample_table.cpp
  signals.cpp)
target_include_directories(flypath_app PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(flypath_app
  PUBLIC flypath_parse flypath_export flypath_path flypath_render flypath_image flypath_plot flypath_viewer flypath_sequence
    flypath_core
    CLI11::CLI11
  PRIVATE fmt::fmt nlohmann_json::nlohmann_json flypath_warnings)

add_executable(flypath main.cpp)
target_compile_definitions(flypath PRIVATE FLYPATH_VERSION="${PROJECT_VERSION}")
target_compile_definitions(flypath_app PRIVATE FLYPATH_VERSION="${PROJECT_VERSION}")
target_link_libraries(flypath PRIVATE flypath_app flypath_warnings)
