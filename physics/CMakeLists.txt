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

# Speed without changing a bit (issue 13). Both keep every IEEE operation and its order (and FP
# contraction stays off, the ISO default): -fno-math-errno lets sqrt be one instruction (no
# branch to libm to set errno, which nothing here reads); link-time optimisation inlines across
# the physics sources (advance and the friction directions into the event loop, the root scan
# into predictPair). Every executable linking the library gets it through GCC's linker plugin.
# Release builds with GCC only: the clang fuzz build and the sanitizer builds stay as they were.
# Not with an -m option that gives FMA instructions (-march=x86-64-v3, native, ...): GCC 12's
# link-time optimiser then contracts a·b + c into FMAs despite -ffp-contract=off, which changes
# bits (measured: every bench signature differs); the baseline x86-64 ISA has no FMA to use.
target_compile_options(ghostball_physics PRIVATE -fno-math-errno)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND NOT GHOSTBALL_FUZZ AND NOT GHOSTBALL_SANITIZE
   AND NOT "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_RELEASE}" MATCHES "-m(arch|fma|avx)")
  include(CheckIPOSupported)
  check_ipo_supported(RESULT ghostball_physics_ipo LANGUAGES CXX)
  if(ghostball_physics_ipo)
    set_target_properties(ghostball_physics PROPERTIES INTERPROCEDURAL_OPTIMIZATION_RELEASE ON)
    # Identical-code folding would merge advanceInEventLoop into advance (motion.h), which has
    # callers outside the library and so is not inlined into the event loop.
    target_compile_options(ghostball_physics PRIVATE -fno-ipa-icf)
  endif()
endif()
