# Controllers: written against the analytic model interface only (never
# MuJoCo). Every controllers/*.cc is part of the library, so a new controller
# is added by dropping its files here.
file(GLOB FIVELINK_CONTROLLER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(fivelink_controllers STATIC ${FIVELINK_CONTROLLER_SOURCES})
target_include_directories(fivelink_controllers PUBLIC ${CMAKE_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(fivelink_controllers PUBLIC fivelink_model fivelink_gait)
