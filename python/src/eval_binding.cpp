// `ghostball eval` from Python (issue 18): the CLI's own parser and eval code run in process, so
// a Dask task, the tuner and the SPRT play exactly the games the command line would, and merge
// shards with the CLI's merge.
#include <pybind11/stl.h>

#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "agent/planner/params.h"
#include "bindings.h"
#include "cli/eval_cli.h"

namespace ghostball::python {

namespace {

py::dict outputDict(const cli::EvalOutput& out) {
  py::dict d;
  d["table"] = out.table;
  d["json"] = out.json;
  d["lost_positions"] = out.lost_positions;
  return d;
}

}  // namespace

void bindEval(py::module_& m) {
  m.def(
      "eval_command",
      [](const std::vector<std::string>& args, const cli::EvalFiles& files) {
        CLI::App app("ghostball");
        const auto cli = cli::addEvalCommands(app);
        std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 pops from the back
        try {
          app.parse(reversed);
        } catch (const CLI::ParseError& e) {
          throw py::value_error("ghostball " + [&] {
            std::string joined;
            for (const std::string& a : args) joined += (joined.empty() ? "" : " ") + a;
            return joined;
          }() + ": " + e.what());
        }
        std::optional<cli::EvalOutput> out;
        try {
          py::gil_scoped_release release;  // taken back as the scope unwinds, before the catch
          out = cli::evalOutput(*cli, files);
        } catch (const std::invalid_argument& e) {
          throw py::value_error(e.what());
        }
        if (!out) {
          throw py::value_error(
              "eval_command: one of eval offbreak, success, match, runout, merge");
        }
        return outputDict(*out);
      },
      py::arg("args"), py::arg("files") = cli::EvalFiles{},
      "Runs `ghostball ARGS…` (eval offbreak | success | match | runout | merge) in process and "
      "returns {'table', 'json', 'lost_positions'} as text instead of printing and writing them. "
      "`files`: file contents by the path ARGS name them (--params, --params-b, --positions), "
      "used instead of the disk.");
  m.def(
      "eval_merge",
      [](const std::vector<std::string>& shard_json) {
        try {
          return outputDict(cli::mergeEvalJson(shard_json));
        } catch (const std::invalid_argument& e) {
          throw py::value_error(e.what());
        }
      },
      py::arg("shard_json"),
      "`ghostball eval merge` of the shards' JSON texts: {'table', 'json', 'lost_positions'}.");
  m.def(
      "default_params_json",
      [] { return agent::planner::paramsToJson(agent::planner::PlannerParams{}).dump(2); },
      "jpool's built-in parameters (agent/planner's PlannerParams) as params-file JSON.");
}

}  // namespace ghostball::python
