include(GoogleTest)

# flypath_add_test(NAME source... LIBS lib...): one GoogleTest executable, its tests
# registered with ctest one by one as NAME.Suite.Test (so `ctest -R spline_test` selects one
# executable's tests).
function(flypath_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main flypath_warnings)
  # Support shared by every suite: tests/support/.
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    FLYPATH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FLYPATH_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
  gtest_discover_tests(${name} TEST_PREFIX "${name}." DISCOVERY_TIMEOUT 60)
endfunction()

# flypath_add_benchmark(NAME source... LIBS lib...): a Google Benchmark executable, not a test.
function(flypath_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark flypath_warnings)
endfunction()

add_subdirectory(core)
add_subdirectory(spline)
add_subdirectory(geometry)
add_subdirectory(image)
add_subdirectory(sequence)
add_subdirectory(render)
add_subdirectory(plot)
add_subdirectory(viewer)
add_subdirectory(path)
add_subdirectory(export)
add_subdirectory(parse)
add_subdirectory(app)
