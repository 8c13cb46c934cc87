# The evaluating observers and their typed results, the observer registry
# and its built-in observers, the stop rules and the analytic replay.
fivelink_layer_library(fivelink_harness_metrics
  LINKS fivelink_harness_config fivelink_harness_core fivelink_gait fivelink_hybrid fmt::fmt)
# The files that register the built-in observers. An observer registered from
# any other file (a user's own) runs the same, but the generated docs and the
# tests' lists of known observers keep to these (observer_registry.h).
set_source_files_properties(dsp_force_check.cc PROPERTIES COMPILE_DEFINITIONS FIVELINK_BUILTIN_OBSERVER)
# Observers register themselves from static initialisers in files nothing
# else refers to; a linker drops such objects from a static archive, so the
# layers above link the whole archive.
add_library(fivelink_harness_metrics_all INTERFACE)
target_link_libraries(fivelink_harness_metrics_all INTERFACE "$<LINK_LIBRARY:WHOLE_ARCHIVE,fivelink_harness_metrics>")
