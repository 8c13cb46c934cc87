# The Python module `fivelink` (pybind11): the package python/fivelink/ plus
# the compiled fivelink._core, laid out in build/python/fivelink/ so that
# PYTHONPATH=build/python imports it. Built against Debian's /usr/bin/python3
# (it has numpy) unless Python3_EXECUTABLE says otherwise.
if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python the module is built for")
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG REQUIRED)

set(FIVELINK_PY_DIR ${CMAKE_BINARY_DIR}/python/fivelink)
file(GLOB FIVELINK_PY_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
pybind11_add_module(fivelink_python_core MODULE ${FIVELINK_PY_CORE_SOURCES})
set_target_properties(fivelink_python_core PROPERTIES OUTPUT_NAME _core
                      LIBRARY_OUTPUT_DIRECTORY ${FIVELINK_PY_DIR})
target_include_directories(fivelink_python_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(fivelink_python_core PRIVATE fivelink_harness fivelink_card fivelink_studies fivelink_model fmt::fmt)

# Pure-Python files, copied at build time; _paths.py says where the data
# folder and the fivelink program are (the build tree here, the install
# prefix once installed).
file(GLOB FIVELINK_PY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fivelink/*.py)
set(FIVELINK_PY_COPIES)
foreach(src ${FIVELINK_PY_SOURCES})
  get_filename_component(name ${src} NAME)
  add_custom_command(OUTPUT ${FIVELINK_PY_DIR}/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${src} ${FIVELINK_PY_DIR}/${name}
                     DEPENDS ${src})
  list(APPEND FIVELINK_PY_COPIES ${FIVELINK_PY_DIR}/${name})
endforeach()
set(FIVELINK_PATHS_DATA "'${CMAKE_SOURCE_DIR}'")
set(FIVELINK_PATHS_PROGRAM "'${CMAKE_BINARY_DIR}/fivelink'")
configure_file(paths.py.in ${FIVELINK_PY_DIR}/_paths.py @ONLY)
add_custom_target(fivelink_python ALL DEPENDS ${FIVELINK_PY_COPIES} fivelink_python_core)
if(TARGET fivelink)
  add_dependencies(fivelink_python fivelink)
endif()

# `cmake --install`: <prefix>/${FIVELINK_PYTHON_INSTALL_DIR}/fivelink, beside
# <prefix>/bin/fivelink and <prefix>/share/fivelink.
set(FIVELINK_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
    "install folder of the Python package, relative to the prefix")
file(RELATIVE_PATH FIVELINK_PY_TO_PREFIX /prefix/${FIVELINK_PYTHON_INSTALL_DIR}/fivelink /prefix)
set(FIVELINK_PATHS_DATA "_up('${FIVELINK_PY_TO_PREFIX}', 'share/fivelink')")
set(FIVELINK_PATHS_PROGRAM "_up('${FIVELINK_PY_TO_PREFIX}', 'bin/fivelink')")
configure_file(paths.py.in ${CMAKE_CURRENT_BINARY_DIR}/install/_paths.py @ONLY)
install(TARGETS fivelink_python_core LIBRARY DESTINATION ${FIVELINK_PYTHON_INSTALL_DIR}/fivelink)
install(FILES ${FIVELINK_PY_SOURCES} ${CMAKE_CURRENT_BINARY_DIR}/install/_paths.py
        DESTINATION ${FIVELINK_PYTHON_INSTALL_DIR}/fivelink)
