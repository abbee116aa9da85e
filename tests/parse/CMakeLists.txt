if(FLYPATH_BUILD_TESTS)
  flypath_add_test(parse_test
    SOURCES authored_path_test.cpp lens_keys_test.cpp numeric_limits_test.cpp path_loader_test.cpp
      scene_loader_test.cpp
    LIBS flypath_parse flypath_image)
endif()
