# physics: the FastFiz-exact event simulator. Depends on nothing else in the project.
add_library(ghostball_physics
  ball.cpp
  collisions.cpp
  cue_strike.cpp
  events.cpp
  motion.cpp
  noise.cpp
  preconditions.cpp
  quartic.cpp
  rack.cpp
  replay.cpp
  rng.cpp
  simulator.cpp
  table.cpp
  table_codec.cpp
  table_state.cpp
)
ghostball_headers(ghostball_physics HEADERS physics/constants.h physics/seed_mix.h
  physics/shot_params.h physics/vec.h)
target_link_libraries(ghostball_physics PUBLIC GSL::gsl PRIVATE ghostball_warnings)
