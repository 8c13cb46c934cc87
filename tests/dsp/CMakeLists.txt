file(GLOB DSP_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
fivelink_add_test(dsp_tests SOURCES ${DSP_TEST_SOURCES}
                  LIBS fivelink_controllers fivelink_gait fivelink_model)
