# FastFiz's XML-RPC wire (spec §14), both ends of it, in one place: the server's call-body layer
# over an AgentBackend (xmlrpc_api, agent_backend.h), the client's HTTP POST (http_post), and
# what both refuse before xmlrpc-c's parser sees a body (xmlrpc_guard). No games, no sockets of
# a server: the reference server's backend and route live in server-sim/xmlrpc/, the agent's
# loop in agent/client/xmlrpc_agent.
include(${CMAKE_CURRENT_SOURCE_DIR}/xmlrpc_c.cmake)

add_library(ghostball_xmlrpc xmlrpc_guard.cpp xmlrpc_api.cpp http_post.cpp)
ghostball_headers(ghostball_xmlrpc HEADERS protocol/xmlrpc/agent_backend.h protocol/xmlrpc/api_pl.h)
target_link_libraries(ghostball_xmlrpc PUBLIC ghostball_protocol ghostball_rules
  PRIVATE ghostball_xmlrpc_c ghostball_warnings)
