# Controllers: written against the analytic model interface only (never
# MuJoCo). Every controllers/*.cc is part of the library, so a new controller
# is added by dropping its files here (CONFIGURE_DEPENDS: the build re-globs).
file(GLOB FIVELINK_CONTROLLER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(fivelink_controllers STATIC ${FIVELINK_CONTROLLER_SOURCES})
target_include_directories(fivelink_controllers PUBLIC ${CMAKE_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(fivelink_controllers PUBLIC fivelink_model fivelink_gait)
# Controller types register themselves from static initialisers in files
# nothing else refers to (controllers/controller_registry.h); a linker drops
# such objects from a static archive, so the harness links the whole archive.
add_library(fivelink_controllers_all INTERFACE)
target_link_libraries(fivelink_controllers_all INTERFACE "$<LINK_LIBRARY:WHOLE_ARCHIVE,fivelink_controllers>")
