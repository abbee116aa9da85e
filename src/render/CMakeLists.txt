# The renderer: Embree 3 path tracing over TBB. No YAML, no OpenImageIO; the only module that
# knows Embree and TBB (both stay private: callers see render/renderer.h alone).
find_package(embree 3 REQUIRED)
find_package(TBB REQUIRED)

add_library(flypath_render
  embree_device.cpp
  embree_scene.cpp
  environment_light.cpp
  frame_renderer.cpp
  guided_cdf.cpp
  lens_camera.cpp
  light_sampling.cpp
  material_bsdf.cpp
  path_tracer.cpp
  pinhole_camera.cpp
  render_options.cpp
  renderer.cpp
  specular_albedo.cpp
  surface_textures.cpp
  tangent_frames.cpp)
target_include_directories(flypath_render PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(flypath_render
  PUBLIC flypath_scene flypath_geometry flypath_path flypath_core flypath_glm
  PRIVATE flypath_image embree TBB::tbb flypath_warnings)
# Unity builds (top-level CMakeLists.txt): these two each define the file-local kPi that
# environment_light.cpp defines, so they are compiled on their own.
set_source_files_properties(light_sampling.cpp material_bsdf.cpp
  PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
