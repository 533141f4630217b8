# The agent's network side: ClientConnection carrying a Player's decisions (sockets live here,
# not in ghostball_agent), and the ghostball-agent executable.
add_library(ghostball_agent_client agent_client.cpp)
target_link_libraries(ghostball_agent_client PUBLIC ghostball_agent ghostball_protocol
  PRIVATE spdlog::spdlog ghostball_warnings)

add_executable(ghostball-agent main.cpp)
target_link_libraries(ghostball-agent PRIVATE ghostball_agent_client spdlog::spdlog CLI11::CLI11
  ghostball_warnings)
