# Engine tests may use MuJoCo directly (they check the adapter against it).
file(GLOB ENGINE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
fivelink_add_test(engine_tests SOURCES ${ENGINE_TEST_SOURCES}
                  LIBS fivelink_engine fivelink_model mujoco::mujoco)
