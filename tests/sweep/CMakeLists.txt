# Sweeps, merge, and the no-allocation check of the harness step (issue 3).
# Needs the harness library.
if(TARGET fivelink_harness)
  fivelink_add_test(sweep_test
    SOURCES sweep_spec_test.cc sweep_results_test.cc sweep_run_test.cc bench_test.cc
    LIBS fivelink_harness)
  # Own executable: it replaces the global operator new/delete.
  fivelink_add_test(harness_alloc_test SOURCES alloc_test.cc LIBS fivelink_harness)
endif()
