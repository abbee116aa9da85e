if(FLYPATH_BUILD_TESTS)
  flypath_add_test(core_test
    SOURCES output_folder_test.cpp
    LIBS flypath_core)
endif()
