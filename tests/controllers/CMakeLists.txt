# The controllers on the analytic model (no engine), one folder per family as
# in controllers/: dsp/ (Mu & Wu 2004 laws, the DSP closed loop, the force
# histogram), walking/ (the law (40) tracker past s = 1).
file(GLOB CONTROLLER_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*_test.cc)
fivelink_add_test(controllers_tests SOURCES ${CONTROLLER_TEST_SOURCES}
                  LIBS fivelink_controllers fivelink_gait fivelink_model)
