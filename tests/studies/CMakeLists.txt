# The studies (src/studies) on the engine: the gait front, robustness maps
# and the Poincaré domain, the timestep frontier, the bench plumbing.
if(TARGET fivelink_harness)
  fivelink_add_test(studies_tests
    SOURCES gait_front_test.cc robustness_map_test.cc timestep_frontier_test.cc bench_test.cc
    LIBS fivelink_harness fivelink_studies)
endif()
