# Per-frame cameras written for other programs (Blender, glTF, Nuke, nerfstudio, instant-ngp,
# COLMAP), each in its own axis conventions. No YAML, no rendering: text in memory.
add_library(flypath_export
  blender_writer.cpp
  camera_conventions.cpp
  chan_writer.cpp
  colmap_writer.cpp
  export_format.cpp
  gltf_writer.cpp
  nerfstudio_writer.cpp
  transforms_writer.cpp)
target_include_directories(flypath_export PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(flypath_export
  PUBLIC flypath_path flypath_sequence flypath_core
  PRIVATE fmt::fmt nlohmann_json::nlohmann_json flypath_warnings)
