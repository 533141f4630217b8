# cli: the `ghostball` tools executable, over a small library the tests use too.
# `ghostball eval` and `break-search` (issue 8), their command line and the shards' merge
# (issue 18): a library of its own, because the Python package builds it again (position-
# independent) so that its Dask workers run the very code of the CLI.
add_library(ghostball_eval eval_runner.cpp eval_report.cpp eval_offbreak.cpp eval_match.cpp
  eval_runout.cpp eval_positions.cpp eval_break.cpp eval_merge.cpp eval_cli.cpp)
ghostball_headers(ghostball_eval HEADERS cli/eval.h)
target_link_libraries(ghostball_eval PUBLIC ghostball_physics ghostball_rules ghostball_agent
  nlohmann_json::nlohmann_json CLI11::CLI11
  PRIVATE ghostball_warnings)

add_library(ghostball_tools json_io.cpp conform.cpp conform_rules.cpp conform_codec.cpp oracle.cpp bench.cpp bench_planner.cpp
  analyze.cpp plan.cpp table_svg.cpp two_shot.cpp)
ghostball_headers(ghostball_tools HEADERS cli/fnv1a.h)
target_link_libraries(ghostball_tools PUBLIC ghostball_physics ghostball_rules ghostball_agent
  ghostball_eval nlohmann_json::nlohmann_json
  PRIVATE ZLIB::ZLIB ghostball_warnings)

# `ghostball render` (issue 6): SVG pictures of positions and recorded shots; it re-simulates
# shots with rules::replayShot and reads the records file (ghostball_records, no server). Its SVG writer
# (table_svg.cpp) is in ghostball_tools, where `ghostball analyze` draws with it too.
add_library(ghostball_render render.cpp)
ghostball_headers(ghostball_render)
target_link_libraries(ghostball_render PUBLIC ghostball_tools ghostball_records CLI11::CLI11
  PRIVATE ghostball_warnings)

# The one child-process helper (posix_spawn): `ghostball match` and the tests that drive the
# executables.
add_library(ghostball_child_process child_process.cpp)
ghostball_headers(ghostball_child_process)
target_link_libraries(ghostball_child_process PRIVATE ghostball_warnings)

add_executable(ghostball main.cpp match.cpp selfplay.cpp)
ghostball_headers(ghostball)
target_link_libraries(ghostball PRIVATE ghostball_tools ghostball_render ghostball_agent
  ghostball_protocol ghostball_child_process CLI11::CLI11 ghostball_warnings)
# `ghostball match` runs the ghostball-server and ghostball-agent executables of the same build
# tree (found relative to its own path), which the default build target builds.
