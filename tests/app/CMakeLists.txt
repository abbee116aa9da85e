if(FLYPATH_BUILD_TESTS)
  # End-to-end tests of the real program: they run the flypath binary built here.
  flypath_add_test(app_test
    SOURCES flypath_cli_test.cpp render_command_test.cpp tessellate_command_test.cpp
      plot_command_test.cpp output_folder_test.cpp plot_view_test.cpp plot_view_browser_test.cpp authored_path_command_test.cpp
      render_faults_test.cpp gltf_render_test.cpp spot_texture_test.cpp
      auto_exposure_test.cpp quick_start_test.cpp render_budget_test.cpp
      export_command_test.cpp export_blender_test.cpp render_video_test.cpp render_lens_test.cpp
      asset_commands_test.cpp
      render_exr_frames_test.cpp
    LIBS nlohmann_json::nlohmann_json PkgConfig::OpenImageIO flypath_app flypath_geometry flypath_plot
      flypath_glm)
  target_compile_definitions(app_test PRIVATE FLYPATH_BINARY="$<TARGET_FILE:flypath>")
  add_dependencies(app_test flypath)
endif()
