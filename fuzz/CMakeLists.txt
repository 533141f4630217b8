# libFuzzer targets for every parser (physics/table_codec, physics/noise, rules/game_codec).
# Configure a separate build with clang:
#   cmake -S . -B build/fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DGHOSTBALL_FUZZ=ON \
#     -DCMAKE_BUILD_TYPE=RelWithDebInfo
# and run scripts/fuzz.sh. Everything in that build is compiled with coverage instrumentation
# and ASan/UBSan (UBSan aborting), so a finding in the libraries is reported too.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "GHOSTBALL_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()

set(GHOSTBALL_FUZZ_TARGETS fuzz_table_state fuzz_game_state fuzz_noise fuzz_log)
foreach(t IN LISTS GHOSTBALL_FUZZ_TARGETS)
  add_executable(${t} ${t}.cpp)
  target_link_libraries(${t} PRIVATE ghostball_rules ghostball_physics ghostball_warnings)
  target_link_options(${t} PRIVATE -fsanitize=fuzzer)
endforeach()
