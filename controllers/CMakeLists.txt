# Controllers: written against the analytic model interface only (never
# MuJoCo). Every controllers/*.cc and controllers/<family>/*.cc is part of the
# library, so a new controller is added by dropping its files here
# (CONFIGURE_DEPENDS: the build re-globs). The interface and the registry at
# the top; one folder per family: baseline/, dsp/ (Mu & Wu 2004), walking/
# (law (40), pd_walk, hzd); one file per registered type.
file(GLOB FIVELINK_CONTROLLER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc
     ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cc)
add_library(fivelink_controllers STATIC ${FIVELINK_CONTROLLER_SOURCES})
# The files that register the built-in controller types. A type registered
# from any other file (a user's own) runs the same, but the generated docs
# and the tests' lists of known types keep to these (controller_registry.h).
# Each is named by its path below controllers/ (ControllerType::source_file).
foreach(file baseline/register_passive.cc baseline/register_posture_ct.cc dsp/register_dsp.cc
             walking/register_law40.cc walking/pd_walker.cc walking/hzd_controller.cc)
  set_source_files_properties(${file} PROPERTIES COMPILE_DEFINITIONS
                              "FIVELINK_BUILTIN_CONTROLLER;FIVELINK_BUILTIN_CONTROLLER_FILE=\"${file}\"")
endforeach()
target_include_directories(fivelink_controllers PUBLIC ${CMAKE_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(fivelink_controllers PUBLIC fivelink_model fivelink_gait)
# Controller types register themselves from static initialisers in files
# nothing else refers to (controllers/controller_registry.h); a linker drops
# such objects from a static archive, so the harness links the whole archive.
add_library(fivelink_controllers_all INTERFACE)
target_link_libraries(fivelink_controllers_all INTERFACE "$<LINK_LIBRARY:WHOLE_ARCHIVE,fivelink_controllers>")
