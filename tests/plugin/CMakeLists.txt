# Controllers from outside: the controller registry (declared options checked,
# resolved and documented), and the PD walking example of docs/extending.md
# run on the engine.
if(TARGET fivelink_harness)
  fivelink_add_test(plugin_tests SOURCES registry_test.cc pd_walk_test.cc LIBS fivelink_harness)
endif()
