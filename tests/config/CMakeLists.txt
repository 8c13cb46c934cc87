# The strict reader of src/config: edit distance and the "did you mean"
# rule, FILE:LINE messages; and a typo fed to every reader that uses it
# (scenario, controller options, disturbance keys, sweep, map, robot file,
# posture file), each checked for its line and its suggestion.
fivelink_add_test(config_tests SOURCES key_spec_test.cc key_suggestion_test.cc toml_reader_test.cc toml_writer_test.cc LIBS fivelink_config)
if(TARGET fivelink_harness)
  fivelink_add_test(typo_tests SOURCES every_reader_typo_test.cc LIBS fivelink_harness fivelink_studies)
endif()
