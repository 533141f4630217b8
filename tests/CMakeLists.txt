include(Catch)
add_subdirectory(support)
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
  eval_test.cpp
  agent_position_play_test.cpp
  agent_inverse_test.cpp
  agent_zones_test.cpp
  agent_planner_test.cpp
  agent_lookahead_test.cpp
  names_seeds_test.cpp
  retry_policy_test.cpp
  match_engine_test.cpp
  nine_ball_play_test.cpp
)
target_include_directories(ghostball_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ghostball_tests PRIVATE ghostball_tools ghostball_physics Catch2::Catch2
  ghostball_warnings)
target_link_libraries(ghostball_tests PRIVATE ghostball_protocol)
target_link_libraries(ghostball_tests PRIVATE ghostball_agent ghostball_match_engine
  ghostball_round_trip ghostball_child_process)
# The end-to-end agent test runs `ghostball match` (a server and two agent processes).
target_compile_definitions(ghostball_tests PRIVATE GHOSTBALL_CLI_BIN="$<TARGET_FILE:ghostball>")
# The reconnect test runs ghostball-server and two ghostball-agent processes itself.
target_compile_definitions(ghostball_tests PRIVATE
  GHOSTBALL_SERVER_BIN="$<TARGET_FILE:ghostball-server>"
  GHOSTBALL_AGENT_BIN="$<TARGET_FILE:ghostball-agent>")
add_dependencies(ghostball_tests ghostball-server ghostball-agent)
target_compile_definitions(ghostball_tests PRIVATE
  GHOSTBALL_FIXTURES_DIR="${GHOSTBALL_ROOT}/../shared/fixtures/fastfiz")
target_compile_definitions(ghostball_tests PRIVATE GHOSTBALL_TEST_DATA_DIR="${GHOSTBALL_ROOT}/tests/data")
catch_discover_tests(ghostball_tests)
# GCC 12 reports a false maybe-uninitialized inside libstdc++'s <regex> (pulled in by Catch2's
# main) when building with the sanitizers; it is not our code.
set_source_files_properties(main.cpp PROPERTIES COMPILE_OPTIONS "-Wno-maybe-uninitialized")

# The reference server over real loopback TCP, and the kill -9 test that spawns ghostball-server.
# Also the HTTP listener (server-sim/http) over loopback, and `ghostball render` (the executable,
# its SVG read back by xmllint, compared with the records of a game it plays).
add_executable(ghostball_server_tests main.cpp server_tcp_test.cpp server_kill_test.cpp
  http_server_test.cpp render_test.cpp viewer_replay_test.cpp game_store_test.cpp engine_identity_test.cpp
  fair_play_test.cpp seed_reveal_test.cpp server_access_test.cpp server_nine_ball_test.cpp)
target_include_directories(ghostball_server_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ghostball_server_tests PRIVATE ghostball_server ghostball_bot
  ghostball_agent_client ghostball_child_process
  ghostball_http
  ghostball_viewer Catch2::Catch2 ghostball_warnings)
target_compile_definitions(ghostball_server_tests PRIVATE GHOSTBALL_CLI_EXE="$<TARGET_FILE:ghostball>")
add_dependencies(ghostball_server_tests ghostball ghostball-agent)
target_compile_definitions(ghostball_server_tests PRIVATE
  GHOSTBALL_SERVER_EXE="$<TARGET_FILE:ghostball-server>")
add_dependencies(ghostball_server_tests ghostball-server)
catch_discover_tests(ghostball_server_tests)

# The replay viewer in a real headless Chromium: node runs tests/browser/viewer.test.mjs with
# playwright-core from tests/browser/node_modules and Debian's /usr/bin/chromium (both installed
# by scripts/setup.sh); the test exits 77 (skipped) when either is missing. It plays a recorded
# game with `ghostball match`, serves it with ghostball-server and saves viewer-mid-shot.png here.
find_program(NODE_EXECUTABLE node)
if(NODE_EXECUTABLE)
  add_test(NAME browser_viewer COMMAND ${NODE_EXECUTABLE}
    ${CMAKE_CURRENT_SOURCE_DIR}/browser/viewer.test.mjs --server $<TARGET_FILE:ghostball-server>
    --cli $<TARGET_FILE:ghostball> --agent $<TARGET_FILE:ghostball-agent>
    --out ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(browser_viewer PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS browser)
endif()

# FastFiz's XML-RPC API (issue 7): ghostball-server and ghostball-agent --xmlrpc processes on
# loopback, the exchange recorded and checked with xmlrpc-c's parser.
include(${GHOSTBALL_ROOT}/protocol/xmlrpc/xmlrpc_c.cmake)
add_executable(ghostball_xmlrpc_tests main.cpp xmlrpc_test.cpp xmlrpc_client_test.cpp
  xmlrpc_fastfiz_client_test.cpp)
target_include_directories(ghostball_xmlrpc_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ghostball_xmlrpc_tests PRIVATE ghostball_server ghostball_http ghostball_xmlrpc_c_client
  ghostball_child_process Catch2::Catch2 ghostball_warnings)
target_compile_definitions(ghostball_xmlrpc_tests PRIVATE
  GHOSTBALL_SERVER_EXE="$<TARGET_FILE:ghostball-server>"
  GHOSTBALL_AGENT_EXE="$<TARGET_FILE:ghostball-agent>")
add_dependencies(ghostball_xmlrpc_tests ghostball-server ghostball-agent)
catch_discover_tests(ghostball_xmlrpc_tests)

# The hostile suite (issue 15): attacks on an in-process server over loopback (register bursts,
# idle sockets, slowloris, wrong-password XML-RPC floods, non-reading pipeliners, big
# tournaments) and its faults (a full disk on a real tmpfs, a read-only database).
add_executable(ghostball_hostile_tests main.cpp server_hostile_test.cpp http_hostile_test.cpp
  server_faults_test.cpp)
target_include_directories(ghostball_hostile_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ghostball_hostile_tests PRIVATE ghostball_server ghostball_http
  ghostball_xmlrpc_server ghostball_bot ghostball_child_process Catch2::Catch2 ghostball_warnings)
target_compile_definitions(ghostball_hostile_tests PRIVATE
  GHOSTBALL_SERVER_EXE="$<TARGET_FILE:ghostball-server>")
add_dependencies(ghostball_hostile_tests ghostball-server)
catch_discover_tests(ghostball_hostile_tests PROPERTIES LABELS hostile)

# catch_discover_tests splits a test name at ';' and Catch reads a leading '-' as a flag: such a
# test becomes ctest entries that match no test case and "pass" without running anything.
# (Catch 2's --list-test-names-only exits with the number of tests listed.)
foreach(binary ghostball_tests ghostball_server_tests ghostball_xmlrpc_tests ghostball_hostile_tests)
  add_test(NAME ${binary}_names_are_ctest_safe COMMAND sh -c
    "$<TARGET_FILE:${binary}> --list-test-names-only > ${binary}.names; test -s ${binary}.names && ! grep -nE ';|^-' ${binary}.names"
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endforeach()

# Pinned behaviour (issue 13): the bench physics signature and a hash of jpool's decisions, each
# pinned once in tests/pinned/values.cmake. The planner's hash is asserted at 1 and at 4 planning
# threads (a fixed sample budget and no deadline: independent of the machine's speed).
include(${CMAKE_CURRENT_SOURCE_DIR}/pinned/values.cmake)
set(pinned_check ${CMAKE_CURRENT_SOURCE_DIR}/pinned/check_signature.cmake)
set(fixtures_dir ${GHOSTBALL_ROOT}/../shared/fixtures/fastfiz)
add_test(NAME "pinned: bench physics signature"
  COMMAND ${CMAKE_COMMAND} -DEXPECTED=${GHOSTBALL_PINNED_BENCH_PHYSICS}
    "-DCOMMAND=$<TARGET_FILE:ghostball>;bench;physics;--repeats;1;--fixtures;${fixtures_dir}/physics.json;--oracle;${fixtures_dir}/oracle-finals.txt.gz"
    -P ${pinned_check})
foreach(threads 1 4)
  add_test(NAME "pinned: jpool decisions on the run-out positions, ${threads} threads"
    COMMAND ${CMAKE_COMMAND} -DEXPECTED=${GHOSTBALL_PINNED_PLANNER_DECISIONS}
      "-DCOMMAND=$<TARGET_FILE:ghostball>;bench;planner;--positions;${GHOSTBALL_ROOT}/tests/data/runout_positions.txt;--noise;1;--seed;1;--threads;${threads}"
      -P ${pinned_check})
endforeach()
set_tests_properties("pinned: bench physics signature"
  "pinned: jpool decisions on the run-out positions, 1 threads"
  "pinned: jpool decisions on the run-out positions, 4 threads" PROPERTIES LABELS pinned TIMEOUT 600)

# The XML-RPC agent builds its player with the player options (--params, --threads) like the
# JSON one: a parameter file that does not load is an error (exit 2) before anything connects.
# (It used to be ignored: the agent then polled the URL for ever with the default parameters.)
add_test(NAME "ghostball-agent --xmlrpc refuses a bad --params file before connecting"
  COMMAND sh -c "$<TARGET_FILE:ghostball-agent> --xmlrpc http://127.0.0.1:9/api.pl --name x --password y --player jpool --params /nonexistent/params.json; test $? -eq 2")
set_tests_properties("ghostball-agent --xmlrpc refuses a bad --params file before connecting"
  PROPERTIES TIMEOUT 30)
