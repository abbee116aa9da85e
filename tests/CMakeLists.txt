include(GoogleTest)

# Build time (CI builds cold, on 2 cores; README "Tests and benchmarks"): the test sources are
# compiled at -O1 rather than Release's -O3 and, in a build without ccache (CI's), share one
# precompiled header of GoogleTest, the standard library, nlohmann/json and GLM. The libraries
# and programs they test keep the build type's flags (-O3), so every frame and number the tests
# check is the same; only the tests' own code is optimized less. FLYPATH_TEST_OPTIMIZATION=""
# keeps the build type's level, FLYPATH_TEST_PCH=OFF compiles each test file on its own.
set(FLYPATH_TEST_OPTIMIZATION "-O1" CACHE STRING
    "Optimization of the test sources in optimized builds (the libraries keep the build type's)")
# ccache does not cache sources compiled with a precompiled header (without its pch_defines
# sloppiness), so a build through ccache (the worktrees') compiles them on their own by default.
option(FLYPATH_TEST_PCH "One precompiled header for the test sources" ${flypath_cold_build_default})
set(flypath_test_optimization
    "$<$<CONFIG:Release,RelWithDebInfo,MinSizeRel>:${FLYPATH_TEST_OPTIMIZATION}>")
set(flypath_test_pch_headers
  <gtest/gtest.h> <nlohmann/json.hpp>
  <glm/geometric.hpp> <glm/mat3x3.hpp> <glm/mat4x4.hpp> <glm/vec3.hpp>
  <algorithm> <cmath> <cstdint> <cstdio> <cstring> <filesystem> <fstream> <limits> <map>
  <numbers> <optional> <random> <set> <sstream> <string> <vector>)
# GCC: the header is built once and reused by every test executable (REUSE_FROM), so its
# flags are the tests' own (the same options and interface libraries; GCC accepts the
# definitions that differ, such as FLYPATH_BINARY, since the header never reads them).
# Clang refuses a header built with other definitions: each executable builds its own.
set(flypath_test_pch_shared OFF)
if(FLYPATH_BUILD_TESTS AND FLYPATH_TEST_PCH AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set(flypath_test_pch_shared ON)
  add_library(flypath_test_pch OBJECT support/test_pch.cpp)
  target_link_libraries(flypath_test_pch PRIVATE GTest::gtest nlohmann_json::nlohmann_json
    flypath_glm flypath_warnings)
  target_compile_options(flypath_test_pch PRIVATE ${flypath_test_optimization})
  target_precompile_headers(flypath_test_pch PRIVATE ${flypath_test_pch_headers})
endif()

# flypath_add_test(NAME source... LIBS lib...): one GoogleTest executable, its tests
# registered with ctest one by one as NAME.Suite.Test (so `ctest -R spline_test` selects one
# executable's tests).
function(flypath_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main
    nlohmann_json::nlohmann_json flypath_glm flypath_warnings)
  target_compile_options(${name} PRIVATE ${flypath_test_optimization})
  if(flypath_test_pch_shared)
    target_precompile_headers(${name} REUSE_FROM flypath_test_pch)
  elseif(FLYPATH_TEST_PCH)
    target_precompile_headers(${name} PRIVATE ${flypath_test_pch_headers})
  endif()
  # Support shared by every suite: tests/support/.
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    FLYPATH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FLYPATH_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
  gtest_discover_tests(${name} TEST_PREFIX "${name}." DISCOVERY_TIMEOUT 60)
  # Sanitizer builds: also the whole executable as one test, NAME.whole, for the slice CI runs
  # (tools/test.sh --sanitize=quick): one process instead of one per test, since each process
  # pays the sanitizers' start-up (and image tests OpenImageIO's ~260 libraries under ASan);
  # $GTEST_FILTER leaves tests out. The full run (--sanitize) runs the tests one by one.
  if(FLYPATH_SANITIZE OR FLYPATH_FUZZ)
    add_test(NAME ${name}.whole COMMAND ${name})
  endif()
endfunction()

# flypath_unity_groups(NAME GROUP source... [GROUP source...]...): where a suite's files share
# file-local names (kPi, kWidth, readPicture, ...), its unity build (FLYPATH_UNITY) joins the
# files of each GROUP, which share none, as one translation unit; files in no group are
# compiled on their own. Without FLYPATH_UNITY every file is compiled on its own anyway.
function(flypath_unity_groups name)
  set_target_properties(${name} PROPERTIES UNITY_BUILD_MODE GROUP)
  set(group 0)
  foreach(arg IN LISTS ARGN)
    if(arg STREQUAL "GROUP")
      math(EXPR group "${group} + 1")
    else()
      set_source_files_properties(${arg} PROPERTIES UNITY_GROUP "${name}_${group}")
    endif()
  endforeach()
endfunction()

# flypath_add_benchmark(NAME source... LIBS lib...): a Google Benchmark executable, not a test.
function(flypath_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark flypath_warnings)
endfunction()

# ctest starts the tests in this order where it has no timings of an earlier run (a fresh
# clone, CI): the slowest suites first, so that the last test to finish is a short one and
# `ctest -j` keeps every core busy to the end.
add_subdirectory(app)
add_subdirectory(render)
add_subdirectory(parse)
add_subdirectory(plot)
add_subdirectory(image)
add_subdirectory(geometry)
add_subdirectory(spline)
add_subdirectory(path)
add_subdirectory(sequence)
add_subdirectory(viewer)
add_subdirectory(export)
add_subdirectory(core)
# Sanitizer builds only: the canaries proving the sanitizers are on.
add_subdirectory(sanitize)
