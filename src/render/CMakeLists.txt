# Off-screen rendering (OSMesa + MuJoCo mjr_*), PNG output, frame writer,
# stick diagrams and snapshot replays of a Plant. With src/engine, the only
# layer that includes MuJoCo; MuJoCo is PRIVATE (headers used outside
# src/render, e.g. snapshot_renders.h and png_io.h, do not include it).
file(GLOB FIVELINK_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(fivelink_render STATIC ${FIVELINK_RENDER_SOURCES})
target_include_directories(fivelink_render PUBLIC ${CMAKE_SOURCE_DIR}/src)
# Debian's libmujoco loads GL with dlopen, so OSMesa is linked here explicitly.
target_link_libraries(fivelink_render PUBLIC fivelink_engine fivelink_common fmt::fmt
                      PRIVATE mujoco::mujoco ${OSMESA_LIBRARY} ${LODEPNG_LIBRARY})
