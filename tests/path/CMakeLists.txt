if(FLYPATH_BUILD_TESTS)
  flypath_add_test(path_test
    SOURCES
      camera_path_test.cpp
      frame_sampler_test.cpp
      path_cameras_test.cpp
      path_curve_test.cpp
      track_test.cpp
      up_vector_test.cpp
      vertical_loop_test.cpp
    LIBS flypath_path)
endif()
