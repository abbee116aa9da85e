add_library(flypath_core atomic_file.cpp error.cpp output_folder.cpp)
target_include_directories(flypath_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(flypath_core PRIVATE flypath_warnings)
