# Controllers: written against the analytic model interface only (never
# MuJoCo). Every controllers/*.cc is part of the library, so a new controller
# is added by dropping its files here (CONFIGURE_DEPENDS: the build re-globs).
file(GLOB FIVELINK_CONTROLLER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(fivelink_controllers STATIC ${FIVELINK_CONTROLLER_SOURCES})
# The files that register the built-in controller types. A type registered
# from any other file (a user's own) runs the same, but the generated docs
# and the tests' lists of known types keep to these (controller_registry.h).
set_source_files_properties(builtin_controllers.cc pd_walker.cc hzd_controller.cc
                            PROPERTIES COMPILE_DEFINITIONS FIVELINK_BUILTIN_CONTROLLER)
target_include_directories(fivelink_controllers PUBLIC ${CMAKE_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(fivelink_controllers PUBLIC fivelink_model fivelink_gait)
# Controller types register themselves from static initialisers in files
# nothing else refers to (controllers/controller_registry.h); a linker drops
# such objects from a static archive, so the harness links the whole archive.
add_library(fivelink_controllers_all INTERFACE)
target_link_libraries(fivelink_controllers_all INTERFACE "$<LINK_LIBRARY:WHOLE_ARCHIVE,fivelink_controllers>")
