# rules: game state, referees (FastFiz 8-ball, 9-ball, BCA) and the game codecs. No I/O.
add_library(ghostball_rules
  game.cpp
  eight_ball.cpp
  nine_ball.cpp
  bca.cpp
  names.cpp
  shot_replay.cpp
)
target_link_libraries(ghostball_rules PUBLIC ghostball_physics PRIVATE ghostball_warnings)
# The game-state codec (issue 3, written separately) joins the library when it lands.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/game_codec.cpp)
  target_sources(ghostball_rules PRIVATE game_codec.cpp)
endif()
# detail.h is the referees' shared internals: no other library sees it.
ghostball_headers(ghostball_rules HEADERS rules/game_state.h PRIVATE_HEADERS rules/detail.h)
