# Controllers, disturbance kinds and observers from outside: the controller
# registry (declared options checked, resolved and documented), the PD walking
# example of docs/extending.md run on the engine, a user's own disturbance
# kind, and the observer registry.
if(TARGET fivelink_harness)
  fivelink_add_test(plugin_tests SOURCES registry_test.cc pd_walk_test.cc observer_registry_test.cc
                    evaluation_facts_test.cc builder_facts_test.cc
                    LIBS fivelink_harness)

  # A program linking a user's observer named like a key the harness writes
  # in metrics (clashing_observer_program.cc) must stop before main() with the
  # registry's message; plugin_clash_tests runs it as a child process.
  add_executable(clashing_observer_program clashing_observer_program.cc)
  fivelink_sanitizer_options(clashing_observer_program)
  target_link_libraries(clashing_observer_program PRIVATE fivelink_harness_output)
  fivelink_add_test(plugin_clash_tests SOURCES clashing_observer_test.cc)
  target_compile_definitions(plugin_clash_tests PRIVATE FIVELINK_BINARY="$<TARGET_FILE:clashing_observer_program>")
  add_dependencies(plugin_clash_tests clashing_observer_program)

  # The tests that know the controller types, the disturbance kinds and the
  # observers (registries, scenario errors, disturbance keys, summary and
  # schema keys, the generated docs) once more with a user's own controller
  # file (extra_user_controller.cc), a user's own disturbance kind file
  # (user_disturbance_kind.cc, run on the engine by user_disturbance_test.cc)
  # and a user's own observer file (peak_hip_observer.cc, the observer example
  # of docs/extending.md) linked in: they must pass unchanged. Test names get
  # the prefix "with_user_type/".
  add_executable(plugin_user_type_tests extra_user_controller.cc user_disturbance_kind.cc
                 user_disturbance_test.cc registry_test.cc
                 peak_hip_observer.cc user_observer_test.cc user_observer_sweep_test.cc observer_registry_test.cc
                 ${CMAKE_SOURCE_DIR}/tests/harness/scenario_errors_test.cc
                 ${CMAKE_SOURCE_DIR}/tests/disturbance/keys_test.cc
                 ${CMAKE_SOURCE_DIR}/tests/harness/output_schema_test.cc
                 ${CMAKE_SOURCE_DIR}/tests/keys/keys_docs_test.cc)
  fivelink_sanitizer_options(plugin_user_type_tests)
  target_link_libraries(plugin_user_type_tests PRIVATE fivelink_harness fivelink_studies GTest::gtest GTest::gmock GTest::gtest_main)
  target_include_directories(plugin_user_type_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests ${CMAKE_SOURCE_DIR}/src
                                                            ${CMAKE_SOURCE_DIR})
  target_compile_definitions(plugin_user_type_tests PRIVATE FIVELINK_TEST_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  gtest_discover_tests(plugin_user_type_tests TEST_PREFIX "with_user_type/" DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT 300)
endif()
