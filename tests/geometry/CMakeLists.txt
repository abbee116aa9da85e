if(FLYPATH_BUILD_TESTS)
  # TBB directly too: the thread tests limit the tessellation's threads (tbb::global_control).
  find_package(TBB REQUIRED)
  flypath_add_test(geometry_test
    SOURCES
      gltf_scene_test.cpp
      mesh_distance_test.cpp
      mesh_import_test.cpp
      obj_reader_test.cpp
      ply_reader_test.cpp
      mesh_simplify_test.cpp
      ply_header_test.cpp
      mesh_welding_test.cpp
      mesh_writer_test.cpp
      nurbs_shapes_test.cpp
      primitives_test.cpp
      surface_tessellator_test.cpp
      surface_tessellator_threads_test.cpp
      triangle_mesh_test.cpp
      worker_threads_test.cpp
      gltf_structure_test.cpp
    LIBS flypath_geometry TBB::tbb)
  # On its own in unity builds (FLYPATH_UNITY): the other files keep their batches.
  set_source_files_properties(gltf_structure_test.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
endif()
if(FLYPATH_BUILD_BENCHMARKS)
  flypath_add_benchmark(geometry_benchmark
    SOURCES geometry_benchmark.cpp
    LIBS flypath_geometry)
endif()
