# Dependency-free helpers shared by every layer: where the installed or
# build-tree data (models, scenarios, scripts) lives at run time, and the one
# parallel-for of sweeps and studies, the listing of a folder's .toml files.
add_library(fivelink_common STATIC data_paths.cc parallel_for.cc toml_files.cc)
target_include_directories(fivelink_common PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(fivelink_common PUBLIC Threads::Threads)
