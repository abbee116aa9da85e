# The tests read the files back through OpenImageIO themselves (PkgConfig::OpenImageIO, from
# src/image), independently of the module.
if(FLYPATH_BUILD_TESTS)
  flypath_add_test(image_test
    SOURCES
      async_image_writer_test.cpp
      exposure_meter_test.cpp
      half_pixels_test.cpp
      image_format_test.cpp
      image_reader_test.cpp
      image_writer_test.cpp
      texture_cache_test.cpp
      tone_map_test.cpp
    LIBS flypath_image PkgConfig::OpenImageIO flypath_glm)
endif()
if(FLYPATH_BUILD_BENCHMARKS)
  flypath_add_benchmark(image_benchmark
    SOURCES image_benchmark.cpp
    LIBS flypath_image)
endif()
