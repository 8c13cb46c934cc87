# The robustness card (src/card, docs/card.md): the threshold search on
# known predicates, a reduced card of law (40) on dehghani whose recorded
# probes around each threshold rerun to the same verdicts from the written
# files, each family against the robustness map of its own axis, and each
# terrain family's threshold unmoved by its terrain's unswept length.
if(TARGET fivelink_card)
  fivelink_add_test(card_tests
    SOURCES threshold_search_test.cc card_rerun_test.cc card_map_test.cc card_input_test.cc leaderboard_test.cc
            card_terrain_test.cc
    LIBS fivelink_card fivelink_studies)
endif()
# The command line end to end (runs the built `fivelink`).
if(TARGET fivelink AND TARGET fivelink_card)
  fivelink_add_test(score_cli_tests SOURCES score_cli_test.cc)
  target_compile_definitions(score_cli_tests PRIVATE FIVELINK_BINARY="$<TARGET_FILE:fivelink>")
  add_dependencies(score_cli_tests fivelink)
endif()
