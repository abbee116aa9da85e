if(FLYPATH_BUILD_TESTS)
  flypath_add_test(spline_test
    SOURCES knots_test.cpp
    LIBS flypath_spline)
endif()
