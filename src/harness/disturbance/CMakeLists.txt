# The disturbances of a run: terrain, sensing, actuation and push hooks.
fivelink_layer_library(fivelink_harness_disturbance LINKS fivelink_harness_config fivelink_harness_core fmt::fmt)
