# libFuzzer targets of the readers of user files (docs/testing.md). A target
# is one file fuzz/<name>_fuzzer.cc defining LLVMFuzzerTestOneInput; this
# file picks it up. Every target links fivelink_harness (which holds the
# scenario, sweep and gait readers) and is seeded with scenarios/ and models/.
#   - every build with tests: fuzz_replay_<name>, a CTest running the target
#     on its regression inputs tests/fuzz/<name>/ and on the seed corpus;
#   - FIVELINK_FUZZ=ON (clang, build-fuzz/, scripts/fuzz.sh): the libFuzzer
#     binary <name>_fuzzer.
file(GLOB FIVELINK_FUZZ_TARGETS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_fuzzer.cc)
set(FIVELINK_FUZZ_SEEDS ${CMAKE_SOURCE_DIR}/scenarios ${CMAKE_SOURCE_DIR}/models)
add_custom_target(fivelink_fuzzers)
foreach(src ${FIVELINK_FUZZ_TARGETS})
  get_filename_component(file ${src} NAME_WE)
  string(REGEX REPLACE "_fuzzer$" "" name ${file})
  if(FIVELINK_FUZZ)
    add_executable(${name}_fuzzer ${src})
    target_link_options(${name}_fuzzer PRIVATE -fsanitize=fuzzer)
    set(target ${name}_fuzzer)
    add_dependencies(fivelink_fuzzers ${target})
  else()
    add_executable(fuzz_replay_${name} ${src} replay_main.cc)
    fivelink_sanitizer_options(fuzz_replay_${name})
    set(target fuzz_replay_${name})
    add_test(NAME fuzz_replay_${name}
             COMMAND fuzz_replay_${name} ${CMAKE_SOURCE_DIR}/tests/fuzz/${name} ${FIVELINK_FUZZ_SEEDS})
    set_tests_properties(fuzz_replay_${name} PROPERTIES TIMEOUT 300)
  endif()
  target_link_libraries(${target} PRIVATE fivelink_harness)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${target} PRIVATE FIVELINK_FUZZ_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endforeach()
