# agent: players and the agent executable (issue 4; the planner of issues 5 and 8 joins here).
#
# ghostball_agent: the players (conceder, random, greedy) and the in-process game loop. Pure
#   computation on rules/ and physics/: nothing in it knows about sockets.
# ghostball_agent_client (client/): the Boost.Asio client that carries a player's decisions
#   over the protocol; and the `ghostball-agent` executable.
add_library(ghostball_agent
  player.cpp
  random_player.cpp
  greedy_player.cpp
  local_game.cpp
  shots/geometry.cpp
  shots/step_tree.cpp
  position/pocket_ways.cpp
  position/pixel_rating.cpp
  position/convex_polygon.cpp
  position/shape_zones.cpp
  position/cue_path.cpp
  position/crossing_zones.cpp
  break/stored_break.cpp
  break/break_search.cpp
  inverse/motion_inverse.cpp
  inverse/shot_inverse.cpp
  inverse/collision_inverse.cpp
  inverse/rail_inverse.cpp
  planner/params.cpp
  planner/worker_pool.cpp
  planner/rating.cpp
  planner/aiming.cpp
  planner/position_speed.cpp
  planner/safety.cpp
  planner/placement.cpp
  planner/selection.cpp
  planner/lookahead.cpp
  planner/time_budget.cpp
  planner/break_choice.cpp
  planner/jpool_player.cpp
)
ghostball_headers(ghostball_agent
  DIRS agent/shots agent/position agent/break agent/inverse agent/planner
  HEADERS agent/players.h agent/retry_policy.h)
find_package(Threads REQUIRED)
target_link_libraries(ghostball_agent PUBLIC ghostball_physics ghostball_rules
  nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE ghostball_warnings)

add_subdirectory(client)
