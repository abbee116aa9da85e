# Frames to files: formats, tone mapping, atomic and background writing. The only module that
# knows OpenImageIO, and only through its own OpenImageIO module (flypath_oiio.so, below),
# which flypath_image loads with dlopen when a process first reads or writes an image through
# it (image/oiio_module.h): Debian's libOpenImageIO pulls in ~260 shared libraries, whose
# loading costs every process ~0.3 s of CPU and 130 MB before main(), so flypath_image itself
# does not link it.
#
# OpenImageIO through pkg-config rather than find_package(OpenImageIO): Debian 12's CMake
# package (libopenimageio-dev 2.4.7) declares its command-line tools as imported targets and
# fails the configuration unless the separate openimageio-tools package is installed too.
# GLOBAL, so tests/image links the same target to read files back.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OpenImageIO REQUIRED IMPORTED_TARGET GLOBAL OpenImageIO>=2.4 Imath)
# OpenEXR itself (libopenexr-dev) for EXR frames (exr_encoder.cpp): a dozen small libraries,
# already loaded by OpenImageIO's module, without it.
pkg_check_modules(OpenEXR REQUIRED IMPORTED_TARGET GLOBAL OpenEXR>=3.1)
find_package(Threads REQUIRED)

# The OpenImageIO module: every call into OpenImageIO, behind the C table of
# image/oiio_module_abi.h. A MODULE library (never linked, only dlopen'ed), named
# flypath_oiio.so; installed beside the flypath program, and found in this build folder by the
# programs and tests built here.
add_library(flypath_oiio MODULE
  oiio_plugin.cpp
  oiio_plugin_files.cpp
  oiio_plugin_textures.cpp)
set_target_properties(flypath_oiio PROPERTIES PREFIX "" OUTPUT_NAME flypath_oiio
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(flypath_oiio PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(flypath_oiio PRIVATE PkgConfig::OpenImageIO flypath_warnings)
# Every symbol resolved when the module is built, not when a user's process first loads it
# (not with sanitizers: clang leaves their runtime to the executable).
if(NOT FLYPATH_SANITIZE AND NOT FLYPATH_FUZZ)
  target_link_options(flypath_oiio PRIVATE -Wl,--no-undefined)
endif()

add_library(flypath_image
  async_image_writer.cpp
  exposure_meter.cpp
  exr_encoder.cpp
  procedural_images.cpp
  half_pixels.cpp
  image_format.cpp
  image_reader.cpp
  oiio_module.cpp
  radiance_image.cpp
  texture_cache.cpp
  image_writer.cpp
  tone_map.cpp
  video_writer.cpp)
target_include_directories(flypath_image PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(flypath_image
  PUBLIC flypath_core flypath_glm Threads::Threads ${CMAKE_DL_LIBS}
  PRIVATE fmt::fmt PkgConfig::OpenEXR flypath_warnings)
# Where this build put the module (the last place image/oiio_module.h looks), and the module
# built with whatever links flypath_image.
set_source_files_properties(oiio_module.cpp PROPERTIES
  COMPILE_DEFINITIONS "FLYPATH_OIIO_MODULE_BUILD_PATH=\"$<TARGET_FILE:flypath_oiio>\"")
add_dependencies(flypath_image flypath_oiio)
