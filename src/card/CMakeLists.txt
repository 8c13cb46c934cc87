# The robustness card (docs/card.md): per disturbance family the threshold
# at which a walk stops surviving, found by bracketing and bisection; the
# card's JSON and bar chart; the leaderboard of several cards.
file(GLOB FIVELINK_CARD_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(fivelink_card STATIC ${FIVELINK_CARD_SOURCES})
target_include_directories(fivelink_card PUBLIC ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR})
target_link_libraries(fivelink_card PUBLIC fivelink_harness)
