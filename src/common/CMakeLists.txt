# Dependency-free helpers shared by every layer: where the installed or
# build-tree data (models, scenarios, scripts) lives at run time.
add_library(fivelink_common STATIC data_paths.cc)
target_include_directories(fivelink_common PUBLIC ${CMAKE_SOURCE_DIR}/src)
