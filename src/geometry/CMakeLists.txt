# Triangles: tessellation of NURBS surfaces, primitive shapes, mesh files in and out. No YAML,
# no Embree. The only module that knows Assimp.
find_package(assimp REQUIRED)

add_library(flypath_geometry
  mesh_import.cpp
  mesh_welding.cpp
  mesh_writer.cpp
  nurbs_shapes.cpp
  primitives.cpp
  surface_tessellator.cpp
  triangle_mesh.cpp)
target_include_directories(flypath_geometry PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(flypath_geometry
  PUBLIC flypath_spline flypath_core flypath_glm
  PRIVATE assimp::assimp flypath_warnings)
