# protocol: the FastFiz-style agent protocol (issue 4), in two layers.
#
# ghostball_protocol_wire: transport-free — errors, line framing, the JSON envelope, the message
#   catalogue and its strict codec, GameState as JSON. No Asio: fuzzers, tools and a second
#   transport (XML-RPC over HTTP) link only this.
# ghostball_protocol: the Boost.Asio TCP layer on top — Session (one per connection, deadlines,
#   write queue) and ClientConnection (the agents' side: connect, request/response by id).
find_package(Threads REQUIRED)

add_library(ghostball_protocol_wire
  errors.cpp
  line_framing.cpp
  envelope.cpp
  json_reader.cpp
  display_text.cpp
  admin_token.cpp
  state_json.cpp
  messages.cpp
)
ghostball_headers(ghostball_protocol_wire)
target_link_libraries(ghostball_protocol_wire PUBLIC ghostball_rules nlohmann_json::nlohmann_json
  PRIVATE ghostball_warnings)

add_library(ghostball_protocol
  session.cpp
  listener.cpp
  client_connection.cpp
  connection_limits.cpp
)
ghostball_headers(ghostball_protocol)
target_link_libraries(ghostball_protocol PUBLIC ghostball_protocol_wire Boost::headers
  Threads::Threads PRIVATE ghostball_warnings)


# FastFiz's XML-RPC wire, on the same message types.
add_subdirectory(xmlrpc)
