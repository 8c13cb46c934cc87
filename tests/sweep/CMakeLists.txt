# Sweeps, merge, bench helpers (issue 3). Needs the harness library.
if(TARGET fivelink_harness)
  fivelink_add_test(sweep_test
    SOURCES sweep_spec_test.cc sweep_results_test.cc sweep_run_test.cc
    LIBS fivelink_harness)
endif()
