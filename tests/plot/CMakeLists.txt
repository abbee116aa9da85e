if(FLYPATH_BUILD_TESTS)
  # The tests read pictures back independently of the module: PNG through libpng (not
  # OpenImageIO, whose loading would cost every test process ~0.3 s), SVG through expat
  # (well-formed XML).
  find_package(EXPAT REQUIRED)
  find_package(PNG REQUIRED)
  flypath_add_test(plot_test
    SOURCES
      colormap_test.cpp
      contact_sheet_test.cpp
      nice_ticks_test.cpp
      path_plot_test.cpp
      scene_raster_test.cpp
      plot_layout_test.cpp
      plot_samples_test.cpp
      projection_test.cpp
    LIBS flypath_plot PNG::PNG EXPAT::EXPAT flypath_glm)
endif()
if(FLYPATH_BUILD_BENCHMARKS)
  flypath_add_benchmark(plot_benchmark
    SOURCES plot_benchmark.cpp
    LIBS flypath_plot)
endif()
