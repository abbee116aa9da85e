if(FLYPATH_BUILD_TESTS)
  flypath_add_test(parse_test
    SOURCES authored_path_test.cpp lens_keys_test.cpp numeric_limits_test.cpp path_loader_test.cpp
      scene_loader_test.cpp
    LIBS flypath_parse flypath_image)
  # Not a unity build (top-level CMakeLists.txt): its files share file-local names (parse,
  # errorOf, kHead).
  set_target_properties(parse_test PROPERTIES UNITY_BUILD OFF)
endif()
