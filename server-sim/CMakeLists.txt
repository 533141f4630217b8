# server-sim: the reference game server (issue 4): ghostball_server (matches, clocks, noise,
# records in SQLite, administration) and the `ghostball-server` executable.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SQLITE3 REQUIRED IMPORTED_TARGET sqlite3)
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET libsodium)

# The HTTP listener (Boost.Beast) with a route table; the viewer and the XML-RPC API mount on it.
find_package(Threads REQUIRED)
add_library(ghostball_http http/http_server.cpp)
ghostball_headers(ghostball_http)
target_link_libraries(ghostball_http PUBLIC Boost::boost Threads::Threads
  PRIVATE ghostball_protocol nlohmann_json::nlohmann_json spdlog::spdlog ghostball_warnings)

# The match engine: a match's game rules as pure functions (no sockets, SQL or threads), and the
# match's secret its draws are keyed by (libsodium's BLAKE2b and CSPRNG).
add_library(ghostball_match_engine match_engine.cpp match_secret.cpp)
ghostball_headers(ghostball_match_engine)
target_link_libraries(ghostball_match_engine PUBLIC ghostball_physics ghostball_rules
  ghostball_protocol_wire PRIVATE PkgConfig::SODIUM ghostball_warnings)

# Reading the records file: the SQLite layer, the game store's read side (game_store_reads, every
# query but the server's own) and a recorded shot as the viewer and `ghostball render --db` replay
# it. No server in it.
add_library(ghostball_records db.cpp game_store_reads.cpp viewer/recorded_shot.cpp)
ghostball_headers(ghostball_records)
target_link_libraries(ghostball_records PUBLIC ghostball_rules PkgConfig::SQLITE3
  PRIVATE ghostball_protocol_wire nlohmann_json::nlohmann_json ghostball_warnings)

add_library(ghostball_server game_store.cpp records.cpp agent_registry.cpp password.cpp
  credentials.cpp login_guard.cpp work_queue.cpp server.cpp server_requests.cpp server_admin.cpp
  verify_match.cpp)
ghostball_headers(ghostball_server PRIVATE_HEADERS server-sim/server_internal.h)
target_link_libraries(ghostball_server PUBLIC ghostball_match_engine ghostball_records ghostball_protocol
  PkgConfig::SQLITE3 spdlog::spdlog PRIVATE PkgConfig::SODIUM ghostball_warnings)

# The replay viewer (issue 6): its page and scripts are embedded into the binary at build time.
set(VIEWER_ASSETS index.html viewer.js motion.js table_canvas.js panel.js style.css)
set(VIEWER_ASSET_PATHS ${VIEWER_ASSETS})
list(TRANSFORM VIEWER_ASSET_PATHS PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/viewer/)
string(REPLACE ";" "," VIEWER_ASSET_LIST "${VIEWER_ASSETS}")
set(VIEWER_ASSETS_CPP ${CMAKE_CURRENT_BINARY_DIR}/viewer_assets_data.cpp)
add_custom_command(OUTPUT ${VIEWER_ASSETS_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUT=${VIEWER_ASSETS_CPP} -DSRC_DIR=${CMAKE_CURRENT_SOURCE_DIR}/viewer
    -DFILES=${VIEWER_ASSET_LIST} -P ${CMAKE_CURRENT_SOURCE_DIR}/viewer/embed_assets.cmake
  DEPENDS ${VIEWER_ASSET_PATHS} ${CMAKE_CURRENT_SOURCE_DIR}/viewer/embed_assets.cmake
  COMMENT "Embedding the viewer's assets" VERBATIM)
add_library(ghostball_viewer viewer/viewer_api.cpp viewer/shot_replay.cpp
  ${VIEWER_ASSETS_CPP})
ghostball_headers(ghostball_viewer PRIVATE_HEADERS server-sim/viewer/assets.h)
target_link_libraries(ghostball_viewer PUBLIC ghostball_server ghostball_http
  PRIVATE ghostball_warnings)

add_executable(ghostball-server main.cpp)
target_link_libraries(ghostball-server PRIVATE ghostball_server ghostball_http ghostball_viewer
  ghostball_xmlrpc_server CLI11::CLI11 ghostball_warnings)


add_subdirectory(xmlrpc)
