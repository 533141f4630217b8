// The command-line wiring of `ghostball eval …` and `ghostball break-search` (CLI11), kept out of
// main.cpp: main adds the commands and asks runEvalCli whether one of them was chosen.
#pragma once

#include <CLI/CLI.hpp>

#include <map>
#include <memory>
#include <optional>
#include <string>

#include "cli/eval.h"

namespace ghostball::cli {

struct EvalCli;  // the parsed options, filled by CLI11

// Registers `eval` (offbreak, success, match, runout, positions) and `break-search` on `app`.
std::shared_ptr<EvalCli> addEvalCommands(CLI::App& app);
// After parsing: the exit status of the chosen eval or break-search command, or nullopt when
// another command was chosen.
std::optional<int> runEvalCli(const EvalCli& cli);

// Files by the path the command line names them (--params, --params-b, --positions, merge's
// shards), read from here before the disk: a Dask worker gets the driver's files this way.
using EvalFiles = std::map<std::string, std::string>;
// The table, JSON and lost positions of the chosen offbreak, success, match, runout or merge
// command, computed without printing or writing anything; nullopt for another command. The one
// path of the CLI and of the Python package's eval_command.
std::optional<EvalOutput> evalOutput(const EvalCli& cli, const EvalFiles& files);

}  // namespace ghostball::cli
