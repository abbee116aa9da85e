if(FLYPATH_BUILD_TESTS)
  flypath_add_test(export_test
    SOURCES camera_conventions_test.cpp format_writers_test.cpp
    LIBS flypath_export nlohmann_json::nlohmann_json)
endif()
