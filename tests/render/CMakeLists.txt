if(FLYPATH_BUILD_TESTS)
  flypath_add_test(render_test
    SOURCES
      aov_test.cpp
      environment_light_test.cpp
      guided_cdf_test.cpp
      lens_camera_test.cpp
      material_bsdf_test.cpp
      pinhole_camera_test.cpp
      render_analytic_test.cpp
      render_determinism_test.cpp
      render_lighting_test.cpp
      render_scene_test.cpp
      sampler_test.cpp
      sampling_warps_test.cpp
      specular_albedo_test.cpp
      surface_textures_test.cpp
      triangle_hit_test.cpp
    LIBS flypath_render flypath_image)
  # Its files share file-local names (kPi, kWidth, kCamera, ...): a unity build in groups
  # that share none.
  flypath_unity_groups(render_test
    GROUP aov_test.cpp environment_light_test.cpp guided_cdf_test.cpp lens_camera_test.cpp
      pinhole_camera_test.cpp render_determinism_test.cpp sampler_test.cpp
      sampling_warps_test.cpp surface_textures_test.cpp triangle_hit_test.cpp
    GROUP material_bsdf_test.cpp render_analytic_test.cpp render_scene_test.cpp)
endif()
if(FLYPATH_BUILD_BENCHMARKS)
  # Embree and TBB directly too: the benchmark times the probe's raw frame kernel beside the
  # renderer.
  find_package(embree 3 REQUIRED)
  find_package(TBB REQUIRED)
  flypath_add_benchmark(render_benchmark
    SOURCES render_benchmark.cpp
    LIBS flypath_render embree TBB::tbb)
endif()
