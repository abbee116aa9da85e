if(FLYPATH_BUILD_TESTS)
  flypath_add_test(sequence_test
    SOURCES frame_list_test.cpp frame_pattern_test.cpp render_manifest_test.cpp shard_test.cpp
      shard_environment_test.cpp
    LIBS flypath_sequence)
endif()
