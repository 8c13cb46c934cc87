# What a run writes: the run summary and its JSON, the output schema,
# the trace and snapshot recorders, atomic files and the plot launcher.
fivelink_layer_library(fivelink_harness_output
  LINKS fivelink_harness_metrics_all fivelink_common nlohmann_json::nlohmann_json fmt::fmt)
