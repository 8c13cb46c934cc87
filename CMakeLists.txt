cmake_minimum_required(VERSION 3.25)
project(fivelink LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The Python module (python/, pybind11) links the static libraries into one
# shared object, so they are built position-independent when it is enabled.
option(FIVELINK_PYTHON "Build the Python module fivelink (python/, needs pybind11-dev python3-dev)" ON)
if(FIVELINK_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
# The build tree's pointer to its sources, beside every executable: how a build
# folder anywhere (cmake -S . -B /elsewhere) finds models/ and scenarios/ at run
# time (src/common/data_paths.h). Not installed: an installed binary uses its own data.
file(WRITE ${CMAKE_BINARY_DIR}/fivelink-source-dir.txt "${CMAKE_SOURCE_DIR}\n")

# Debian bookworm packages only (scripts/bootstrap.sh installs them).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(mujoco REQUIRED)
find_package(fmt REQUIRED)
find_package(GTest REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(NLopt REQUIRED)
find_package(benchmark REQUIRED)
find_library(OSMESA_LIBRARY OSMesa REQUIRED)
find_library(LODEPNG_LIBRARY lodepng REQUIRED)
find_package(Threads REQUIRED)

add_compile_options(-Wall -Wextra -Wno-unused-parameter)
# FIVELINK_SANITIZE: the ASan + UBSan build (docs/testing.md).
include(tests/sanitizers/sanitizers.cmake)
# FIVELINK_FUZZ: the libFuzzer build with clang (fuzz/, docs/testing.md).
include(fuzz/fuzzing.cmake)

# Layers (README "Layout and layers"): model <- gait <- controllers <- hybrid; engine, render
# <- harness (its sub-libraries) <- card <- studies <- apps. Only src/engine and src/render include MuJoCo.
foreach(dir src/common src/config src/model src/gait controllers src/hybrid src/engine src/render src/harness src/card src/studies apps)
  if(EXISTS ${CMAKE_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

# `cmake --install build --prefix P`: P/bin/fivelink and its data in
# P/share/fivelink (found at run time by src/common/data_paths.h).
include(GNUInstallDirs)
if(TARGET fivelink)
  install(TARGETS fivelink RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
set(FIVELINK_DATA_DEST ${CMAKE_INSTALL_DATADIR}/fivelink)
install(DIRECTORY models scenarios DESTINATION ${FIVELINK_DATA_DEST})
install(DIRECTORY bench/scenarios DESTINATION ${FIVELINK_DATA_DEST}/bench)
install(DIRECTORY scripts/ DESTINATION ${FIVELINK_DATA_DEST}/scripts FILES_MATCHING PATTERN "*.py")
install(FILES docs/claims.toml docs/report_views.toml DESTINATION ${FIVELINK_DATA_DEST}/docs)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
if(BUILD_TESTING OR FIVELINK_FUZZ)
  add_subdirectory(fuzz)
endif()
if(FIVELINK_PYTHON)
  add_subdirectory(python)
endif()
if(EXISTS ${CMAKE_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
