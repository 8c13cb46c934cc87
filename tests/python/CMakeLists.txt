# The Python module (python/): run with Debian's python3 (numpy) against the
# built package in build/python. Each file is one CTest.
if(FIVELINK_PYTHON)
  set(py ${Python3_EXECUTABLE})
  if(NOT py)
    set(py /usr/bin/python3)
  endif()
  foreach(name model runs twin install)
    add_test(NAME python_${name}
             COMMAND ${py} ${CMAKE_CURRENT_SOURCE_DIR}/test_${name}.py
             WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
    set_tests_properties(python_${name} PROPERTIES TIMEOUT 300
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;FIVELINK_PROGRAM=$<TARGET_FILE:fivelink>;FIVELINK_SOURCE_DIR=${CMAKE_SOURCE_DIR};FIVELINK_BUILD_DIR=${CMAKE_BINARY_DIR};FIVELINK_CMAKE=${CMAKE_COMMAND}")
  endforeach()
endif()
