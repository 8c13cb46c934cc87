# Off-screen rendering (OSMesa + MuJoCo mjr_*), PNG output, frame writer and
# stick diagrams. With src/engine, the only layer that includes MuJoCo.
file(GLOB FIVELINK_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(fivelink_render STATIC ${FIVELINK_RENDER_SOURCES})
target_include_directories(fivelink_render PUBLIC ${CMAKE_SOURCE_DIR}/src)
# Debian's libmujoco loads GL with dlopen, so OSMesa is linked here explicitly.
target_link_libraries(fivelink_render PUBLIC fivelink_common mujoco::mujoco fmt::fmt
                      PRIVATE ${OSMESA_LIBRARY} ${LODEPNG_LIBRARY})
