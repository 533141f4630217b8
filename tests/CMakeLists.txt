include(Catch)
add_executable(ghostball_tests
  main.cpp
  conformance_test.cpp
  cue_strike_test.cpp
  motion_test.cpp
  collisions_test.cpp
  preconditions_test.cpp
  rack_test.cpp
  properties_test.cpp
  allocation_test.cpp
  quartic_test.cpp
  fast_path_test.cpp
  rules_conformance_test.cpp
  rules_eight_ball_test.cpp
  rules_nine_ball_test.cpp
  rules_bca_test.cpp
  codec_table_test.cpp
  codec_game_test.cpp
  noise_test.cpp
  protocol_framing_test.cpp
  protocol_messages_test.cpp
  protocol_tcp_test.cpp
  agent_players_test.cpp
  agent_e2e_test.cpp
  agent_reconnect_test.cpp
  agent_shots_test.cpp
  agent_position_test.cpp
  agent_planner_test.cpp
)
target_include_directories(ghostball_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ghostball_tests PRIVATE ghostball_tools ghostball_physics Catch2::Catch2
  ghostball_warnings)
target_link_libraries(ghostball_tests PRIVATE ghostball_protocol)
target_link_libraries(ghostball_tests PRIVATE ghostball_agent)
# The end-to-end agent test runs `ghostball match` (a server and two agent processes).
target_compile_definitions(ghostball_tests PRIVATE GHOSTBALL_CLI_BIN="$<TARGET_FILE:ghostball>")
# The reconnect test runs ghostball-server and two ghostball-agent processes itself.
target_compile_definitions(ghostball_tests PRIVATE
  GHOSTBALL_SERVER_BIN="$<TARGET_FILE:ghostball-server>"
  GHOSTBALL_AGENT_BIN="$<TARGET_FILE:ghostball-agent>")
add_dependencies(ghostball_tests ghostball-server ghostball-agent)
target_compile_definitions(ghostball_tests PRIVATE
  GHOSTBALL_FIXTURES_DIR="${GHOSTBALL_ROOT}/../shared/fixtures/fastfiz")
catch_discover_tests(ghostball_tests)
# GCC 12 reports a false maybe-uninitialized inside libstdc++'s <regex> (pulled in by Catch2's
# main) when building with the sanitizers; it is not our code.
set_source_files_properties(main.cpp PROPERTIES COMPILE_OPTIONS "-Wno-maybe-uninitialized")

# The reference server over real loopback TCP, and the kill -9 test that spawns ghostball-server.
add_executable(ghostball_server_tests main.cpp server_tcp_test.cpp server_kill_test.cpp)
target_include_directories(ghostball_server_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ghostball_server_tests PRIVATE ghostball_server Catch2::Catch2
  ghostball_warnings)
target_compile_definitions(ghostball_server_tests PRIVATE
  GHOSTBALL_SERVER_EXE="$<TARGET_FILE:ghostball-server>")
add_dependencies(ghostball_server_tests ghostball-server)
catch_discover_tests(ghostball_server_tests)
