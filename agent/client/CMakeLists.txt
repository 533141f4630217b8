# The agent's network side: ClientConnection carrying a Player's decisions (sockets live here,
# not in ghostball_agent), and the ghostball-agent executable.
add_library(ghostball_agent_client agent_client.cpp)
ghostball_headers(ghostball_agent_client)
target_link_libraries(ghostball_agent_client PUBLIC ghostball_agent ghostball_protocol
  PRIVATE spdlog::spdlog ghostball_warnings)

# FastFiz's XML-RPC client side (--xmlrpc URL): the agent's loop on the XML-RPC wire
# (protocol/xmlrpc/: HTTP POST over Beast), XML by xmlrpc-c.
add_library(ghostball_agent_xmlrpc xmlrpc_agent.cpp)
ghostball_headers(ghostball_agent_xmlrpc)
target_link_libraries(ghostball_agent_xmlrpc PUBLIC ghostball_agent_client
  PRIVATE ghostball_xmlrpc ghostball_xmlrpc_c spdlog::spdlog ghostball_warnings)

add_executable(ghostball-agent main.cpp)
target_link_libraries(ghostball-agent PRIVATE ghostball_agent_client ghostball_agent_xmlrpc
  spdlog::spdlog CLI11::CLI11
  ghostball_warnings)
