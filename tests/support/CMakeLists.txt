# Test and benchmark support, not product: the inverse-physics round trips (asserted by
# agent_inverse_test, printed by inverse_bench) and the scripted protocol Bot (server tests and
# server_bench).
add_library(ghostball_round_trip round_trip.cpp)
ghostball_headers(ghostball_round_trip)
target_link_libraries(ghostball_round_trip PUBLIC ghostball_agent PRIVATE ghostball_warnings)

add_library(ghostball_bot bot.cpp)
ghostball_headers(ghostball_bot)
target_link_libraries(ghostball_bot PUBLIC ghostball_server PRIVATE ghostball_warnings)
