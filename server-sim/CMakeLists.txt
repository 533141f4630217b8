# server-sim: the reference game server (issue 4): ghostball_server (matches, clocks, noise,
# records in SQLite, administration) and the `ghostball-server` executable.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SQLITE3 REQUIRED IMPORTED_TARGET sqlite3)
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET libsodium)

# The HTTP listener (Boost.Beast) with a route table; the viewer and the XML-RPC API mount on it.
find_package(Threads REQUIRED)
add_library(ghostball_http http/http_server.cpp)
target_include_directories(ghostball_http PUBLIC ${GHOSTBALL_ROOT})
target_link_libraries(ghostball_http PUBLIC Boost::boost Threads::Threads
  PRIVATE nlohmann_json::nlohmann_json spdlog::spdlog ghostball_warnings)

add_library(ghostball_server db.cpp records.cpp password.cpp server.cpp bot.cpp)
target_include_directories(ghostball_server PUBLIC ${GHOSTBALL_ROOT})
target_link_libraries(ghostball_server PUBLIC ghostball_physics ghostball_rules ghostball_protocol
  PkgConfig::SQLITE3 spdlog::spdlog PRIVATE PkgConfig::SODIUM ghostball_warnings)

add_executable(ghostball-server main.cpp)
target_link_libraries(ghostball-server PRIVATE ghostball_server ghostball_http
  ghostball_xmlrpc_server CLI11::CLI11 ghostball_warnings)

# A benchmark, not a test: 64 concurrent random-vs-random games, and the loopback round trip.
add_executable(server_bench server_bench.cpp)
target_link_libraries(server_bench PRIVATE ghostball_server ghostball_warnings)

add_subdirectory(xmlrpc)
