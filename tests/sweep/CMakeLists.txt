# Sweeps, merge and the no-allocation check of the harness
# step. Needs the harness library.
if(TARGET fivelink_harness)
  fivelink_add_test(sweep_test
    SOURCES sweep_spec_test.cc sweep_results_test.cc sweep_run_test.cc sweep_journal_test.cc
            sweep_stream_test.cc
    LIBS fivelink_harness fivelink_studies)
  # Own executable: it replaces the global operator new/delete.
  fivelink_add_test(harness_alloc_test SOURCES alloc_test.cc LIBS fivelink_harness)
endif()
# The command lines end to end (runs the built `fivelink`).
if(TARGET fivelink)
  fivelink_add_test(sweep_cli_test SOURCES sweep_cli_test.cc)
  target_compile_definitions(sweep_cli_test PRIVATE FIVELINK_BINARY="$<TARGET_FILE:fivelink>")
  add_dependencies(sweep_cli_test fivelink)
endif()
# Kill-and-resume, locks and output faults of the real `fivelink sweep`.
if(TARGET fivelink)
  fivelink_add_test(sweep_resume_test SOURCES sweep_resume_test.cc sweep_output_faults_test.cc)
  target_compile_definitions(sweep_resume_test PRIVATE FIVELINK_BINARY="$<TARGET_FILE:fivelink>")
  add_dependencies(sweep_resume_test fivelink)
endif()
