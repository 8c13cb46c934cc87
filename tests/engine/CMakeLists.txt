file(GLOB ENGINE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
fivelink_add_test(engine_tests SOURCES ${ENGINE_TEST_SOURCES} LIBS fivelink_engine fivelink_model)
