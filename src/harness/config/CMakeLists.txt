# Scenarios and their keys: the scenario reader, the key tables, the
# controller options and disturbance specs as configuration, the docs text.
fivelink_layer_library(fivelink_harness_config
  LINKS fivelink_config fivelink_controllers_all fivelink_gait fivelink_engine fivelink_model fivelink_common
        tomlplusplus::tomlplusplus fmt::fmt)
