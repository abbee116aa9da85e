# One library per module; dependencies point one way:
# core <- spline (GLM only) <- path, geometry (Assimp) <- scene <- render (Embree, TBB)
#      <- image (OpenImageIO), sequence, plot (Cairo; path, geometry) <- parse (YAML) <- app.
add_subdirectory(core)
add_subdirectory(spline)
add_subdirectory(geometry)
add_subdirectory(path)
add_subdirectory(image)
add_subdirectory(sequence)
add_subdirectory(scene)
add_subdirectory(render)
add_subdirectory(plot)
add_subdirectory(parse)
add_subdirectory(app)
