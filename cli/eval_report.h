// Formatting shared by the eval commands' tables and JSON (cli/eval_*.cpp only).
#pragma once

#include <chrono>
#include <string>

#include <nlohmann/json.hpp>

#include "cli/eval.h"

namespace ghostball::cli::report {

double secondsSince(std::chrono::steady_clock::time_point t0);
std::string pct(double x);                       // "43.5%"
std::string withCi(const agent::Proportion& p);  // "87 / 200  43.5%  [36.8%, 50.4%] 95% CI"
std::string timeLine(const TimeStats& t);        // median, p90, max in ms
std::string setting(const EvalOptions& o, int jobs_used);  // noise, seed, ruleset, clock, jobs
int jobsUsed(const EvalOptions& o, int count);
void addCauses(int (&to)[kLossCauses], const int (&from)[kLossCauses]);
void printCauses(std::ostream& os, const std::string& indent, const int (&c)[kLossCauses]);
nlohmann::json causesJson(const int (&c)[kLossCauses]);
nlohmann::json timeJson(const TimeStats& t);
nlohmann::json proportionJson(const agent::Proportion& p);
nlohmann::json optionsJson(const EvalOptions& o);
// The options optionsJson wrote (match's params_b and paired too); absent keys keep defaults.
EvalOptions optionsFromJson(const nlohmann::json& j);
// One game's tallies as JSON and back: everything the summaries read, so the figures of merged
// shards are computed from the very numbers the unsharded run would have used.
nlohmann::json tallyJson(const GameTally& g);
GameTally tallyFromJson(const nlohmann::json& j);
// "shard": "K/N" and "per_game": the games' tallies.
void addShardJson(nlohmann::json& j, const EvalOptions& o, const std::vector<GameTally>& games);

}  // namespace ghostball::cli::report
