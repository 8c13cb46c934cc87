# The `fivelink` executable: apps/main.cc plus one apps/cmd_*.cc per
# subcommand (self-registering), built at build/fivelink.
file(GLOB FIVELINK_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_executable(fivelink ${FIVELINK_APP_SOURCES})
fivelink_sanitizer_options(fivelink)
# Each subcommand file has its own file-local Options and run(): never
# compiled together, also in the unity builds of scripts/sanitize.sh and fuzz.sh.
set_target_properties(fivelink PROPERTIES UNITY_BUILD OFF)
target_include_directories(fivelink PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fivelink PRIVATE fivelink_model CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt)
foreach(lib fivelink_gait fivelink_hybrid fivelink_engine fivelink_render fivelink_harness fivelink_card fivelink_studies)
  if(TARGET ${lib})
    target_link_libraries(fivelink PRIVATE ${lib})
  endif()
endforeach()
