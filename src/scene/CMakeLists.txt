# Scenes: what a scene file describes, and the built, world-space scene a renderer reads.
add_library(flypath_scene
  scene_builder.cpp
  scene_description.cpp)
target_include_directories(flypath_scene PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(flypath_scene PUBLIC flypath_geometry flypath_spline flypath_core
  PRIVATE flypath_image flypath_warnings)
