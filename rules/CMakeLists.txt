# rules: game state, referees (FastFiz 8-ball, 9-ball, BCA) and the game codecs. No I/O.
add_library(ghostball_rules INTERFACE)
target_include_directories(ghostball_rules INTERFACE ${GHOSTBALL_ROOT})
target_link_libraries(ghostball_rules INTERFACE ghostball_physics)
