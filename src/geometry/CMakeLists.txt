# Triangles: tessellation of NURBS surfaces, primitive shapes, mesh files in and out. No YAML,
# no Embree. The only module that knows Assimp and meshoptimizer (decimation for previews).
# TBB (private, as in render/) runs the patches of a tessellation, the mesh readers' chunks and
# the mesh checks in parallel (geometry/worker_threads.h).
find_package(assimp REQUIRED)
find_package(meshoptimizer REQUIRED)
find_package(TBB REQUIRED)

add_library(flypath_geometry
  gltf_facts.cpp
  mesh_distance.cpp
  mesh_file_text.cpp
  mesh_import.cpp
  mesh_simplify.cpp
  mesh_welding.cpp
  mesh_writer.cpp
  nurbs_shapes.cpp
  obj_reader.cpp
  ply_header.cpp
  ply_reader.cpp
  primitives.cpp
  surface_tessellator.cpp
  triangle_mesh.cpp
  worker_threads.cpp
  gltf_json_path.cpp
  gltf_structure.cpp)
# Compiled on their own in unity builds (FLYPATH_UNITY): the batches of the files above stay
# as they were (their file-local helpers share names).
set_source_files_properties(gltf_json_path.cpp gltf_structure.cpp
  PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
target_include_directories(flypath_geometry PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(flypath_geometry
  PUBLIC flypath_spline flypath_core flypath_glm
  PRIVATE assimp::assimp meshoptimizer::meshoptimizer nlohmann_json::nlohmann_json TBB::tbb
    flypath_warnings)
