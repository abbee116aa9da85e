# Which frames a render writes and under which names: --frames lists, --shard K/N and output
# file patterns, and the folder's manifest of settings (JSON). No OpenImageIO, no Embree.
add_library(flypath_sequence
  frame_list.cpp
  frame_pattern.cpp
  render_manifest.cpp
  shard.cpp
  shard_environment.cpp)
target_include_directories(flypath_sequence PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(flypath_sequence PUBLIC flypath_core PRIVATE nlohmann_json::nlohmann_json flypath_warnings)
