# One library per module; dependencies point one way:
# core <- spline (GLM only) <- path, geometry (Assimp) <- scene <- render (Embree, TBB)
#      <- image (OpenImageIO), sequence, plot (Cairo; path, geometry) <- viewer (three.js page)
#      <- parse (YAML) <- app.
# A fuzzing build (FLYPATH_FUZZ, top-level CMakeLists.txt): every library and program here
# instrumented for libFuzzer's coverage feedback.
if(FLYPATH_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
add_subdirectory(core)
add_subdirectory(spline)
add_subdirectory(geometry)
add_subdirectory(path)
add_subdirectory(image)
add_subdirectory(sequence)
add_subdirectory(scene)
add_subdirectory(render)
add_subdirectory(plot)
add_subdirectory(viewer)
add_subdirectory(export)
add_subdirectory(parse)
add_subdirectory(app)
