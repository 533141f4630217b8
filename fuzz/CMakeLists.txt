# libFuzzer targets for every parser (physics/table_codec, physics/noise, rules/game_codec, and
# the XML-RPC API of protocol/xmlrpc).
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
  ghostball_headers(${t} HEADERS fuzz/fuzz_common.h)
  target_link_libraries(${t} PRIVATE ghostball_rules ghostball_physics ghostball_warnings)
  target_link_options(${t} PRIVATE -fsanitize=fuzzer)
endforeach()

# FastFiz's XML-RPC bodies (protocol/xmlrpc/xmlrpc_api) through Debian's xmlrpc-c.
add_executable(fuzz_xmlrpc fuzz_xmlrpc.cpp)
ghostball_headers(fuzz_xmlrpc HEADERS fuzz/fuzz_common.h)
target_link_libraries(fuzz_xmlrpc PRIVATE ghostball_xmlrpc ghostball_xmlrpc_c ghostball_rules
  ghostball_warnings)
target_link_options(fuzz_xmlrpc PRIVATE -fsanitize=fuzzer)
