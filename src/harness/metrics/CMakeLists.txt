# The evaluating observers and their typed results, the stop rules and
# the analytic replay.
fivelink_layer_library(fivelink_harness_metrics
  LINKS fivelink_harness_config fivelink_harness_core fivelink_gait fmt::fmt)
