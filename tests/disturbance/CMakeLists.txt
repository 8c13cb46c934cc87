# [[disturbance]] entries: each kind acts as its keys say (push momentum on
# rigid and Hunt-Crossley ground, zero-order hold, delay, noise, quantization,
# torque limit, motor lag, terrain geometry), the scenario/sweep keys and the
# "applied" leaves each kind declares (refused when undeclared).
if(TARGET fivelink_harness)
  fivelink_add_test(disturbance_tests
    SOURCES push_test.cc sensing_test.cc actuation_test.cc terrain_test.cc keys_test.cc applied_leaves_test.cc
    LIBS fivelink_harness)
endif()
