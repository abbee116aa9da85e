# The spline mathematics: depends on GLM alone.
add_library(flypath_spline
  arc_length.cpp
  banded_system.cpp
  basis.cpp
  bezier.cpp
  bspline_curve.cpp
  circular_arc.cpp
  gauss_legendre.cpp
  interpolation.cpp
  knot_insertion.cpp
  knots.cpp
  monotone_cubic.cpp
  numeric_range.cpp
  nurbs_surface.cpp)
target_include_directories(flypath_spline PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(flypath_spline PUBLIC flypath_glm PRIVATE flypath_warnings)
