# The studies built on runs and sweeps: the gait front, robustness maps, the
# Poincare domain, the timestep frontier, the benchmarks, the catalog and
# the main job (the suite).
fivelink_layer_library(fivelink_studies LINKS fivelink_card fivelink_harness_sweep fivelink_gait nlohmann_json::nlohmann_json fmt::fmt)
