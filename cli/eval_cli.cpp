#include "cli/eval_cli.h"

#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>
#include <stdexcept>

#include "agent/player.h"
#include "cli/eval.h"
#include "cli/eval_break.h"
#include "rules/game_codec.h"
#include "rules/names.h"

namespace ghostball::cli {

struct EvalCli {
  CLI::App* eval = nullptr;
  CLI::App* offbreak = nullptr;
  CLI::App* success = nullptr;
  CLI::App* match = nullptr;
  CLI::App* runout = nullptr;
  CLI::App* positions = nullptr;
  CLI::App* break_search = nullptr;
  CLI::App* merge = nullptr;
  EvalOptions offbreak_o, success_o, match_o, runout_o;
  std::string offbreak_shard = "0/1", success_shard = "0/1", match_shard = "0/1",
              runout_shard = "0/1";
  std::vector<std::string> merge_files;
  std::string merge_json, merge_lost_positions;
  std::string match_a = "greedy", match_b = "random";
  std::string runout_file;
  int positions_count = 100;
  std::uint64_t positions_seed = 1;
  std::string positions_game = "eight";
  BreakSearchCliOptions break_o;
};

namespace {

void writeText(const std::string& path, const std::string& text) {
  if (path.empty()) return;
  std::ofstream out(path);
  out << text;
  if (!out.flush()) throw std::runtime_error("cannot write " + path);
}

void writeJson(const std::string& path, const std::string& text) {
  writeText(path, text + "\n");
}

// The flags every eval command shares. `with_player`: --player/--params/--threads (match names
// its two players instead and shares --params/--threads).
// --game eight|nine, the one spelling of rules/names.h.
CLI::Option* gameFlag(CLI::App* c, std::string& game) {
  return c->add_option("--game", game, "eight | nine")
      ->check(CLI::IsMember({std::string(rules::gameTypeName(rules::GameType::kEightBall)),
                             std::string(rules::gameTypeName(rules::GameType::kNineBall))}))
      ->capture_default_str();
}

void commonFlags(CLI::App* c, EvalOptions& o, std::string& shard, bool with_games,
                 bool with_player) {
  gameFlag(c, o.game);
  c->add_option("--shard", shard,
                "K/N: play games K, K+N, ... of the run, each seeded as in the full run (merge "
                "the shards' --json with `eval merge`)")
      ->check([](const std::string& v) {
        try {
          parseShard(v);
        } catch (const std::invalid_argument& e) {
          return std::string(e.what());
        }
        return std::string();
      })
      ->capture_default_str();
  if (with_games) {
    c->add_option("--games", o.games, "Games to play")
        ->check(CLI::Range(1, 1000000))
        ->capture_default_str();
  }
  c->add_option("--noise", o.noise, "Noise as a multiple of E_FastFiz (0: none)")
      ->check(CLI::Range(0.0, 100.0))
      ->capture_default_str();
  c->add_option("--seed", o.seed, "Seed: game i is seeded from (seed, i)")->capture_default_str();
  c->add_option("--jobs", o.jobs, "Games in parallel (0: the hardware threads)")
      ->check(CLI::Range(0, 1024))
      ->capture_default_str();
  if (with_player) {
    c->add_option("--player", o.player, "The player measured (agent::makePlayer name)")
        ->capture_default_str();
  }
  c->add_option("--params", o.params_file, "The players' parameter file (JSON)");
  c->add_option("--threads", o.threads, "Planning threads per player")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  c->add_option("--ruleset", o.ruleset, "fastfiz | bca")
      ->check(CLI::IsMember({"fastfiz", "bca"}))
      ->capture_default_str();
  c->add_option("--clock", o.clock, "Seconds per player per game (0: no limit)")
      ->check(CLI::Range(0.0, 1e6))
      ->capture_default_str();
  c->add_option("--json", o.json, "Also write the results as JSON here");
  if (with_player) {
    c->add_option("--lost-positions", o.lost_positions,
                  "Also write the positions of the player's lost shot turns here (a positions "
                  "file: the state of each lost shot and of the shot before it)");
  }
  c->add_flag("--no-progress{false}", o.progress, "No progress bar on stderr");
}

}  // namespace

std::shared_ptr<EvalCli> addEvalCommands(CLI::App& app) {
  auto cli = std::make_shared<EvalCli>();
  EvalCli& c = *cli;
  c.eval = app.add_subcommand("eval", "Measure a player in process (games in parallel)");
  c.eval->require_subcommand(1);

  c.offbreak = c.eval->add_subcommand(
      "offbreak", "Wins off the break against the conceder (thesis 5.1), why the others were lost");
  commonFlags(c.offbreak, c.offbreak_o, c.offbreak_shard, true, true);

  c.success =
      c.eval->add_subcommand("success", "Shot success rate and average streak length (thesis 5.2)");
  commonFlags(c.success, c.success_o, c.success_shard, true, true);
  c.success->add_option("--opponent", c.success_o.opponent, "Who answers (the thesis: conceder)")
      ->capture_default_str();

  c.match = c.eval->add_subcommand("match", "Head-to-head between two players, breaks alternating");
  c.match_o.games = 100;
  commonFlags(c.match, c.match_o, c.match_shard, true, false);
  c.match->add_option("A", c.match_a, "First player (breaks game 1)")->required();
  c.match->add_option("B", c.match_b, "Second player")->required();
  c.match->add_option("--params-b", c.match_o.params_b_file,
                      "B's parameter file (JSON; default: --params, shared)");
  c.match->add_flag("--paired", c.match_o.paired,
                    "Games 2k and 2k+1 on one seed (the same rack), A breaking the first, B the "
                    "second");

  c.runout = c.eval->add_subcommand(
      "runout", "Play each position of a file until the turn is lost: run-outs, balls pocketed");
  commonFlags(c.runout, c.runout_o, c.runout_shard, false, true);
  c.runout->add_option("--positions", c.runout_file, "One FastFiz GameState string per line")
      ->required();

  c.positions = c.eval->add_subcommand(
      "positions", "Write mid-game positions with a shot required, one GameState per line");
  c.positions->add_option("--count", c.positions_count, "Positions")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  c.positions->add_option("--seed", c.positions_seed, "Seed")->capture_default_str();
  gameFlag(c.positions, c.positions_game);

  c.merge = c.eval->add_subcommand(
      "merge", "Combine the --json of the shards of one run into the unsharded run's result");
  c.merge->add_option("SHARDS", c.merge_files, "The shards' JSON files (every K/N once)")
      ->required()
      ->check(CLI::ExistingFile);
  c.merge->add_option("--json", c.merge_json, "Write the merged results as JSON here");
  c.merge->add_option("--lost-positions", c.merge_lost_positions,
                      "Write the merged lost positions here (offbreak, success, runout)");

  BreakSearchCliOptions& b = c.break_o;
  c.break_search = app.add_subcommand(
      "break-search", "Particle-swarm search for the break; success with a 95% CI on fresh racks");
  c.break_search->add_option("--noise", b.noise, "Noise as a multiple of E_FastFiz (0: none)")
      ->check(CLI::Range(0.0, 100.0))
      ->capture_default_str();
  c.break_search->add_option("--seed", b.search.seed, "Seed")->capture_default_str();
  gameFlag(c.break_search, b.game);
  c.break_search
      ->add_option("--open-weight", b.search.open_weight,
                   "Objective weight of the balls left out of a cluster after the break")
      ->check(CLI::Range(0.0, 100.0))
      ->capture_default_str();
  c.break_search->add_flag("--keep-turn", b.search.keep_turn,
                           "8-ball: score the turn kept (a ball down or four rails) in place of "
                           "success, the shot left and the open balls over kept breaks");
  c.break_search
      ->add_option("--pocket-weight", b.search.pocket_weight,
                   "With --keep-turn: objective weight of the breaks that also drop a ball")
      ->check(CLI::Range(0.0, 100.0))
      ->capture_default_str();
  c.break_search->add_option("--particles", b.search.particles, "Swarm size")
      ->check(CLI::Range(2, 10000))
      ->capture_default_str();
  c.break_search->add_option("--iterations", b.search.iterations, "Swarm iterations")
      ->check(CLI::Range(0, 100000))
      ->capture_default_str();
  c.break_search->add_option("--samples", b.search.samples, "Racks x noise draws per evaluation")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  c.break_search->add_option("--validation", b.search.validation, "Fresh samples for the result")
      ->check(CLI::Range(1, 10000000))
      ->capture_default_str();
  c.break_search->add_option("--ruleset", b.ruleset, "fastfiz | bca")
      ->check(CLI::IsMember({"fastfiz", "bca"}))
      ->capture_default_str();
  c.break_search->add_option("--json", b.json, "Also write the results as JSON here");
  return cli;
}

namespace {

std::string readText(const std::string& path, const EvalFiles& files) {
  if (const auto it = files.find(path); it != files.end()) return it->second;
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The command's options with its shard and the texts the caller handed over in `files`.
EvalOptions withShard(EvalOptions o, const std::string& shard, const EvalFiles& files) {
  o.shard = parseShard(shard);
  if (const auto it = files.find(o.params_file); !o.params_file.empty() && it != files.end())
    o.params_text = it->second;
  if (const auto it = files.find(o.params_b_file); !o.params_b_file.empty() && it != files.end())
    o.params_b_text = it->second;
  return o;
}

}  // namespace

std::optional<EvalOutput> evalOutput(const EvalCli& c, const EvalFiles& files) {
  if (!*c.eval) return std::nullopt;
  EvalOutput out;
  std::ostringstream table;
  if (*c.offbreak) {
    const EvalOptions o = withShard(c.offbreak_o, c.offbreak_shard, files);
    const OffBreakResult r = evalOffBreak(o);
    printOffBreak(table, o, r);
    out.json = offBreakJson(o, r, "offbreak");
    out.lost_positions = r.lost_positions;
  } else if (*c.success) {
    const EvalOptions o = withShard(c.success_o, c.success_shard, files);
    const OffBreakResult r = evalSuccess(o);
    printSuccess(table, o, r);
    out.json = offBreakJson(o, r, "success");
    out.lost_positions = r.lost_positions;
  } else if (*c.match) {
    const EvalOptions o = withShard(c.match_o, c.match_shard, files);
    const MatchResult r = evalMatch(o, c.match_a, c.match_b);
    printMatch(table, o, r);
    out.json = matchJson(o, r);
  } else if (*c.runout) {
    EvalOptions o = withShard(c.runout_o, c.runout_shard, files);
    const auto given = files.find(c.runout_file);
    const std::vector<rules::GameState> positions =
        given != files.end() ? parsePositions(given->second, c.runout_file)
                             : readPositionsFile(c.runout_file);
    const rules::GameType game = evalGameType(o);
    for (std::size_t i = 0; i < positions.size(); ++i) {
      if (positions[i].game_type != game) {
        throw std::invalid_argument(
            c.runout_file + ": position " + std::to_string(i + 1) + " is a game of " +
            std::string(rules::gameTypeName(positions[i].game_type)) + ", not of --game " + o.game);
      }
    }
    o.games = static_cast<int>(positions.size());  // the run's games, for the JSON and merging
    const RunoutResult r = evalRunout(o, positions);
    printRunout(table, o, r);
    out.json = runoutJson(o, r);
    out.lost_positions = r.lost_positions;
  } else if (*c.merge) {
    std::vector<std::string> texts;
    for (const std::string& f : c.merge_files) texts.push_back(readText(f, files));
    return mergeEvalJson(texts);
  } else {
    return std::nullopt;
  }
  out.table = table.str();
  return out;
}

std::optional<int> runEvalCli(const EvalCli& c) {
  if (*c.break_search) return runBreakSearch(c.break_o);
  if (!*c.eval) return std::nullopt;
  if (*c.positions) {
    const rules::GameType game = *rules::gameTypeFromName(c.positions_game);
    const bool nine = game == rules::GameType::kNineBall;
    std::cout << "# " << c.positions_count << " mid-game " << (nine ? "9-ball" : "8-ball")
              << " positions with a shot required: "
              << "ghostball eval positions --count " << c.positions_count << " --seed "
              << c.positions_seed << (nine ? " --game nine" : "") << "\n";
    for (const rules::GameState& s : generatePositions(c.positions_count, c.positions_seed, game)) {
      std::cout << rules::formatGameState(s) << "\n";
    }
    return 0;
  }
  const std::optional<EvalOutput> out = evalOutput(c, {});
  if (!out) return std::nullopt;
  const EvalOptions* chosen = *c.offbreak  ? &c.offbreak_o
                              : *c.success ? &c.success_o
                              : *c.match   ? &c.match_o
                              : *c.runout  ? &c.runout_o
                                           : nullptr;
  std::cout << out->table;
  writeJson(chosen ? chosen->json : c.merge_json, out->json);
  writeText(chosen ? chosen->lost_positions : c.merge_lost_positions, out->lost_positions);
  return 0;
}

}  // namespace ghostball::cli
