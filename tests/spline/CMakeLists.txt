if(FLYPATH_BUILD_TESTS)
  flypath_add_test(spline_test
    SOURCES
      arc_length_test.cpp
      basis_test.cpp
      bezier_test.cpp
      bspline_curve_test.cpp
      circular_arc_test.cpp
      interpolation_test.cpp
      knots_test.cpp
      monotone_cubic_test.cpp
      numeric_range_test.cpp
      nurbs_curve_test.cpp
      nurbs_surface_test.cpp
      reference_test.cpp
    LIBS flypath_spline)
endif()
if(FLYPATH_BUILD_BENCHMARKS)
  flypath_add_benchmark(spline_benchmark
    SOURCES spline_benchmark.cpp
    LIBS flypath_spline)
endif()
