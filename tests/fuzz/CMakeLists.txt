# libFuzzer targets. The same sources make two kinds of executables:
# - with FLYPATH_FUZZ (clang; tools/fuzz.sh builds them in build-fuzz): every library
#   instrumented with -fsanitize=fuzzer-no-link plus ASan and UBSan (top-level
#   CMakeLists.txt); fuzz_<target> links libFuzzer's main.
# - with the tests (FLYPATH_BUILD_TESTS): each target linked with replay_main.cpp and
#   registered with ctest as fuzz_replay_<target>, replaying the committed regression inputs
#   (regressions/<target>/: every crash, hang or leak the fuzzer found) and the seed corpus.
# A build with both (tools/test.sh --sanitize=quick, which CI runs) has both kinds: one clang
# build whose instrumented libraries serve the fuzz targets and the sanitizer tests.
set(FLYPATH_SHARED_DATA "${PROJECT_SOURCE_DIR}/../shared/data")
set(flypath_fuzz_targets path_loader scene_loader mesh_obj mesh_ply mesh_gltf sequence)
set(flypath_fuzz_source_path_loader fuzz_path_loader.cpp)
set(flypath_fuzz_libs_path_loader flypath_parse flypath_path)
set(flypath_fuzz_seeds_path_loader ${PROJECT_SOURCE_DIR}/paths)
set(flypath_fuzz_source_scene_loader fuzz_scene_loader.cpp)
set(flypath_fuzz_libs_scene_loader flypath_parse)
set(flypath_fuzz_seeds_scene_loader ${PROJECT_SOURCE_DIR}/scenes)
set(flypath_fuzz_source_mesh_obj fuzz_mesh_import.cpp)
set(flypath_fuzz_libs_mesh_obj flypath_geometry)
set(flypath_fuzz_seeds_mesh_obj ${FLYPATH_SHARED_DATA}/edge_cases/obj ${FLYPATH_SHARED_DATA}/cornell)
set(flypath_fuzz_source_mesh_ply fuzz_mesh_import.cpp)
set(flypath_fuzz_libs_mesh_ply flypath_geometry)
set(flypath_fuzz_seeds_mesh_ply ${FLYPATH_SHARED_DATA}/edge_cases/ply)
set(flypath_fuzz_source_mesh_gltf fuzz_mesh_gltf.cpp)
set(flypath_fuzz_libs_mesh_gltf flypath_geometry)
set(flypath_fuzz_seeds_mesh_gltf ${CMAKE_CURRENT_SOURCE_DIR}/seeds/mesh_gltf)
set(flypath_fuzz_source_sequence fuzz_sequence.cpp)
set(flypath_fuzz_libs_sequence flypath_sequence)
set(flypath_fuzz_seeds_sequence ${CMAKE_CURRENT_SOURCE_DIR}/seeds/sequence)

foreach(target ${flypath_fuzz_targets})
  if(FLYPATH_FUZZ)
    add_executable(fuzz_${target} ${flypath_fuzz_source_${target}})
    target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(fuzz_${target} PRIVATE ${flypath_fuzz_libs_${target}} flypath_warnings)
  endif()
  if(FLYPATH_BUILD_TESTS)
    add_executable(fuzz_replay_${target} ${flypath_fuzz_source_${target}} replay_main.cpp)
    add_test(NAME fuzz_replay_${target}
      COMMAND fuzz_replay_${target} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target}
        ${flypath_fuzz_seeds_${target}})
    target_link_libraries(fuzz_replay_${target} PRIVATE ${flypath_fuzz_libs_${target}}
      flypath_warnings)
  endif()
endforeach()
foreach(prefix fuzz_ fuzz_replay_)
  if(TARGET ${prefix}mesh_obj)
    target_compile_definitions(${prefix}mesh_obj PRIVATE FLYPATH_FUZZ_MESH_EXTENSION=".obj")
    target_compile_definitions(${prefix}mesh_ply PRIVATE FLYPATH_FUZZ_MESH_EXTENSION=".ply")
  endif()
endforeach()
