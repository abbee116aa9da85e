# The tests read the files back through OpenImageIO themselves (PkgConfig::OpenImageIO, from
# src/image), independently of the module.
if(FLYPATH_BUILD_TESTS)
  flypath_add_test(image_test
    SOURCES
      async_image_writer_test.cpp
      exposure_meter_test.cpp
      exr_encoder_test.cpp
      half_pixels_test.cpp
      image_format_test.cpp
      image_reader_test.cpp
      image_writer_test.cpp
      texture_cache_test.cpp
      tone_map_test.cpp
    LIBS flypath_image PkgConfig::OpenImageIO flypath_glm)
  # exr_encoder_test.cpp on its own in unity builds (FLYPATH_UNITY): it came with the
  # file-local names of image_writer_test.cpp (kWidth, kHeight), which broke the cold CI build
  # (c91e212; renamed in 635f13d).
  set_source_files_properties(exr_encoder_test.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
  # Stand-ins for the OpenImageIO module of another flypath (other_abi_module.cpp), which
  # app_test's OiioLoading tests hand to the real binary through $FLYPATH_OIIO_MODULE.
  foreach(kind newer unversioned)
    add_library(oiio_test_module_${kind} MODULE other_abi_module.cpp)
    set_target_properties(oiio_test_module_${kind} PROPERTIES PREFIX ""
      OUTPUT_NAME flypath_oiio_${kind} CXX_VISIBILITY_PRESET hidden)
    target_include_directories(oiio_test_module_${kind} PRIVATE ${PROJECT_SOURCE_DIR}/src)
    target_link_libraries(oiio_test_module_${kind} PRIVATE flypath_warnings)
  endforeach()
  target_compile_definitions(oiio_test_module_newer PRIVATE
    FLYPATH_TEST_MODULE_VERSION=FLYPATH_OIIO_ABI_VERSION+1 FLYPATH_TEST_MODULE_SAYS_VERSION=1)
  target_compile_definitions(oiio_test_module_unversioned PRIVATE
    FLYPATH_TEST_MODULE_VERSION=1 FLYPATH_TEST_MODULE_SAYS_VERSION=0)
endif()
if(FLYPATH_BUILD_BENCHMARKS)
  flypath_add_benchmark(image_benchmark
    SOURCES image_benchmark.cpp
    LIBS flypath_image)
endif()
