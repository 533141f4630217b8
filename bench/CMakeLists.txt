# Benchmarks and calibration programs: they measure or fit, nothing in the product runs them.

# Candidate generation (issue 5): median time per seeded random position.
add_executable(shots_bench shots_bench.cpp)
target_link_libraries(shots_bench PRIVATE ghostball_agent ghostball_warnings)

# The pixelwise rating of a 1 cm grid and the shape zones.
add_executable(position_bench position_bench.cpp)
target_link_libraries(position_bench PRIVATE ghostball_agent ghostball_warnings)

# Inverse-physics round trips (issue 8 item 1): per inverse, the fraction re-simulating to within
# 1 mm of the target and the median time per call.
add_executable(inverse_bench inverse_bench.cpp)
target_link_libraries(inverse_bench PRIVATE ghostball_round_trip ghostball_warnings)

# Fits the shape zones' rating scale (aim_sigma_deg) to simulated direct shots under noise.
add_executable(rating_calibration rating_calibration.cpp)
target_link_libraries(rating_calibration PRIVATE ghostball_agent ghostball_warnings)

# Measures the noisy halting points' sideways spread along the cue path (crossing rhombi).
add_executable(crossing_calibration crossing_calibration.cpp)
target_link_libraries(crossing_calibration PRIVATE ghostball_agent ghostball_warnings)

# Loopback round trips on the protocol layer; the payload is a real racked state.
add_executable(protocol_bench protocol_bench.cpp)
target_link_libraries(protocol_bench PRIVATE ghostball_protocol ghostball_rules ghostball_warnings)

# The reference server under load: 64 concurrent random-vs-random games, and the round trip.
add_executable(server_bench server_bench.cpp)
target_link_libraries(server_bench PRIVATE ghostball_bot ghostball_warnings)

# The bar of issue 15: a legitimate 5-game match alone and under each flood (bad registers,
# XML-RPC wrong passwords, idle sockets, slowloris, a big tournament, non-reading pipeliners).
add_executable(flood_bench flood_bench.cpp)
target_include_directories(flood_bench PRIVATE ${GHOSTBALL_ROOT}/tests)
target_link_libraries(flood_bench PRIVATE ghostball_server ghostball_http ghostball_xmlrpc_server
  ghostball_bot ghostball_warnings)
