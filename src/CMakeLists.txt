# One library per module; dependencies point one way:
# core <- spline (GLM only) <- path <- parse (YAML) <- app.
add_subdirectory(core)
add_subdirectory(spline)
add_subdirectory(path)
add_subdirectory(parse)
add_subdirectory(app)
