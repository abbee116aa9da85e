# Camera paths: the curve, its timing, and the per-frame camera. No YAML, no rendering.
add_library(flypath_path
  camera_frame.cpp
  camera_path.cpp
  track.cpp
  frame_sampler.cpp
  path_cameras.cpp
  path_curve.cpp
  up_vector.cpp)
target_include_directories(flypath_path PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(flypath_path PUBLIC flypath_spline flypath_core PRIVATE flypath_warnings)
