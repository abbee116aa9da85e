if(FLYPATH_BUILD_TESTS)
  flypath_add_test(viewer_test
    SOURCES base64_test.cpp html_view_test.cpp view_data_test.cpp
    LIBS flypath_viewer nlohmann_json::nlohmann_json flypath_glm)
endif()
