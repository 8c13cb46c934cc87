# The Python module (python/): run with Debian's python3 (numpy) against the
# built package in build/python. Each file is one CTest.
if(FIVELINK_PYTHON)
  set(py ${Python3_EXECUTABLE})
  if(NOT py)
    set(py /usr/bin/python3)
  endif()
  # Sanitizer build: the instrumented module needs the ASan run-time loaded
  # first in the uninstrumented interpreter. Leak checking is off in the
  # interpreter: every allocation made from Python has the interpreter's
  # frames on its stack, so a suppression cannot tell its own (third-party)
  # leaks from the module's; the C++ tests leak-check the same library code.
  set(sanitizer_env "")
  if(FIVELINK_SANITIZE)
    set(sanitizer_env ";LD_PRELOAD=${FIVELINK_ASAN_RUNTIME};ASAN_OPTIONS=detect_leaks=0")
  endif()
  foreach(name model runs twin install session env boundary doctests bench card)
    add_test(NAME python_${name}
             COMMAND ${py} ${CMAKE_CURRENT_SOURCE_DIR}/test_${name}.py
             WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
    set_tests_properties(python_${name} PROPERTIES TIMEOUT 300
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;FIVELINK_PROGRAM=$<TARGET_FILE:fivelink>;FIVELINK_SOURCE_DIR=${CMAKE_SOURCE_DIR};FIVELINK_BUILD_DIR=${CMAKE_BINARY_DIR};FIVELINK_CMAKE=${CMAKE_COMMAND}${sanitizer_env}")
  endforeach()
  # Every script under examples/ runs as one CTest (short versions:
  # FIVELINK_EXAMPLE_QUICK=1); a new example is picked up by the next configure.
  file(GLOB_RECURSE example_scripts CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/examples/*.py)
  foreach(script ${example_scripts})
    get_filename_component(name ${script} NAME_WE)
    add_test(NAME example_${name} COMMAND ${py} ${script} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
    set_tests_properties(example_${name} PROPERTIES TIMEOUT 300
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;FIVELINK_PROGRAM=$<TARGET_FILE:fivelink>;FIVELINK_EXAMPLE_QUICK=1${sanitizer_env}")
  endforeach()
endif()
