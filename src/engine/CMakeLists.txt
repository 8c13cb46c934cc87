# MuJoCo adapter: with src/render the only library that includes
# <mujoco/mujoco.h>. MuJoCo is PRIVATE: the public headers forward-declare
# mjModel/mjData, so dependants get no MuJoCo include path
# (tests/repo/check_mujoco_confinement.py checks the sources).
file(GLOB FIVELINK_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(fivelink_engine STATIC ${FIVELINK_ENGINE_SOURCES})
target_include_directories(fivelink_engine PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(fivelink_engine PUBLIC fivelink_model fivelink_common fmt::fmt Eigen3::Eigen
                      PRIVATE mujoco::mujoco)
