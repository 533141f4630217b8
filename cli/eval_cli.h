// The command-line wiring of `ghostball eval …` and `ghostball break-search` (CLI11), kept out of
// main.cpp: main adds the commands and asks runEvalCli whether one of them was chosen.
#pragma once

#include <CLI/CLI.hpp>

#include <memory>
#include <optional>

namespace ghostball::cli {

struct EvalCli;  // the parsed options, filled by CLI11

// Registers `eval` (offbreak, success, match, runout, positions) and `break-search` on `app`.
std::shared_ptr<EvalCli> addEvalCommands(CLI::App& app);
// After parsing: the exit status of the chosen eval or break-search command, or nullopt when
// another command was chosen.
std::optional<int> runEvalCli(const EvalCli& cli);

}  // namespace ghostball::cli
