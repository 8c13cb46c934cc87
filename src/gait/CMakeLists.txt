# Seed 002 gait design: time-scale trajectories, ζ dynamics, Poincaré map,
# NLopt optimisation, gait files and posture files (TOML). Analytic only: no MuJoCo include here.
file(GLOB FIVELINK_GAIT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(fivelink_gait STATIC ${FIVELINK_GAIT_SOURCES})
target_include_directories(fivelink_gait PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(fivelink_gait PUBLIC fivelink_model NLopt::nlopt nlohmann_json::nlohmann_json
                                           fmt::fmt tomlplusplus::tomlplusplus)
