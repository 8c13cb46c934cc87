# The folders mirror src/gait: the shared parts here, timescale/, hzd/, dsp/.
file(GLOB GAIT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc
     ${CMAKE_CURRENT_SOURCE_DIR}/timescale/*_test.cc ${CMAKE_CURRENT_SOURCE_DIR}/hzd/*_test.cc
     ${CMAKE_CURRENT_SOURCE_DIR}/dsp/*_test.cc)
fivelink_add_test(gait_tests SOURCES ${GAIT_TEST_SOURCES}
                  LIBS fivelink_gait fivelink_hybrid fivelink_model)
# `fivelink gait optimize|front` option errors end to end (runs the built `fivelink`).
if(TARGET fivelink)
  fivelink_add_test(gait_cli_test SOURCES gait_cli/gait_cli_test.cc)
  target_compile_definitions(gait_cli_test PRIVATE FIVELINK_BINARY="$<TARGET_FILE:fivelink>")
  add_dependencies(gait_cli_test fivelink)
endif()
# A robot of one's own, end to end with the installed program (cmake --install into a scratch prefix).
if(TARGET fivelink)
  add_test(NAME gait_own_robot_install
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/own_robot_install_test.sh ${CMAKE_COMMAND} ${CMAKE_BINARY_DIR})
  set_tests_properties(gait_own_robot_install PROPERTIES TIMEOUT 600)
endif()
# `fivelink gait optimize --method hzd` reproduces models/gaits/*_hzd.json (runs the built `fivelink`).
if(TARGET fivelink)
  fivelink_add_test(hzd_design_cli_test SOURCES hzd/hzd_cli/hzd_design_cli_test.cc)
  target_compile_definitions(hzd_design_cli_test PRIVATE FIVELINK_BINARY="$<TARGET_FILE:fivelink>")
  add_dependencies(hzd_design_cli_test fivelink)
endif()
