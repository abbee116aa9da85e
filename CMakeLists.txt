cmake_minimum_required(VERSION 3.25)
project(flypath VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FLYPATH_BUILD_TESTS "Build the GoogleTest suite" ON)
option(FLYPATH_BUILD_BENCHMARKS "Build the Google Benchmark executables" ON)
option(FLYPATH_NATIVE "Tune for the build machine (-march=native)" OFF)
option(FLYPATH_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FLYPATH_FUZZ "Build the libFuzzer targets under tests/fuzz (needs clang)" OFF)

# Every dependency comes from Debian's packages (see README.md, "Dependencies").
find_package(glm REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# Warnings are on for flypath's own targets only.
add_library(flypath_warnings INTERFACE)
target_compile_options(flypath_warnings INTERFACE -Wall -Wextra -Wpedantic)
# GCC 12 false positives: -Wrestrict on "literal" + std::string (GCC bug 105329) and
# -Wmaybe-uninitialized on std::optional members (GCC bug 80635). -Wuninitialized stays on.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(flypath_warnings INTERFACE -Wno-restrict -Wno-maybe-uninitialized)
endif()
# Explicit GLM constructors: a dvec3 is never silently cut to a dvec2.
add_library(flypath_glm INTERFACE)
target_link_libraries(flypath_glm INTERFACE glm::glm)
target_compile_definitions(flypath_glm INTERFACE GLM_FORCE_EXPLICIT_CTOR GLM_FORCE_XYZW_ONLY)
if(FLYPATH_NATIVE)
  target_compile_options(flypath_warnings INTERFACE -march=native)
endif()

# tools/test.sh --sanitize: ASan + UBSan over every target, in its own build folder
# (tools/sanitize/configure.sh: clang, OSS-Fuzz's -O1 -gline-tables-only). Every undefined
# behaviour is an error (no recovery), so a test that triggers one fails; the canaries of
# tests/sanitize prove that the sanitizers are on.
if(FLYPATH_SANITIZE OR FLYPATH_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
# tools/fuzz.sh: every library instrumented for libFuzzer's coverage feedback
# (-fsanitize=fuzzer-no-link, in src/CMakeLists.txt: the libraries, not the tests, whose code
# runs faster without the coverage hooks).
if(FLYPATH_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "FLYPATH_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
endif()

# Build time (CI builds cold, without a compiler cache, on 2 cores; README "Tests and
# benchmarks"). Where no ccache is used, every target is a unity build: its sources are
# compiled FLYPATH_UNITY_BATCH at a time as one translation unit, so the headers they share
# (the standard library, GLM, nlohmann/json, fmt, CLI11, yaml-cpp) and the inline code they
# instantiate are parsed and optimized once per batch instead of once per file. The flags are
# the build type's (-O3 in Release): the same code, compiled in fewer pieces. A worktree built
# through ccache compiles file by file by default (a change recompiles one file, not its
# batch); -DFLYPATH_UNITY=ON there checks that a change keeps the unity build working.
set(flypath_cold_build_default ON)
if(CMAKE_CXX_COMPILER_LAUNCHER MATCHES "ccache")
  set(flypath_cold_build_default OFF)
endif()
option(FLYPATH_UNITY "Unity builds: each target's sources in batches" ${flypath_cold_build_default})
set(FLYPATH_UNITY_BATCH 8 CACHE STRING "Sources per translation unit of a unity build")
if(FLYPATH_UNITY)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE ${FLYPATH_UNITY_BATCH})
endif()

add_subdirectory(src)

# Tests and benchmarks live side by side under tests/, mirroring src/. Benchmarks are
# separate executables (never part of ctest): they print figures, they do not judge them.
if(FLYPATH_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
endif()
if(FLYPATH_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
if(FLYPATH_BUILD_TESTS OR FLYPATH_BUILD_BENCHMARKS)
  add_subdirectory(tests)
endif()
if(FLYPATH_FUZZ OR FLYPATH_BUILD_TESTS)
  add_subdirectory(tests/fuzz)
endif()
