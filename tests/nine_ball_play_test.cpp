// 9-ball played by the players (issue 16, the agent side; spec §10.5, docs/rules.md N1–N19):
// random, greedy and jpool play seeded in-process games to the end with legal turn types only;
// greedy and jpool take the 9 by combination; jpool pushes out when it has no shot and answers a
// push-out by evaluating the position; the third consecutive foul loses in process; eval's 9-ball
// figures are reproducible from the seed.
#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "agent/break/break_search.h"
#include "agent/break/stored_break.h"
#include "agent/local_game.h"
#include "agent/planner/jpool_player.h"
#include "agent/planner/params.h"
#include "agent/planner/rating.h"
#include "agent/player.h"
#include "agent/players.h"
#include "cli/eval.h"
#include "cli/plan.h"
#include "physics/constants.h"
#include "physics/preconditions.h"
#include "physics/rng.h"
#include "physics/simulator.h"
#include "planner_test_support.h"
#include "rules/game.h"
#include "rules/game_codec.h"

using namespace ghostball;
using agent::Clock;
using agent::planner::JPoolPlanner;
using agent::planner::JPoolPlayer;
using agent::planner::Plan;
using agent::planner::PlannerParams;

namespace {

constexpr physics::BallId kNine = 9;

// A 9-ball state from the racked one: the balls in `on` where given, every other object ball
// pocketed; the cue ball at `cue`.
rules::GameState nineBallState(physics::Vec2 cue,
                               const std::map<physics::BallId, physics::Vec2>& on,
                               rules::TurnType turn = rules::TurnType::kNormal) {
  physics::Rng rng(1);
  rules::GameState s = rules::rackedState(rules::GameType::kNineBall, rng);
  s.turn_type = turn;
  for (physics::Ball& b : s.table) {
    if (b.id == physics::kCueBall) {
      b.pos = cue;
      continue;
    }
    const auto it = on.find(b.id);
    if (it != on.end()) {
      b.pos = it->second;
      b.state = physics::BallState::kStationary;
    } else {
      b.state = physics::BallState::kPocketedSE;
      b.pos = {physics::kTableWidth, 0.0};
    }
  }
  return s;
}

// The 1 and the 9 on the SW diagonal with the cue ball behind them: 1 → 9 → SW lines up, and
// the 9 blocks the 1's own way into SW.
// The cue ball at (0.9, 1.9) behind a wall of three balls (2, 3, 4) across its line to the 1,
// which is far away near SW; the 9 out of the way. `n` is the wall's direction, `gap` the
// spacing of touching balls.
struct Wall {
  physics::Vec2 cue{0.9, 1.9};
  physics::Vec2 one{0.56, 0.9};
  physics::Vec2 centre, n;
  double gap = 2.0 * physics::kBallRadius * 1.001;
  Wall() {
    const physics::Vec2 u = (one - cue) / norm(one - cue);
    n = {-u.y, u.x};
    centre = cue + u * 0.075;
  }
  rules::GameState state(rules::TurnType turn = rules::TurnType::kNormal) const {
    return nineBallState(
        cue,
        {{1, one}, {2, centre - n * gap}, {3, centre}, {4, centre + n * gap}, {kNine, {0.9, 0.6}}},
        turn);
  }
};

rules::GameState nineCombination() {
  return nineBallState({0.62, 0.62}, {{1, {0.42, 0.42}}, {kNine, {0.25, 0.25}}});
}

using planner_test::fastParams;
using planner_test::playNoiseless;

// Always fouls: rolls the cue ball softly at nothing (no ball is hit first, spec §10.5), from a
// free spot on ball in hand; breaks as greedy does.
class FoulingPlayer final : public agent::Player {
 public:
  std::string_view name() const override { return "fouler"; }

 protected:
  rules::GameShot breakShot(const rules::GameState& s, const physics::Noise& n,
                            const Clock& c) override {
    return greedy_->decide(s, n, c);
  }
  rules::GameShot shot(const rules::GameState& s, const physics::Noise&, const Clock&) override {
    rules::GameShot g;
    physics::Vec2 cue{0.0, 0.0};
    if (rules::isPositionRequired(s)) {
      // The first free spot of a grid (checkBallPlacement).
      for (int k = 0; k < 200; ++k) {
        cue = {0.1 + 0.9 * (k % 10) / 9.0, 0.1 + 2.0 * (k / 10) / 19.0};
        physics::TableState t = s.table;
        t.setBall(physics::kCueBall, physics::BallState::kStationary, cue);
        if (physics::checkBallPlacement(t) == 0) break;
      }
      g.cue_x = cue.x;
      g.cue_y = cue.y;
    } else if (const physics::Ball* c = s.table.find(physics::kCueBall)) {
      cue = c->pos;
    }
    // Away from the nearest ball, so slowly that it reaches nothing.
    double best = 1e9;
    physics::Vec2 away{1.0, 0.0};
    for (const physics::Ball& b : s.table) {
      if (b.id == physics::kCueBall || !physics::isInPlay(b.state)) continue;
      const physics::Vec2 d = cue - b.pos;
      if (norm(d) < best) best = norm(d), away = d / norm(d);
    }
    double phi = physics::radiansToDegrees(std::atan2(away.y, away.x));
    if (phi < 0.0) phi += 360.0;
    physics::TableState t = s.table;
    t.setBall(physics::kCueBall, physics::BallState::kStationary, cue);
    for (double theta = 5.0; theta < 80.0; theta += 5.0) {
      g.params = {0.0, 0.0, theta, phi, 0.15};
      if (physics::checkShotPreconditions(t, g.params) == 0) break;
    }
    g.ball = physics::kUnknownBall;
    g.pocket = physics::Pocket::kUnknown;
    return g;
  }

 private:
  std::unique_ptr<agent::Player> greedy_ = agent::makePlayer("greedy", 1);
};

// Plays `games` 9-ball games and checks every turn: a 9-ball state of a legal turn type, no
// SR_BAD_PARAMS, and each game won (not drawn, not a rules error). Returns the turn types seen.
std::map<rules::TurnType, int> playChecked(agent::Player& a, agent::Player& b, int games,
                                           std::uint64_t seed, double noise) {
  std::map<rules::TurnType, int> seen;
  agent::LocalGameOptions lo;
  lo.game = rules::GameType::kNineBall;
  lo.noise = noise > 0.0 ? physics::Noise::fastfiz(noise) : physics::Noise::none();
  lo.on_shot = [&](const agent::ShotRecord& r) {
    CHECK(r.state_before->game_type == rules::GameType::kNineBall);
    CHECK(rules::isLegalTurnType(rules::GameType::kNineBall, r.turn_type));
    CHECK(r.report.result != rules::ShotResult::kBadParams);
    ++seen[r.turn_type];
    return true;
  };
  for (int g = 0; g < games; ++g) {
    const agent::LocalGameResult res =
        g % 2 == 0 ? agent::playLocalGame(a, b, seed + static_cast<std::uint64_t>(g), lo)
                   : agent::playLocalGame(b, a, seed + static_cast<std::uint64_t>(g), lo);
    INFO("game " << g);
    CHECK(res.end == agent::GameEnd::kWon);
    CHECK(res.winner >= 0);
    CHECK(res.bad_params[0] == 0);
    CHECK(res.bad_params[1] == 0);
  }
  return seen;
}

}  // namespace

TEST_CASE("9-ball: random and greedy play seeded in-process games to the end legally",
          "[agent][nine]") {
  auto random_a = agent::makePlayer("random", 5);
  auto random_b = agent::makePlayer("random", 6);
  const auto seen_random = playChecked(*random_a, *random_b, 4, 300, 1.0);
  CHECK(seen_random.count(rules::TurnType::kBallInHand) == 1);  // random fouls a lot
  auto greedy = agent::makePlayer("greedy", 1);
  const auto seen_greedy = playChecked(*greedy, *random_a, 4, 400, 1.0);
  CHECK(seen_greedy.count(rules::TurnType::kNineBallFirstShot) == 1);
}

TEST_CASE("9-ball: jpool plays seeded in-process games against greedy to the end legally",
          "[agent][nine][planner]") {
  JPoolPlayer jpool(fastParams(), 1, 7);
  auto greedy = agent::makePlayer("greedy", 1);
  const auto seen = playChecked(jpool, *greedy, 2, 500, 1.0);
  CHECK(seen.count(rules::TurnType::kBreak) == 1);
}

TEST_CASE("9-ball: greedy and jpool drop the 9 by combination off the lowest ball",
          "[agent][nine]") {
  const rules::GameState s = nineCombination();
  // Greedy's combination candidate, then its shot, which wins without noise.
  const std::vector<agent::GhostShot> combos =
      agent::nineBallCombinations(s.table, {0.62, 0.62}, 1);
  REQUIRE(!combos.empty());
  CHECK(combos.front().ball == kNine);
  CHECK(combos.front().pocket == physics::Pocket::kSW);
  auto greedy = agent::makePlayer("greedy", 1);
  rules::GameState g = s;
  const rules::ShotReport gr =
      playNoiseless(g, greedy->decide(s, physics::Noise::none(), Clock::unlimited()));
  CHECK(gr.verdict.game_over);
  CHECK(gr.verdict.shooter_wins);

  JPoolPlanner planner(fastParams(), 1, 3);
  const Plan p = planner.plan(s, physics::Noise::fastfiz(1.0), Clock::unlimited());
  CHECK(p.kind == "pot");
  rules::GameState j = s;
  const rules::ShotReport jr = playNoiseless(j, p.shot);
  CHECK(jr.verdict.game_over);
  CHECK(jr.verdict.shooter_wins);
}

TEST_CASE("9-ball: jpool pushes out on the first shot when it has no shot",
          "[agent][nine][planner]") {
  // The cue ball behind a wall of three balls, the 1 far away near SW: hooked, no pot worth
  // playing. A push that rolls the cue ball clear rates better than anything from here.
  const rules::GameState s = Wall().state(rules::TurnType::kNineBallFirstShot);
  JPoolPlanner planner(fastParams(), 1, 3);
  const Plan p = planner.plan(s, physics::Noise::fastfiz(1.0), Clock::unlimited());
  CHECK(p.kind == "push-out");
  CHECK(p.shot.decision == rules::Decision::kNineBallPushOut);
  rules::GameState after = s;
  const rules::ShotReport r = playNoiseless(after, p.shot);
  CHECK(r.result == rules::ShotResult::kOkLostTurn);
  CHECK(after.turn_type == rules::TurnType::kNineBallPushOut);

  // The same table with a straight-in shot on the 1: it plays the shot.
  rules::GameState open = nineBallState({0.5, 0.5}, {{1, {0.3, 0.3}}, {kNine, {0.9, 1.6}}},
                                        rules::TurnType::kNineBallFirstShot);
  const Plan q = planner.plan(open, physics::Noise::fastfiz(1.0), Clock::unlimited());
  CHECK(q.kind == "pot");
  CHECK(q.shot.decision == rules::Decision::kNoDecision);
}

TEST_CASE("9-ball: a push-out turn is answered, by jpool from the position it leaves",
          "[agent][nine][planner]") {
  // An easy straight-in shot on the 1: play on. The cue ball frozen behind a wall: hand it back.
  const rules::GameState easy = nineBallState({0.5, 0.5}, {{1, {0.3, 0.3}}, {kNine, {0.9, 1.6}}},
                                              rules::TurnType::kNineBallPushOut);
  const rules::GameState hooked = Wall().state(rules::TurnType::kNineBallPushOut);
  JPoolPlanner planner(fastParams(), 1, 3);
  const Plan keep = planner.plan(easy, physics::Noise::fastfiz(1.0), Clock::unlimited());
  CHECK(keep.kind == "decision");
  CHECK(keep.shot.decision == rules::Decision::kKeepShooting);
  const Plan back = planner.plan(hooked, physics::Noise::fastfiz(1.0), Clock::unlimited());
  CHECK(back.shot.decision == rules::Decision::kNineBallPushOut);
  for (const rules::GameState& s : {easy, hooked}) {
    for (const char* name : {"random", "greedy", "jpool"}) {
      auto player = agent::makePlayer(name, 2);
      rules::GameState t = s;
      const rules::GameShot d = player->decide(t, physics::Noise::none(), Clock::in(1.0));
      INFO(name);
      CHECK((d.decision == rules::Decision::kKeepShooting ||
             d.decision == rules::Decision::kNineBallPushOut));
      const rules::ShotReport r = playNoiseless(t, d);
      CHECK(r.result != rules::ShotResult::kBadParams);
      CHECK(t.turn_type == rules::TurnType::kNormal);
    }
  }
}

TEST_CASE("9-ball: the third consecutive foul loses the game in process", "[agent][nine]") {
  // Two players who foul on every shot after the break: whoever fouls first reaches three fouls
  // first (the fouls alternate), and the other wins with two.
  FoulingPlayer a, b;
  agent::LocalGameOptions lo;
  lo.game = rules::GameType::kNineBall;
  lo.noise = physics::Noise::none();
  int first_fouler = -1;
  int last_fouls = -1;
  lo.on_shot = [&](const agent::ShotRecord& r) {
    if (r.report.verdict.foul && first_fouler < 0) first_fouler = r.shooter;
    last_fouls = r.report.verdict.shooter_fouls;
    return true;
  };
  for (std::uint64_t seed : {1, 2, 3}) {
    first_fouler = -1;
    const agent::LocalGameResult res = agent::playLocalGame(a, b, seed, lo);
    INFO("seed " << seed);
    REQUIRE(first_fouler >= 0);
    CHECK(res.end == agent::GameEnd::kWon);
    CHECK(res.winner == 1 - first_fouler);
    CHECK(res.fouls[first_fouler] == 3);
    CHECK(res.fouls[1 - first_fouler] == 2);
    CHECK(last_fouls == 3);
  }
}

TEST_CASE("eval --game nine: the same seed gives the same 9-ball figures for any --jobs",
          "[eval][nine]") {
  cli::EvalOptions o;
  o.player = "greedy";
  o.games = 10;
  o.seed = 21;
  o.progress = false;
  o.game = "nine";
  o.jobs = 1;
  const cli::OffBreakResult a = cli::evalOffBreak(o);
  o.jobs = 2;
  const cli::OffBreakResult b = cli::evalOffBreak(o);
  CHECK(a.wins.hits == b.wins.hits);
  for (int k = 0; k < cli::kTurnLossKinds; ++k) CHECK(a.losses[k] == b.losses[k]);
  CHECK(a.shots == b.shots);
  CHECK(a.kept == b.kept);
  CHECK(a.breaks_pocketing == b.breaks_pocketing);
  std::ostringstream ta, tb;
  cli::printOffBreak(ta, o, a);
  cli::printOffBreak(tb, o, b);
  // The tables differ only in the wall time, the jobs and the decision times: the figures
  // between are the same lines.
  const auto figures = [](const std::string& t) {
    const std::size_t from = t.find("off-break wins");
    return t.substr(from, t.find("decision time") - from);
  };
  CHECK(ta.str().find("game nine") != std::string::npos);
  CHECK(figures(ta.str()) == figures(tb.str()));
  const nlohmann::json j = nlohmann::json::parse(cli::offBreakJson(o, a, "offbreak"));
  CHECK(j["options"]["game"] == "nine");
  // The game is really 9-ball: the 8-ball run of the same seed plays other games.
  o.game = "eight";
  CHECK(cli::evalOffBreak(o).shots != a.shots);

  cli::EvalOptions m = o;
  m.game = "nine";
  m.games = 6;
  m.jobs = 1;
  const cli::MatchResult m1 = cli::evalMatch(m, "greedy", "random");
  m.jobs = 2;
  const cli::MatchResult m2 = cli::evalMatch(m, "greedy", "random");
  for (int s = 0; s < 2; ++s) {
    CHECK(m1.side[s].wins.hits == m2.side[s].wins.hits);
    CHECK(m1.side[s].shots == m2.side[s].shots);
    CHECK(m1.side[s].fouls == m2.side[s].fouls);
    CHECK(m1.side[s].bad_params == 0);
  }
}

TEST_CASE("eval positions --game nine: mid-game 9-ball positions, reproducible", "[eval][nine]") {
  const std::vector<rules::GameState> a = cli::generatePositions(5, 3, rules::GameType::kNineBall);
  const std::vector<rules::GameState> b = cli::generatePositions(5, 3, rules::GameType::kNineBall);
  REQUIRE(a.size() == 5);
  CHECK(a == b);
  for (const rules::GameState& s : a) {
    CHECK(s.game_type == rules::GameType::kNineBall);
    CHECK(rules::isShotRequired(s));
    const auto back = rules::parseGameState(rules::formatGameState(s));
    REQUIRE(back.ok());
    CHECK(back.value().game_type == rules::GameType::kNineBall);
  }
}

TEST_CASE("ghostball plan --game: the state must be of that game", "[agent][nine][planner]") {
  cli::PlanOptions o;
  o.state = rules::formatGameState(nineCombination());
  o.seconds = 0.5;
  std::istringstream in;
  std::ostringstream out;
  o.game = "eight";
  CHECK_THROWS_WITH(cli::runPlan(o, in, out), Catch::Contains("--game"));
  o.game = "nine";
  REQUIRE(cli::runPlan(o, in, out) == 0);
  const nlohmann::json j = nlohmann::json::parse(out.str());
  CHECK(j["game"] == "nine");
}

TEST_CASE(
    "the stored 9-ball breaks re-measured on a fresh seed lie within their confidence "
    "intervals",
    "[eval][break][nine]") {
  physics::Simulator sim;
  for (double scale : {1.0, 0.5, 0.0}) {
    const agent::StoredBreak& b = agent::storedBreak(rules::GameType::kNineBall, scale);
    INFO("noise x" << scale << ": " << b.provenance);
    CHECK(b.noise_scale == scale);
    CHECK(std::string(b.provenance).find("--game nine") != std::string::npos);
    const physics::Noise noise =
        scale > 0 ? physics::Noise::fastfiz(scale) : physics::Noise::none();
    const agent::BreakMeasure m = agent::measureBreak(
        b.shot, noise, 0xF2E5A1ull, 400, sim, rules::Ruleset::kFastFiz, rules::GameType::kNineBall);
    // The stored figures (2000 samples) must lie in the fresh measurement's 95% intervals.
    CHECK(b.success >= m.success.low());
    CHECK(b.success <= m.success.high());
    CHECK(b.pocketed >= m.pocketed.low());
    CHECK(b.pocketed <= m.pocketed.high());
    // Far better than FastFiz's default break on the 9-ball diamond.
    CHECK(b.success > b.fastfiz_default_success + 0.3);
  }
}

TEST_CASE("9-ball: a hook is seen where no straight path reaches the lowest ball",
          "[agent][nine][planner]") {
  // The cue ball behind a wall of three balls on its line to the 1: hooked. Without the wall,
  // or with the wall moved aside, it is not.
  const Wall w;
  const rules::GameState walled = w.state();
  CHECK(agent::planner::hooked(walled.table, w.cue, 1));
  const rules::GameState open = nineBallState(w.cue, {{1, w.one}, {kNine, {0.9, 0.6}}});
  CHECK_FALSE(agent::planner::hooked(open.table, w.cue, 1));
  const rules::GameState aside = nineBallState(w.cue, {{1, w.one},
                                                       {2, w.centre - w.n * (4 * w.gap)},
                                                       {3, w.centre + w.n * (3 * w.gap)},
                                                       {kNine, {0.9, 0.6}}});
  CHECK_FALSE(agent::planner::hooked(aside.table, w.cue, 1));
  // The masks the 9-ball rating works with.
  CHECK(agent::planner::objectBallMask(walled.table) ==
        ((1u << 1) | (1u << 2) | (1u << 3) | (1u << 4) | (1u << 9)));
  CHECK(agent::planner::nextLowestMask(walled.table) == ((1u << 1) | (1u << 2)));
}
