# The loaders: YAML files to flypath's types, with located errors. The only module that
# knows yaml-cpp.
add_library(flypath_parse
  path_loader.cpp
  nurbs_keys.cpp
  scene_loader.cpp
  scene_objects.cpp
  scene_values.cpp
  yaml_document.cpp)
target_include_directories(flypath_parse PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(flypath_parse PUBLIC flypath_path flypath_scene flypath_geometry flypath_core yaml-cpp PRIVATE flypath_warnings)
