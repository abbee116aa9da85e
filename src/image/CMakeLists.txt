# Frames to files: formats, tone mapping, atomic and background writing. The only module that
# knows OpenImageIO; it stays out of the public headers (linked PRIVATE).
#
# OpenImageIO through pkg-config rather than find_package(OpenImageIO): Debian 12's CMake
# package (libopenimageio-dev 2.4.7) declares its command-line tools as imported targets and
# fails the configuration unless the separate openimageio-tools package is installed too.
# GLOBAL, so tests/image links the same target to read files back.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OpenImageIO REQUIRED IMPORTED_TARGET GLOBAL OpenImageIO>=2.4 Imath)
find_package(Threads REQUIRED)
add_library(flypath_image
  async_image_writer.cpp
  exposure_meter.cpp
  procedural_images.cpp
  half_pixels.cpp
  image_format.cpp
  image_reader.cpp
  radiance_image.cpp
  texture_cache.cpp
  image_writer.cpp
  tone_map.cpp
  video_writer.cpp)
target_include_directories(flypath_image PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(flypath_image
  PUBLIC flypath_core flypath_glm Threads::Threads
  PRIVATE PkgConfig::OpenImageIO fmt::fmt flypath_warnings)
