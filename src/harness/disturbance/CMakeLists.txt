# The disturbances of a run: one registered kind (or small family of kinds)
# per file, each with its keys, rules and run-time class
# (disturbance_registry.h); a new kind is a new *.cc here (the glob re-runs).
fivelink_layer_library(fivelink_harness_disturbance LINKS fivelink_harness_config fivelink_harness_core fmt::fmt)
# The files that register the built-in kinds. A kind registered from any
# other file (a user's own) runs the same, but the generated docs and the
# tests' lists of known kinds keep to these.
set_source_files_properties(disturbance_push.cc disturbance_terrain.cc disturbance_sensing.cc
                            disturbance_actuation.cc PROPERTIES COMPILE_DEFINITIONS FIVELINK_BUILTIN_DISTURBANCE)
# Kinds register themselves from static initialisers in files nothing else
# refers to; a linker drops such objects from a static archive, so the run
# layer (and everything above it) links the whole archive.
add_library(fivelink_harness_disturbance_all INTERFACE)
target_link_libraries(fivelink_harness_disturbance_all
                      INTERFACE "$<LINK_LIBRARY:WHOLE_ARCHIVE,fivelink_harness_disturbance>")
