# What the run publishes and every observer consumes: samples, the
# StepObserver interface, the run status, the gait clock, the terrain plan.
fivelink_layer_library(fivelink_harness_core LINKS fivelink_controllers_all fivelink_engine fivelink_model)
