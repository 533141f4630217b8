# server-sim: the reference game server (issue 4). Nothing here yet.
add_library(ghostball_server INTERFACE)
target_link_libraries(ghostball_server INTERFACE ghostball_physics ghostball_protocol)
