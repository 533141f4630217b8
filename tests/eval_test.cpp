// `ghostball eval` and the break search (issue 8 items 5-6): reproducibility whatever --jobs,
// the off-break loss accounting, shot success against the game loop's own counters, position
// files, the stored break and the command line's errors.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "agent/break/break_search.h"
#include "agent/break/stored_break.h"
#include "agent/local_game.h"
#include "agent/player.h"
#include "cli/eval.h"
#include "cli/eval_cli.h"
#include "process_support.h"
#include "rules/game.h"
#include "rules/game_codec.h"

namespace {

using namespace ghostball;

cli::EvalOptions quiet(const std::string& player, int games, int jobs) {
  cli::EvalOptions o;
  o.player = player;
  o.games = games;
  o.jobs = jobs;
  o.seed = 11;
  o.progress = false;
  return o;
}

using test_support::Run;
using test_support::run;
const std::string kCli = std::string(GHOSTBALL_CLI_BIN) + " ";

std::string readFile(const std::filesystem::path& p) {
  std::ifstream in(p);
  REQUIRE(in);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A file in the temp directory, removed when it goes out of scope (a failed REQUIRE included),
// so runs of the suite leave nothing behind.
class TempFile {
 public:
  TempFile(const std::string& name, const std::string& text)
      : path_(std::filesystem::temp_directory_path() /
              ("ghostball_eval_" + std::to_string(::getpid()) + "_" + name)) {
    std::ofstream(path_) << text;
  }
  TempFile(TempFile&& other) noexcept : path_(std::move(other.path_)) { other.path_.clear(); }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  TempFile& operator=(TempFile&&) = delete;
  ~TempFile() {
    std::error_code ec;
    if (!path_.empty()) std::filesystem::remove(path_, ec);
  }
  const std::filesystem::path& path() const { return path_; }
  std::string string() const { return path_.string(); }

 private:
  std::filesystem::path path_;
};

// A player that thinks longer than any clock the test gives it.
class SlowPlayer final : public agent::Player {
 public:
  std::string_view name() const override { return "slow"; }

 protected:
  rules::GameShot breakShot(const rules::GameState& s, const physics::Noise& n,
                            const agent::Clock& c) override {
    std::this_thread::sleep_for(std::chrono::milliseconds(120));
    return inner_->decide(s, n, c);
  }
  rules::GameShot shot(const rules::GameState& s, const physics::Noise& n,
                       const agent::Clock& c) override {
    return breakShot(s, n, c);
  }

 private:
  std::unique_ptr<agent::Player> inner_ = agent::makePlayer("greedy", 1);
};

// A GameState string with its two clocks (its third and fourth fields) blanked: the time left is
// measured (the wall time of the decisions before), the rest of the position is computed.
std::string withoutClocks(const std::string& state) {
  std::istringstream in(state);
  std::string out, field;
  for (int k = 0; in >> field; ++k) {
    if (k > 0) out.push_back(' ');
    if (k == 2 || k == 3) {
      out.push_back('T');
    } else {
      out.append(field);
    }
  }
  return out;
}

// A positions file with the clocks of its positions blanked.
std::string withoutClocksText(const std::string& text) {
  std::istringstream in(text);
  std::string out;
  for (std::string line; std::getline(in, line);) {
    out += (line.rfind('#', 0) == 0 ? line : withoutClocks(line)) + "\n";
  }
  return out;
}

// An eval JSON without what a run measures rather than computes: its wall time, its decision
// times (the summary's and each game's) and the clocks of the lost positions.
nlohmann::json computedPart(const std::string& text) {
  nlohmann::json j = nlohmann::json::parse(text);
  j.erase("seconds");
  j.erase("decision_time");
  if (j.contains("players")) {
    for (nlohmann::json& p : j["players"]) p.erase("decision_time");
  }
  for (nlohmann::json& g : j.at("per_game")) {
    for (nlohmann::json& side : g.at("sides")) {
      side.erase("think_s");
      for (nlohmann::json& p : side.at("lost_positions")) p[1] = withoutClocks(p[1]);
    }
  }
  return j;
}

}  // namespace

TEST_CASE("eval --shard: the merged shards are the unsharded run, game for game", "[eval]") {
  const std::string run_flags = "eval offbreak --player greedy --games 6 --seed 11 --no-progress";
  const TempFile full("full.json", "");
  REQUIRE(run(kCli + run_flags + " --json " + full.string()).status == 0);
  std::vector<TempFile> shards;
  std::string shard_args;
  for (int k = 0; k < 3; ++k) {
    shards.emplace_back("shard" + std::to_string(k) + ".json", "");
    const Run r = run(kCli + run_flags + " --shard " + std::to_string(k) + "/3 --json " +
                      shards.back().string());
    INFO(r.output);
    REQUIRE(r.status == 0);
    shard_args += " " + shards.back().string();
  }
  const TempFile merged("merged.json", "");
  const Run m = run(kCli + "eval merge" + shard_args + " --json " + merged.string());
  INFO(m.output);
  REQUIRE(m.status == 0);
  CHECK(m.output.find("6 games") != std::string::npos);
  const nlohmann::json want = computedPart(readFile(full.path()));
  CHECK(computedPart(readFile(merged.path())) == want);
  // Shard 1/3 played games 1 and 4, each exactly as the full run played it.
  const nlohmann::json one = computedPart(readFile(shards[1].path()));
  REQUIRE(one.at("per_game").size() == 2);
  CHECK(one["per_game"][0] == want["per_game"][1]);
  CHECK(one["per_game"][1] == want["per_game"][4]);
  CHECK(one["games"] == 2);
  CHECK(one["options"]["games"] == 6);
}

TEST_CASE("merged match and runout shards are the unsharded runs", "[eval]") {
  cli::EvalOptions o = quiet("", 6, 1);
  o.paired = true;
  std::vector<std::string> shards;
  for (int k = 0; k < 3; ++k) {
    o.shard = {k, 3};
    shards.push_back(cli::matchJson(o, cli::evalMatch(o, "greedy", "random")));
  }
  o.shard = {};
  const std::string full = cli::matchJson(o, cli::evalMatch(o, "greedy", "random"));
  // Out of order on purpose: the merge puts the games back in order.
  const cli::EvalOutput merged = cli::mergeEvalJson({shards[2], shards[0], shards[1]});
  CHECK(computedPart(merged.json) == computedPart(full));

  const std::vector<rules::GameState> all = cli::parsePositions(
      readFile(GHOSTBALL_TEST_DATA_DIR "/runout_positions.txt"), "runout_positions.txt");
  REQUIRE(all.size() >= 5);
  const std::vector<rules::GameState> some(all.begin(), all.begin() + 5);
  cli::EvalOptions r = quiet("greedy", 5, 1);
  std::vector<std::string> runouts;
  for (int k = 0; k < 2; ++k) {
    r.shard = {k, 2};
    runouts.push_back(cli::runoutJson(r, cli::evalRunout(r, some)));
  }
  r.shard = {};
  const cli::RunoutResult whole = cli::evalRunout(r, some);
  const cli::EvalOutput merged_runout = cli::mergeEvalJson(runouts);
  CHECK(computedPart(merged_runout.json) == computedPart(cli::runoutJson(r, whole)));
  CHECK(withoutClocksText(merged_runout.lost_positions) == withoutClocksText(whole.lost_positions));
}

TEST_CASE("eval merge refuses shards that are not one whole run", "[eval]") {
  cli::EvalOptions o = quiet("greedy", 4, 1);
  std::vector<std::string> shards;
  for (int k = 0; k < 2; ++k) {
    o.shard = {k, 2};
    shards.push_back(cli::offBreakJson(o, cli::evalOffBreak(o), "offbreak"));
  }
  o.seed = 12;
  const std::string other_seed = cli::offBreakJson(o, cli::evalOffBreak(o), "offbreak");
  const auto refused = [](const std::vector<std::string>& texts, const std::string& message) {
    try {
      cli::mergeEvalJson(texts);
    } catch (const std::invalid_argument& e) {
      INFO(e.what());
      CHECK(std::string(e.what()).find(message) != std::string::npos);
      return;
    }
    FAIL("merged: " << message);
  };
  refused({shards[0]}, "shards missing: 1/2");
  refused({shards[0], shards[0]}, "given twice");
  refused({shards[0], other_seed}, "different runs");
  CHECK_NOTHROW(cli::mergeEvalJson(shards));
  CHECK_THROWS_AS(cli::parseShard("3/3"), std::invalid_argument);
  CHECK_THROWS_AS(cli::parseShard("1"), std::invalid_argument);
  CHECK(cli::shardGames(7, cli::parseShard("1/3")) == std::vector<int>{1, 4});
}

TEST_CASE("match --paired plays each rack twice, each player breaking it once", "[eval]") {
  // greedy ignores its seed, so greedy against greedy on the same rack and noise stream is the
  // same game whoever of the two breaks: the pair's games are identical; unpaired they are not.
  cli::EvalOptions o = quiet("", 8, 2);
  o.paired = true;
  const nlohmann::json paired =
      computedPart(cli::matchJson(o, cli::evalMatch(o, "greedy", "greedy")))["per_game"];
  o.paired = false;
  const nlohmann::json unpaired =
      computedPart(cli::matchJson(o, cli::evalMatch(o, "greedy", "greedy")))["per_game"];
  int unpaired_differ = 0;
  for (std::size_t k = 0; k < 4; ++k) {
    nlohmann::json first = paired[2 * k], second = paired[2 * k + 1];
    first.erase("game");
    second.erase("game");
    CHECK(first == second);
    nlohmann::json u0 = unpaired[2 * k], u1 = unpaired[2 * k + 1];
    u0.erase("game");
    u1.erase("game");
    if (u0 != u1) ++unpaired_differ;
  }
  CHECK(unpaired_differ > 0);
}

TEST_CASE("eval results are identical for --jobs 1 and 2 with the same seed", "[eval]") {
  const cli::OffBreakResult a = cli::evalOffBreak(quiet("greedy", 12, 1));
  const cli::OffBreakResult b = cli::evalOffBreak(quiet("greedy", 12, 2));
  CHECK(a.wins.hits == b.wins.hits);
  for (int k = 0; k < cli::kTurnLossKinds; ++k) CHECK(a.losses[k] == b.losses[k]);
  CHECK(a.shots == b.shots);
  CHECK(a.kept == b.kept);
  CHECK(a.visits == b.visits);
  CHECK(a.shots > 12);  // the games were played, not skipped

  const cli::MatchResult m1 = cli::evalMatch(quiet("", 8, 1), "greedy", "random");
  const cli::MatchResult m2 = cli::evalMatch(quiet("", 8, 2), "greedy", "random");
  for (int s = 0; s < 2; ++s) {
    CHECK(m1.side[s].wins.hits == m2.side[s].wins.hits);
    CHECK(m1.side[s].shots == m2.side[s].shots);
    CHECK(m1.side[s].fouls == m2.side[s].fouls);
  }
  // A different seed plays different games.
  cli::EvalOptions other = quiet("greedy", 12, 2);
  other.seed = 12;
  CHECK(cli::evalOffBreak(other).shots != a.shots);
}

TEST_CASE("match counts 8-ball safeties and what the opponent's next shot made of them", "[eval]") {
  // greedy calls nothing when no straight-in shot drops (a safety); random almost never pots,
  // greedy often does, so the same safeties are answered by misses against random and by pots
  // against greedy.
  const auto potted_share = [](const cli::MatchSide& m) {
    const int answered = m.safeties_opponent_missed + m.safeties_opponent_potted;
    REQUIRE(answered > 0);
    return static_cast<double>(m.safeties_opponent_potted) / answered;
  };
  const cli::MatchResult vs_random = cli::evalMatch(quiet("", 12, 2), "greedy", "random");
  const cli::MatchResult vs_greedy = cli::evalMatch(quiet("", 12, 2), "greedy", "greedy");
  for (const cli::MatchResult* r : {&vs_random, &vs_greedy}) {
    const cli::MatchSide& g = r->side[0];
    CHECK(g.safeties > 0);
    // Every safety that passed the turn is answered, except at most one per game (the last).
    CHECK(g.safeties_opponent_missed + g.safeties_opponent_potted <= g.safeties);
    CHECK(g.safeties_opponent_missed + g.safeties_opponent_potted >= g.safeties - r->games);
    CHECK(g.safeties_in_won_games <= g.safeties);
  }
  CHECK(potted_share(vs_random.side[0]) < 0.1);
  CHECK(potted_share(vs_greedy.side[0]) > potted_share(vs_random.side[0]));
  // 9-ball calls nothing on any shot: no shot of it is counted a safety.
  cli::EvalOptions nine = quiet("", 6, 2);
  nine.game = "nine";
  CHECK(cli::evalMatch(nine, "greedy", "random").side[0].safeties == 0);
}

TEST_CASE("offbreak with the conceder as breaker: no wins, every game lost by concession",
          "[eval]") {
  const cli::OffBreakResult r = cli::evalOffBreak(quiet("conceder", 6, 2));
  CHECK(r.games == 6);
  CHECK(r.wins.hits == 0);
  CHECK(r.losses[static_cast<int>(cli::TurnLoss::kConceded)] == 6);
  int all = 0;
  for (int n : r.losses) all += n;
  CHECK(all == 6);
  CHECK(r.break_kept == 0);
}

TEST_CASE("eval success agrees with the game loop's own counters", "[eval]") {
  // Against the conceder the breaker's turn ends at most once per game, so the lost-turn shots
  // are the games not won off the break and every game is one visit; the submissions the loop
  // counts for the breaker are its shot turns plus its decision turns.
  const cli::EvalOptions o = quiet("greedy", 20, 2);
  const cli::OffBreakResult r = cli::evalSuccess(o);
  int submissions = 0, off_break = 0;
  for (int i = 0; i < o.games; ++i) {
    const std::uint64_t gs = cli::evalGameSeed(o.seed, i);
    auto p = agent::makePlayer("greedy", cli::evalPlayerSeed(gs, 0));
    auto c = agent::makePlayer("conceder", cli::evalPlayerSeed(gs, 1));
    const agent::LocalGameResult g = agent::playLocalGame(*p, *c, gs, cli::localOptions(o));
    submissions += g.shots[0];
    off_break += g.off_break_win ? 1 : 0;
  }
  CHECK(r.shots + r.decisions == submissions);
  CHECK(r.wins.hits == off_break);
  CHECK(r.shots - r.kept == o.games - off_break);
  CHECK(r.visits == o.games);
  CHECK(r.kept > 0);
}

TEST_CASE("a shot over the clock loses the game on time and is counted so", "[eval]") {
  SlowPlayer slow;
  auto conceder = agent::makePlayer("conceder");
  agent::LocalGameOptions lo;
  lo.clock_seconds = 0.05;  // s: the first decision overruns it
  const cli::GameTally t = cli::playTallied(slow, *conceder, 5, lo);
  CHECK(t.result.end == agent::GameEnd::kTimeLoss);
  CHECK(t.result.winner == 1);
  CHECK(t.side[0].first_loss == cli::TurnLoss::kTime);
  REQUIRE(t.side[0].think_s.size() == 1);
  CHECK(t.side[0].think_s[0] >= 0.1);
  // Without a clock the same player is not charged.
  lo.clock_seconds = 0.0;
  CHECK(cli::playTallied(slow, *conceder, 5, lo, nullptr, 0).result.end !=
        agent::GameEnd::kTimeLoss);
}

TEST_CASE("runout: a bad line in a positions file is named by its number", "[eval]") {
  const std::string good = readFile(GHOSTBALL_TEST_DATA_DIR "/runout_positions.txt");
  const std::string first =
      good.substr(good.find('\n') + 1, good.find('\n', good.find('\n') + 1) - good.find('\n') - 1);
  const std::string text = "# a comment\n" + first + "\n1 0 0 0 1 16 garbage\n";
  try {
    cli::parsePositions(text, "pos.txt");
    FAIL("no error");
  } catch (const std::invalid_argument& e) {
    CHECK(std::string(e.what()).find("pos.txt:3:") != std::string::npos);
  }
  // A terminal state is refused as well: it requires no shot.
  rules::GameState win = cli::parsePositions(first, "x").front();
  win.turn_type = rules::TurnType::kWin;
  CHECK_THROWS_WITH(cli::parsePositions(rules::formatGameState(win), "w.txt"),
                    Catch::Contains("w.txt:1:") && Catch::Contains("does not require a shot"));

  const TempFile path("bad_positions.txt", text);
  const Run r = run(kCli + "eval runout --no-progress --positions " + path.string());
  INFO(r.output);
  CHECK(r.status == 2);
  CHECK(r.output.find(path.string() + ":3: not a FastFiz GameState string") != std::string::npos);
}

TEST_CASE(
    "eval positions: every line parses back with a shot required, the stored file is "
    "reproducible",
    "[eval]") {
  const std::vector<rules::GameState> gen = cli::generatePositions(12, 3);
  REQUIRE(gen.size() == 12);
  std::string text;
  for (const rules::GameState& s : gen) text += rules::formatGameState(s) + "\n";
  const std::vector<rules::GameState> back = cli::parsePositions(text, "gen");
  REQUIRE(back.size() == gen.size());
  for (std::size_t i = 0; i < back.size(); ++i) {
    CHECK(rules::isShotRequired(back[i]));
    CHECK(back[i].turn_type != rules::TurnType::kBreak);
    CHECK(rules::formatGameState(back[i]) == rules::formatGameState(gen[i]));
  }

  // The committed file is what its header's command writes.
  const std::string stored = readFile(GHOSTBALL_TEST_DATA_DIR "/runout_positions.txt");
  const Run r = run(kCli + "eval positions --count 100 --seed 1");
  CHECK(r.status == 0);
  CHECK(r.output == stored);
  CHECK(cli::parsePositions(stored, "runout_positions.txt").size() == 100);
}

TEST_CASE("eval runout plays a position file to the end of the turn", "[eval]") {
  cli::EvalOptions o = quiet("greedy", 0, 2);
  const std::vector<rules::GameState> pos = cli::parsePositions(
      readFile(GHOSTBALL_TEST_DATA_DIR "/runout_positions.txt"), "runout_positions.txt");
  const std::vector<rules::GameState> some(pos.begin(), pos.begin() + 10);
  const cli::RunoutResult r = cli::evalRunout(o, some);
  CHECK(r.positions == 10);
  REQUIRE(r.balls.size() == 10);
  // Every position ends with one lost turn unless it was run out.
  CHECK(r.shots - r.kept == 10 - r.runouts.hits);
  // The conceder, which never shoots, runs nothing out and pockets nothing.
  o.player = "conceder";
  const cli::RunoutResult c = cli::evalRunout(o, some);
  CHECK(c.runouts.hits == 0);
  for (int b : c.balls) CHECK(b == 0);
}

namespace {

// A break search small enough for a unit test (a few seconds).
agent::BreakSearchOptions tinyBreakSearch() {
  agent::BreakSearchOptions o;
  o.particles = 4;
  o.iterations = 2;
  o.samples = 10;
  o.finalists = 2;
  o.selection = 20;
  o.validation = 60;
  return o;
}

}  // namespace

TEST_CASE("the stored breaks re-measured on a fresh seed lie within their confidence intervals",
          "[eval][break]") {
  physics::Simulator sim;
  for (double scale : {1.0, 0.5, 0.0}) {
    const agent::StoredBreak& b = agent::storedBreak(rules::GameType::kEightBall, scale);
    INFO("noise x" << scale << ": " << b.provenance);
    CHECK(b.noise_scale == scale);
    const physics::Noise noise =
        scale > 0 ? physics::Noise::fastfiz(scale) : physics::Noise::none();
    const agent::BreakMeasure m = agent::measureBreak(b.shot, noise, 0xF2E5A1ull, 400, sim);
    // The stored figure (2000 samples) must lie in the fresh measurement's 95% interval.
    CHECK(b.success >= m.success.low());
    CHECK(b.success <= m.success.high());
  }
  // The one-argument form is the tournament's noise.
  CHECK(&agent::storedBreak(rules::GameType::kEightBall) ==
        &agent::storedBreak(rules::GameType::kEightBall, 1.0));
}

TEST_CASE(
    "the run-out break keeps the turn a little less often than the soft breaks and drops "
    "more balls, as stored",
    "[eval][break]") {
  physics::Simulator sim;
  const agent::StoredBreak* b = agent::runoutBreak(1.0);
  REQUIRE(b != nullptr);
  INFO("run-out break: " << b->provenance);
  const physics::Noise noise = physics::Noise::fastfiz(1.0);
  const agent::BreakMeasure m =
      agent::measureBreak(b->shot, noise, 0xF2E5A1ull, 400, sim, rules::Ruleset::kFastFiz,
                          rules::GameType::kEightBall, true);
  // The stored figures (2000 samples) lie in the fresh measurement's 95% intervals.
  CHECK(b->kept >= m.kept.low());
  CHECK(b->kept <= m.kept.high());
  CHECK(b->success >= m.success.low());
  CHECK(b->success <= m.success.high());
  // Against table 4.1 (a), the soft break the sampled choice mostly played, on the same racks
  // and draws: fewer turns kept, more balls down, more balls out of the rack's cluster.
  const agent::BreakMeasure soft =
      agent::measureBreak(agent::thesisBreaks()[0], noise, 0xF2E5A1ull, 400, sim,
                          rules::Ruleset::kFastFiz, rules::GameType::kEightBall, true);
  CHECK(soft.kept.rate() > m.kept.rate());
  CHECK(m.kept.rate() > 0.94);
  CHECK(m.pocketed.rate() > soft.pocketed.rate() + 0.15);
  CHECK(m.open_balls.rate() > soft.open_balls.rate() + 0.05);
}

TEST_CASE("a four-rail break without a ball down keeps the turn but is no success",
          "[eval][break]") {
  // Spec §10.3's table: no scratch, no 8, and four rails or a ball down: the breaker continues.
  // Table 4.1 (b) drives the rack into the rails and pockets almost nothing.
  physics::Simulator sim;
  const rules::GameShot b = agent::thesisBreaks()[1];
  const agent::BreakMeasure kept =
      agent::measureBreak(b, physics::Noise::none(), 3, 40, sim, rules::Ruleset::kFastFiz,
                          rules::GameType::kEightBall, true);
  CHECK(kept.kept.hits >= 36);
  CHECK(kept.success.hits <= 2);
  // Without keep_turn the same racks count the same kept turns, but neither the shot left nor
  // the open balls are measured over them (success only).
  const agent::BreakMeasure plain = agent::measureBreak(b, physics::Noise::none(), 3, 40, sim);
  CHECK(plain.kept.hits == kept.kept.hits);
  CHECK(plain.success.hits == kept.success.hits);
  CHECK(plain.open_balls.trials < kept.open_balls.trials);
  // The search with the kept turn as its objective finds breaks that keep it.
  agent::BreakSearchOptions o = tinyBreakSearch();
  o.keep_turn = true;
  o.pocket_weight = 0.2;
  const agent::BreakSearchResult r = agent::searchBreak(o);
  CHECK(r.validation.kept.rate() >= 0.8);
  CHECK(r.validation.kept.hits >= r.validation.success.hits);
}

TEST_CASE("the break search is deterministic and its measure tells a dead break from a live one",
          "[eval][break]") {
  agent::BreakSearchOptions o = tinyBreakSearch();
  const agent::BreakSearchResult a = agent::searchBreak(o);
  const agent::BreakSearchResult b = agent::searchBreak(o);
  CHECK(a.best.params == b.best.params);
  CHECK(a.validation.success.hits == b.validation.success.hits);
  CHECK(a.fastfiz_default.success.trials == 60);
  // The break measure itself: a break at 0.3 m/s stops some 1.1 m short of the rack and pockets
  // nothing; FastFiz's default break pockets on most racks without noise.
  physics::Simulator sim;
  rules::GameShot soft = agent::fastFizDefaultBreak();
  soft.params.v = 0.3;
  CHECK(agent::measureBreak(soft, physics::Noise::none(), 1, 20, sim).success.hits == 0);
  CHECK(agent::measureBreak(agent::fastFizDefaultBreak(), physics::Noise::none(), 1, 20, sim)
            .success.hits >= 10);
}

TEST_CASE("eval commands reject bad flags with a clear message", "[eval]") {
  struct Case {
    const char* args;
    const char* message;
  };
  const Case cases[] = {
      {"eval offbreak --games 0", "--games"},
      {"eval offbreak --noise -1", "--noise"},
      {"eval success --ruleset snooker", "--ruleset"},
      {"eval offbreak --jobs many", "--jobs"},
      {"eval match greedy", "B"},
      {"eval runout", "--positions"},
      {"eval offbreak --games 2 --player nosuch --no-progress", "unknown player 'nosuch'"},
      {"eval runout --positions /nonexistent/positions.txt", "cannot open"},
      {"break-search --particles 1", "--particles"},
      {"eval", "subcommand"},
  };
  for (const Case& c : cases) {
    const Run r = run(kCli + c.args);
    INFO(c.args << "\n" << r.output);
    CHECK(r.status != 0);
    CHECK(r.output.find(c.message) != std::string::npos);
  }
  const Run help = run(kCli + "eval offbreak --help");
  CHECK(help.status == 0);
  CHECK(help.output.find("--clock") != std::string::npos);
}

TEST_CASE("lost turns are split by cause, without noise none is blamed on execution", "[eval]") {
  cli::EvalOptions o = quiet("greedy", 16, 2);
  o.noise = 0.0;
  // The noise-free replay of a noise-free shot is the shot itself (deterministic physics), so it
  // loses the turn again: no lost turn can be an execution failure.
  const cli::OffBreakResult none = cli::evalOffBreak(o);
  CHECK(none.loss_causes[static_cast<int>(cli::LossCause::kExecution)] == 0);
  const int lost = none.shots - none.kept;
  // Every lost turn with an executed shot has a cause (a concession executes no shot).
  CHECK(none.loss_causes[1] + none.loss_causes[2] ==
        lost - none.losses[static_cast<int>(cli::TurnLoss::kConceded)]);
  CHECK(lost > 0);
  CHECK(none.loss_causes[static_cast<int>(cli::LossCause::kHardShot)] == 0);
  // With noise some shots that would have worked fail; greedy's rarely keep the turn in 90 of
  // 100 noisy replays, so they are hard shots, not sure ones beaten by the noise.
  o.noise = 1.0;
  const cli::OffBreakResult full = cli::evalOffBreak(o);
  const int hard = full.loss_causes[static_cast<int>(cli::LossCause::kHardShot)];
  const int sure = full.loss_causes[static_cast<int>(cli::LossCause::kExecution)];
  CHECK(hard > 0);
  CHECK(hard > sure);
}

TEST_CASE("eval --lost-positions writes the lost turns' positions as a positions file", "[eval]") {
  cli::EvalOptions o = quiet("greedy", 16, 2);
  o.noise = 0.0;
  const cli::OffBreakResult r = cli::evalOffBreak(o);
  int lost_executed = 0;
  for (const int c : r.loss_causes) lost_executed += c;
  REQUIRE(lost_executed > 0);
  const std::vector<rules::GameState> all = cli::parsePositions(r.lost_positions, "lost");
  // One "lost" entry per lost shot turn, and a "before lost" entry for each that had a kept
  // shot of the same visit before it.
  std::string lost_only;
  int lost_lines = 0;
  std::istringstream in(r.lost_positions);
  for (std::string comment, state; std::getline(in, comment) && std::getline(in, state);) {
    REQUIRE(comment.rfind("# game ", 0) == 0);
    if (comment.find(": lost shot ") == std::string::npos) continue;
    ++lost_lines;
    lost_only += state + "\n";
  }
  CHECK(lost_lines == lost_executed);
  CHECK(all.size() >= static_cast<std::size_t>(lost_lines));
  // Without noise the physics and greedy's choice are deterministic, so each lost position loses
  // the turn again when it is played from: no run-out, and the first shot of each is lost.
  const cli::RunoutResult again = cli::evalRunout(o, cli::parsePositions(lost_only, "lost only"));
  CHECK(again.positions == lost_lines);
  CHECK(again.runouts.hits == 0);
  CHECK(again.shots == lost_lines);
}
