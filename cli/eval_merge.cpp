// `ghostball eval merge` (issue 18): the shards of one run back into the unsharded run's result.
// Each shard's JSON carries its games' tallies ("per_game"); merging checks that the shards are
// of one run and complete, puts the tallies back in game order and summarises them with the
// commands' own summaries, so the figures are the unsharded run's by construction.
#include <algorithm>
#include <set>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "cli/eval.h"
#include "cli/eval_report.h"

namespace ghostball::cli {

using nlohmann::json;
using namespace report;

EvalOutput mergeEvalJson(const std::vector<std::string>& shard_json) {
  if (shard_json.empty()) throw std::invalid_argument("eval merge: no shards given");
  std::vector<json> shards;
  for (std::size_t k = 0; k < shard_json.size(); ++k) {
    try {
      shards.push_back(json::parse(shard_json[k]));
    } catch (const json::exception& e) {
      throw std::invalid_argument("eval merge: shard " + std::to_string(k + 1) + " is not JSON (" +
                                  e.what() + ")");
    }
    if (!shards.back().contains("per_game") || !shards.back().contains("shard")) {
      throw std::invalid_argument("eval merge: shard " + std::to_string(k + 1) +
                                  " has no per_game/shard (not an eval offbreak, success, match "
                                  "or runout --json)");
    }
  }
  const json& first = shards.front();
  const std::string command = first.at("command").get<std::string>();
  std::set<int> shard_indices;
  int shard_count = 0;
  std::vector<GameTally> games;
  double seconds = 0.0;
  for (const json& s : shards) {
    if (s.at("command") != first.at("command") || s.at("options") != first.at("options")) {
      throw std::invalid_argument("eval merge: the shards are of different runs (" + command + " " +
                                  first.at("options").dump() + " vs " +
                                  s.at("command").get<std::string>() + " " +
                                  s.at("options").dump() + ")");
    }
    const Shard shard = parseShard(s.at("shard").get<std::string>());
    if (shard_count != 0 && shard.count != shard_count) {
      throw std::invalid_argument("eval merge: shards of /" + std::to_string(shard_count) +
                                  " and /" + std::to_string(shard.count) + " mixed");
    }
    shard_count = shard.count;
    if (!shard_indices.insert(shard.index).second) {
      throw std::invalid_argument("eval merge: shard " + s.at("shard").get<std::string>() +
                                  " given twice");
    }
    for (const json& g : s.at("per_game")) games.push_back(tallyFromJson(g));
    seconds += s.at("seconds").get<double>();
  }
  if (static_cast<int>(shard_indices.size()) != shard_count) {
    std::string missing;
    for (int k = 0; k < shard_count; ++k) {
      if (shard_indices.count(k) == 0) {
        missing.append(" ")
            .append(std::to_string(k))
            .append("/")
            .append(std::to_string(shard_count));
      }
    }
    throw std::invalid_argument("eval merge: shards missing:" + missing);
  }
  std::sort(games.begin(), games.end(),
            [](const GameTally& a, const GameTally& b) { return a.index < b.index; });
  EvalOptions o = optionsFromJson(first.at("options"));
  for (std::size_t i = 0; i < games.size(); ++i) {
    if (games[i].index != static_cast<int>(i)) {
      throw std::invalid_argument("eval merge: game " + std::to_string(i) +
                                  " is missing or repeated in the shards");
    }
  }
  if (static_cast<int>(games.size()) != o.games) {
    throw std::invalid_argument("eval merge: " + std::to_string(games.size()) +
                                " games, the run has " + std::to_string(o.games));
  }
  o.jobs = shard_count;  // the table's "jobs": the shards that played the games
  EvalOutput out;
  std::ostringstream table;
  if (command == "offbreak" || command == "success") {
    OffBreakResult r = summarizeOffBreak(std::move(games));
    r.seconds = seconds;
    if (command == "offbreak") {
      printOffBreak(table, o, r);
    } else {
      printSuccess(table, o, r);
    }
    out.json = offBreakJson(o, r, command == "offbreak" ? "offbreak" : "success");
    out.lost_positions = r.lost_positions;
  } else if (command == "match") {
    const json& players = first.at("players");
    MatchResult r = summarizeMatch(players.at(0).at("name").get<std::string>(),
                                   players.at(1).at("name").get<std::string>(), std::move(games));
    r.seconds = seconds;
    printMatch(table, o, r);
    out.json = matchJson(o, r);
  } else if (command == "runout") {
    RunoutResult r = summarizeRunout(std::move(games));
    r.seconds = seconds;
    printRunout(table, o, r);
    out.json = runoutJson(o, r);
    out.lost_positions = r.lost_positions;
  } else {
    throw std::invalid_argument("eval merge: cannot merge '" + command + "'");
  }
  out.table = table.str();
  return out;
}

}  // namespace ghostball::cli
