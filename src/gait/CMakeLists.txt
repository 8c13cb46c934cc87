# Seed 002 gait design: time-scale trajectories, ζ dynamics, Poincaré map,
# NLopt optimisation, gait files and posture files (TOML). Analytic only: no MuJoCo include here.
# Shared parts (gait files, robots, starts, postures, the 1-D Poincaré map) here;
# one folder per method and part: timescale/ (seed 002), hzd/, optim/ (the
# NLopt set-up), dsp/ (the seed 000 double-support reference).
file(GLOB FIVELINK_GAIT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc
     ${CMAKE_CURRENT_SOURCE_DIR}/timescale/*.cc ${CMAKE_CURRENT_SOURCE_DIR}/hzd/*.cc
     ${CMAKE_CURRENT_SOURCE_DIR}/optim/*.cc ${CMAKE_CURRENT_SOURCE_DIR}/dsp/*.cc)
add_library(fivelink_gait STATIC ${FIVELINK_GAIT_SOURCES})
target_include_directories(fivelink_gait PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(fivelink_gait PUBLIC fivelink_model NLopt::nlopt nlohmann_json::nlohmann_json
                                           fmt::fmt tomlplusplus::tomlplusplus)
