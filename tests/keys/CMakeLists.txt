# The scenario key table and the stand-alone program: docs/scenarios.md is
# what the table generates; files without keys, path-rule errors, reruns of
# scenario.resolved.toml from another folder, and an installed copy.
if(TARGET fivelink_harness)
  fivelink_add_test(keys_table_test SOURCES keys_docs_test.cc keys_table_test.cc LIBS fivelink_harness fivelink_studies)
endif()
if(TARGET fivelink)
  fivelink_add_test(keys_cli_test SOURCES keys_cli_test.cc LIBS nlohmann_json::nlohmann_json fmt::fmt)
  target_compile_definitions(keys_cli_test PRIVATE FIVELINK_BINARY="$<TARGET_FILE:fivelink>"
                             FIVELINK_TEST_BUILD_DIR="${CMAKE_BINARY_DIR}"
                             FIVELINK_TEST_CMAKE="${CMAKE_COMMAND}")
  add_dependencies(keys_cli_test fivelink)
  if(FIVELINK_SANITIZE)
    target_compile_definitions(keys_cli_test PRIVATE FIVELINK_SANITIZED_BUILD=1)
  endif()
endif()
