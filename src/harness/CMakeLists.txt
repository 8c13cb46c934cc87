# Scenarios, runner, metrics, sweeps and outputs. Links the engine (MuJoCo)
# and renderer with the MuJoCo-free controllers.
file(GLOB FIVELINK_HARNESS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(fivelink_harness STATIC ${FIVELINK_HARNESS_SOURCES})
target_include_directories(fivelink_harness PUBLIC ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR})
target_link_libraries(fivelink_harness PUBLIC fivelink_engine fivelink_controllers_all fivelink_gait
                      tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json fmt::fmt Threads::Threads)
if(TARGET fivelink_render)
  target_link_libraries(fivelink_harness PUBLIC fivelink_render)
  target_compile_definitions(fivelink_harness PUBLIC FIVELINK_HAVE_RENDER=1)
endif()
