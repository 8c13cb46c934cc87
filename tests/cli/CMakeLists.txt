# The command line as a user meets it: `fivelink list` against the
# registries and folders it reads, `fivelink robot mjcf` checked by
# check-model and check-dynamics, and the one exit-code table every command
# keeps (docs/cli.md).
if(TARGET fivelink AND TARGET fivelink_harness)
  fivelink_add_test(cli_tests SOURCES list_test.cc robot_mjcf_test.cc exit_codes_test.cc strict_gait_test.cc
                    LIBS fivelink_harness fivelink_studies nlohmann_json::nlohmann_json fmt::fmt)
  target_compile_definitions(cli_tests PRIVATE FIVELINK_BINARY="$<TARGET_FILE:fivelink>")
  add_dependencies(cli_tests fivelink)
endif()
