# The harness as libraries, one folder and one static target per concern,
# each linking only the targets below it (the order of the layer table in
# tests/repo/check_layers.py, printed in docs/architecture.md):
#   config, core (siblings) -> disturbance, metrics -> output -> run -> sweep
# (src/studies sits above sweep). fivelink_harness is all of them.

# One library per folder: its *.cc, the include roots src/ and the repository,
# and the targets it may use.
function(fivelink_layer_library name)
  cmake_parse_arguments(L "" "" "LINKS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
  add_library(${name} STATIC ${sources})
  target_include_directories(${name} PUBLIC ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC ${L_LINKS})
endfunction()

foreach(dir config core disturbance metrics output run sweep)
  add_subdirectory(${dir})
endforeach()

add_library(fivelink_harness INTERFACE)
target_link_libraries(fivelink_harness INTERFACE fivelink_harness_sweep)
