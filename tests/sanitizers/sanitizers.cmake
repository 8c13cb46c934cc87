# FIVELINK_SANITIZE=ON: every target is built with AddressSanitizer and
# UndefinedBehaviorSanitizer, in a build folder of its own (build-asan,
# docs/testing.md). Undefined behaviour is fatal (-fno-sanitize-recover), so
# a finding fails the test that hit it. The run-time options and the leak
# suppressions are compiled into each executable (sanitizer_options.cc), so a
# plain `ctest` in that folder runs with them.
option(FIVELINK_SANITIZE "Build with -fsanitize=address,undefined (a second build folder)" OFF)
if(FIVELINK_SANITIZE)
  # -O1: the usual sanitizer level; it builds much faster than -O3 and keeps stacks exact.
  add_compile_options(-O1 -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g1)
  add_link_options(-fsanitize=address,undefined)
  add_library(fivelink_sanitizer_options OBJECT ${CMAKE_CURRENT_LIST_DIR}/sanitizer_options.cc)
  target_compile_definitions(fivelink_sanitizer_options PRIVATE
    FIVELINK_LSAN_SUPPRESSIONS="${CMAKE_CURRENT_LIST_DIR}/lsan.supp")
  # /usr/bin/python3 is not instrumented: the Python tests preload the ASan
  # run-time into it so that the instrumented module can load.
  # libstdc++ is preloaded with it: the interpreter does not link libstdc++,
  # so without it ASan's __cxa_throw interceptor finds no real function and
  # aborts on the module's first C++ exception.
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
                  OUTPUT_VARIABLE fivelink_libasan OUTPUT_STRIP_TRAILING_WHITESPACE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libstdc++.so
                  OUTPUT_VARIABLE fivelink_libstdcxx OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(FIVELINK_ASAN_RUNTIME "${fivelink_libasan}:${fivelink_libstdcxx}")
endif()

# Links the sanitizer options into an executable (no-op without FIVELINK_SANITIZE).
function(fivelink_sanitizer_options target)
  if(FIVELINK_SANITIZE)
    target_link_libraries(${target} PRIVATE fivelink_sanitizer_options)
  endif()
endfunction()
