if(FLYPATH_BUILD_TESTS)
  # Assimp: the real glTF reader of gltf_assimp_test (the same library mesh import uses).
  find_package(assimp REQUIRED)
  flypath_add_test(export_test
    SOURCES camera_conventions_test.cpp format_writers_test.cpp gltf_assimp_test.cpp
      gltf_schema_test.cpp
    LIBS flypath_export nlohmann_json::nlohmann_json assimp::assimp)
endif()
