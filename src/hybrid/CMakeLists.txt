# Analytic hybrid simulations of the pinned-foot biped (no engine): the
# per-phase law is a controller's (the law (40) tracker, the HZD output law),
# so this library sits above controllers/ and below the harness, which replays
# them after a run (harness/metrics/analytic_replay.h); `fivelink gait` and the
# gait tests check a gait's Poincaré prediction against them.
file(GLOB FIVELINK_HYBRID_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(fivelink_hybrid STATIC ${FIVELINK_HYBRID_SOURCES})
target_include_directories(fivelink_hybrid PUBLIC ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR})
# The whole controllers archive, as the harness links it (one link feature per item).
target_link_libraries(fivelink_hybrid PUBLIC fivelink_model fivelink_gait fivelink_controllers_all)
