file(GLOB MODEL_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
# dsp_model_test.cc checks the DSP model along the seed 000 reference (src/gait/dsp).
fivelink_add_test(model_tests SOURCES ${MODEL_TEST_SOURCES} LIBS fivelink_model fivelink_gait)
