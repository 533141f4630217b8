# FastFiz's XML-RPC agent API on the reference server (issue 7): the backend that runs the wire's
# calls (protocol/xmlrpc/) as the server's typed agent calls (server_backend) and the HTTP route
# at /api.pl.
add_library(ghostball_xmlrpc_server server_backend.cpp api_pl_route.cpp)
ghostball_headers(ghostball_xmlrpc_server)
target_link_libraries(ghostball_xmlrpc_server PUBLIC ghostball_xmlrpc ghostball_server
  ghostball_http PRIVATE PkgConfig::SODIUM ghostball_warnings)
