file(GLOB GAIT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
fivelink_add_test(gait_tests SOURCES ${GAIT_TEST_SOURCES}
                  LIBS fivelink_gait fivelink_controllers fivelink_model)
