# FastFiz's XML-RPC agent API on the reference server (issue 7): the pure call-body layer
# (xmlrpc_api), the backend that runs it through the server's own handlers (server_backend) and
# the HTTP route at /api.pl.
include(${GHOSTBALL_ROOT}/server-sim/xmlrpc/xmlrpc_c.cmake)

add_library(ghostball_xmlrpc_api xmlrpc_api.cpp)
ghostball_headers(ghostball_xmlrpc_api HEADERS server-sim/xmlrpc/agent_backend.h)
target_link_libraries(ghostball_xmlrpc_api PUBLIC ghostball_protocol ghostball_rules
  PRIVATE ghostball_xmlrpc_c ghostball_warnings)

add_library(ghostball_xmlrpc_server server_backend.cpp api_pl_route.cpp)
ghostball_headers(ghostball_xmlrpc_server)
target_link_libraries(ghostball_xmlrpc_server PUBLIC ghostball_xmlrpc_api ghostball_server
  ghostball_http PRIVATE PkgConfig::SODIUM ghostball_warnings)
