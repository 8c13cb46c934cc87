# MuJoCo adapter: the one library (with src/render) that includes <mujoco/mujoco.h>.
file(GLOB FIVELINK_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(fivelink_engine STATIC ${FIVELINK_ENGINE_SOURCES})
target_include_directories(fivelink_engine PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(fivelink_engine PUBLIC fivelink_model fivelink_common mujoco::mujoco fmt::fmt Eigen3::Eigen)
