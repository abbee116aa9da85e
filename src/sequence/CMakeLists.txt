# Which frames a render writes and under which names: --frames lists, --shard K/N and output
# file patterns. Plain text and integers: no OpenImageIO, no Embree.
add_library(flypath_sequence
  frame_list.cpp
  frame_pattern.cpp
  shard.cpp)
target_include_directories(flypath_sequence PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(flypath_sequence PUBLIC flypath_core PRIVATE flypath_warnings)
