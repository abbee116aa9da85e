if(FLYPATH_BUILD_TESTS)
  # End-to-end tests of the real program: they run the flypath binary built here. Two
  # executables, because every test is a process of its own (ctest) and a process that links
  # OpenImageIO pays ~0.3 s of CPU loading it before main(): app_test's tests never link it
  # (the flypath they run loads it only to read or write an image, image/oiio_module.h), while
  # app_image_test's read the frames back through OpenImageIO themselves
  # (PkgConfig::OpenImageIO, from src/image), independently of flypath.
  set(flypath_app_test_libs nlohmann_json::nlohmann_json flypath_app flypath_geometry
    flypath_plot flypath_glm)
  flypath_add_test(app_test
    SOURCES flypath_cli_test.cpp tessellate_command_test.cpp
      plot_command_test.cpp output_folder_test.cpp plot_view_test.cpp authored_path_command_test.cpp
      render_faults_test.cpp quick_start_test.cpp render_budget_test.cpp
      export_command_test.cpp render_video_test.cpp
      oiio_loading_test.cpp render_threads_test.cpp
    LIBS ${flypath_app_test_libs})
  flypath_add_test(app_image_test
    SOURCES render_command_test.cpp plot_view_browser_test.cpp gltf_render_test.cpp
      spot_texture_test.cpp auto_exposure_test.cpp export_blender_test.cpp render_lens_test.cpp
      asset_commands_test.cpp render_exr_frames_test.cpp
    LIBS ${flypath_app_test_libs} PkgConfig::OpenImageIO)
  # asset_commands_test.cpp and auto_exposure_test.cpp share file-local names (Picture,
  # readPicture): a unity build of the others, asset_commands_test.cpp on its own.
  flypath_unity_groups(app_image_test
    GROUP render_command_test.cpp plot_view_browser_test.cpp gltf_render_test.cpp
      spot_texture_test.cpp auto_exposure_test.cpp export_blender_test.cpp render_lens_test.cpp
      render_exr_frames_test.cpp)
  foreach(test app_test app_image_test)
    target_compile_definitions(${test} PRIVATE FLYPATH_BINARY="$<TARGET_FILE:flypath>")
    add_dependencies(${test} flypath)
  endforeach()
  # OiioLoading's modules of another flypath (tests/image/other_abi_module.cpp).
  target_compile_definitions(app_test PRIVATE
    FLYPATH_NEWER_OIIO_MODULE="$<TARGET_FILE:oiio_test_module_newer>"
    FLYPATH_UNVERSIONED_OIIO_MODULE="$<TARGET_FILE:oiio_test_module_unversioned>")
  add_dependencies(app_test oiio_test_module_newer oiio_test_module_unversioned)
endif()
