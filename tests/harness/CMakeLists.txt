# Scenario harness and the closed-loop checks of both papers on the engine:
# bad scenario input, resolved-scenario round trip, baselines, run outputs and
# renders, a 6-step law (40) walk vs the analytic replay, DSP on the engine,
# the robot keys (plant.robot, controller.believed_robot and their old names).
if(TARGET fivelink_harness)
  fivelink_add_test(harness_tests
    SOURCES scenario_errors_test.cc resolved_roundtrip_test.cc baseline_runs_test.cc
            run_outputs_test.cc walking_test.cc dsp_engine_test.cc divergence_test.cc
            output_schema_test.cc robot_keys_test.cc plot_script_test.cc run_endings_test.cc
    LIBS fivelink_harness fivelink_studies)
  # HZD walking on the rigid plant (scenarios/*_hzd.toml), 4 runs of 25 steps.
  fivelink_add_test(hzd_walk_tests SOURCES hzd_walk_test.cc LIBS fivelink_harness)
  # The measured return map and the audit on the committed nominal walks (2 runs of 25 steps).
  fivelink_add_test(convergence_audit_tests SOURCES convergence_audit_test.cc LIBS fivelink_harness)
endif()
