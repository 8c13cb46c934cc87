# FIVELINK_FUZZ=ON: the libFuzzer build (scripts/fuzz.sh, build-fuzz/). Needs
# clang (Debian clang, libfuzzer-14-dev): every source is built with
# coverage for libFuzzer and with ASan + UBSan (undefined behaviour is
# fatal); only the fuzz targets and the libraries they link are built
# (target fivelink_fuzzers).
option(FIVELINK_FUZZ "Build the libFuzzer targets in fuzz/ (clang only)" OFF)
if(FIVELINK_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "FIVELINK_FUZZ needs clang: -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang")
  endif()
  add_compile_options(-O1 -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -gline-tables-only)
  add_link_options(-fsanitize=address,undefined)
endif()
