# cli: the `ghostball` tools executable, over a small library the tests use too.
add_library(ghostball_tools json_io.cpp conform.cpp conform_rules.cpp conform_codec.cpp bench.cpp
  analyze.cpp plan.cpp)
target_include_directories(ghostball_tools PUBLIC ${GHOSTBALL_ROOT})
target_link_libraries(ghostball_tools PUBLIC ghostball_physics ghostball_rules ghostball_agent
  nlohmann_json::nlohmann_json
  PRIVATE ghostball_warnings)

add_executable(ghostball main.cpp match.cpp selfplay.cpp)
target_link_libraries(ghostball PRIVATE ghostball_tools ghostball_agent ghostball_protocol
  CLI11::CLI11 ghostball_warnings)
# `ghostball match` runs the ghostball-server and ghostball-agent executables of the same build
# tree (found relative to its own path), which the default build target builds.
