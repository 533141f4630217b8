// Depth 2 (agent/planner/lookahead.h, issue 19 parts 2 and 3): the next-shot chance read off the
// match's noise, the same choice for any thread count, and a safety chosen by what the opponent
// can do after it — checked against a real opponent (greedy) playing the positions it leaves.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "agent/planner/jpool_player.h"
#include "agent/planner/lookahead.h"
#include "agent/planner/params.h"
#include "agent/player.h"
#include "physics/constants.h"
#include "physics/rng.h"
#include "physics/simulator.h"
#include "planner_test_support.h"
#include "rules/game.h"
#include "rules/game_codec.h"

using namespace ghostball;
using agent::Clock;
using agent::planner::PlannerParams;

namespace {

PlannerParams depthTwo() {
  PlannerParams p = planner_test::fastParams();
  p.common_noise = true;
  p.lookahead_finalists = 3;
  p.lookahead_outcomes = 8;
  // At any noise and ball count, with the cheap next shot (the defaults bound all three).
  p.lookahead_min_noise = 0.0;
  p.lookahead_max_balls = 15;
  p.lookahead_plan_samples = 0;
  p.unlimited_shot_seconds = 600.0;  // the sample budget ends each search, never a loaded machine
  return p;
}

}  // namespace

TEST_CASE("depth 2: the next shot's chance is read off the match's noise", "[agent][planner]") {
  const PlannerParams params = depthTwo();
  agent::planner::Scratch scratch;
  // Straight in from a hand's width: made nearly always at E_FastFiz.
  const rules::GameState easy = planner_test::fewBalls({0.5, 0.5}, {0.25, 0.25}, {0.8, 1.6});
  const double made =
      agent::planner::nextShotChance(easy, params, physics::Noise::fastfiz(1.0), scratch, 1);
  CHECK(made >= 0.9);
  // Followed two shots deep (ball 1, then the 8 from where it leaves the cue ball): the chance
  // of making both, at most the first's and far from nothing on this open table.
  PlannerParams deeper = params;
  deeper.lookahead_depth = 3;
  const double both =
      agent::planner::nextShotChance(easy, deeper, physics::Noise::fastfiz(1.0), scratch, 1);
  INFO("first " << made << " both " << both);
  CHECK(both <= made);
  CHECK(both > 0.3);
  // A long cut the length of the table: the wider the noise, the lower the chance.
  const rules::GameState hard = planner_test::fewBalls({0.9, 2.0}, {0.3, 0.5}, {0.8, 1.2});
  const double calm =
      agent::planner::nextShotChance(hard, params, physics::Noise::fastfiz(0.25), scratch, 1);
  const double wild =
      agent::planner::nextShotChance(hard, params, physics::Noise::fastfiz(4.0), scratch, 1);
  INFO("calm " << calm << " wild " << wild);
  CHECK(calm > wild + 0.2);
  // The game already won: nothing left to miss.
  rules::GameState won = easy;
  won.turn_type = rules::TurnType::kWin;
  CHECK(agent::planner::nextShotChance(won, params, physics::Noise::fastfiz(1.0), scratch, 1) ==
        1.0);
}

TEST_CASE("depth 2: the same seed gives the same shot, whatever the thread count",
          "[agent][planner]") {
  const rules::GameState s = planner_test::afterBreak(3);
  REQUIRE(rules::isShotRequired(s));
  const physics::Noise noise = physics::Noise::fastfiz(1.0);
  agent::planner::JPoolPlanner one(depthTwo(), 1, 42);
  agent::planner::JPoolPlanner two(depthTwo(), 2, 42);
  const agent::planner::Plan a = one.plan(s, noise, Clock::unlimited());
  const agent::planner::Plan b = two.plan(s, noise, Clock::unlimited());
  REQUIRE(a.lookahead_outcomes > 0);
  CHECK(a.lookahead_outcomes == b.lookahead_outcomes);
  CHECK(a.shot.params == b.shot.params);
  CHECK(a.shot.ball == b.shot.ball);
  // A deadline already passed leaves the depth-1 choice and searches nothing deeper.
  agent::planner::JPoolPlanner late(depthTwo(), 1, 42);
  CHECK(late.plan(s, noise, Clock::in(0.0)).lookahead_outcomes == 0);
}

TEST_CASE("depth 2 under noise runs from lookahead_min_noise up, in 9-ball by its own switch",
          "[agent][planner]") {
  const rules::GameState s = planner_test::afterBreak(3);
  REQUIRE(rules::isShotRequired(s));
  PlannerParams params = depthTwo();
  params.lookahead_min_noise = 1.5;
  const auto searched = [&](const PlannerParams& p, double noise) {
    agent::planner::JPoolPlanner planner(p, 1, 42);
    return planner.plan(s, physics::Noise::fastfiz(noise), Clock::unlimited()).lookahead_outcomes;
  };
  CHECK(searched(params, 1.0) == 0);
  CHECK(searched(params, 2.0) > 0);
  params.lookahead_min_noise = 0.0;
  CHECK(searched(params, 1.0) > 0);
  // 9-ball reads nine_lookahead_finalists, not the 8-ball field.
  const PlannerParams nine = agent::planner::nineBallParams(params);
  CHECK(nine.lookahead_finalists == params.nine_lookahead_finalists);
  params.nine_lookahead_finalists = 4;
  CHECK(agent::planner::nineBallParams(params).lookahead_finalists == 4);
}

TEST_CASE(
    "depth 2 by the planner itself: the same seed gives the same shot, whatever the thread "
    "count",
    "[agent][planner]") {
  const rules::GameState s = planner_test::afterBreak(3);
  REQUIRE(rules::isShotRequired(s));
  const physics::Noise noise = physics::Noise::fastfiz(1.0);
  PlannerParams params = depthTwo();
  params.lookahead_plan_samples = 24;
  params.lookahead_plan_variants = 8;
  agent::planner::JPoolPlanner one(params, 1, 42);
  agent::planner::JPoolPlanner two(params, 2, 42);
  const agent::planner::Plan a = one.plan(s, noise, Clock::unlimited());
  const agent::planner::Plan b = two.plan(s, noise, Clock::unlimited());
  REQUIRE(a.lookahead_outcomes > 0);
  CHECK(a.lookahead_outcomes == b.lookahead_outcomes);
  CHECK(a.shot.params == b.shot.params);
  CHECK(a.shot.ball == b.shot.ball);
  agent::planner::JPoolPlanner late(params, 1, 42);
  CHECK(late.plan(s, noise, Clock::in(0.0)).lookahead_outcomes == 0);
  // The planner inside plans without a depth 2 of its own.
  const PlannerParams inner = agent::planner::secondLevelParams(params);
  CHECK(inner.lookahead_finalists == 0);
  CHECK(inner.noiseless_finalists == 0);
  CHECK(inner.samples_total == 24);
  CHECK(inner.max_variants == 8);
}

TEST_CASE("depth 2: of two safeties it plays the one a real opponent pots less after",
          "[agent][planner]") {
  // Solids have only ball 1, mid-table; the stripes' 9 and 10 sit near the far corners. Soft
  // shots at ball 1 pass the turn and leave the cue ball anywhere from near a stripe to far away.
  const rules::GameState s = planner_test::fewBalls({0.56, 0.5}, {0.56, 1.1}, {0.25, 1.7},
                                                    {{9, {0.95, 2.05}}, {10, {0.2, 2.1}}});
  const physics::Noise noise = physics::Noise::fastfiz(1.0);
  physics::Simulator sim;
  // Independent of the planner: greedy answers each noisy execution of a shot, and how often it
  // then keeps the turn is counted (our foul counts as its success: ball in hand).
  const auto opponent_success = [&](const rules::GameShot& shot) {
    physics::Rng rng(77);
    auto greedy = agent::makePlayer("greedy", 5);
    int made = 0;
    constexpr int kTrials = 30;
    for (int i = 0; i < kTrials; ++i) {
      rules::GameState t = s;
      rules::GameShot noisy = shot;
      noise.apply(noisy.params, rng);
      const rules::ShotReport r = rules::executeShot(t, noisy, sim, rng);
      if (!r.simulated() || r.verdict.foul) {
        ++made;
        continue;
      }
      if (!r.verdict.switch_sides || rules::isTerminal(t)) continue;
      rules::GameShot answer = greedy->decide(t, noise, Clock::unlimited());
      noise.apply(answer.params, rng);
      const rules::ShotReport back = rules::executeShot(t, answer, sim, rng);
      if (back.simulated() && !back.verdict.switch_sides && !back.verdict.foul) ++made;
    }
    return static_cast<double>(made) / kTrials;
  };
  // Legal safeties (noiselessly: ball 1 first, no foul, the turn passes), soft and at several
  // thicknesses.
  struct Candidate {
    rules::GameShot shot;
    double opponent = 0.0;
  };
  std::vector<Candidate> safeties;
  for (const double offset : {-4.0, -2.0, 0.0, 2.0, 4.0}) {
    for (const double v : {0.9, 1.4, 2.2}) {
      rules::GameShot shot;
      shot.params = {0.0, 0.0, 5.0, 90.0 + offset, v};
      shot.ball = physics::kUnknownBall;
      shot.pocket = physics::Pocket::kUnknown;
      rules::GameState t = s;
      const rules::ShotReport r = planner_test::playNoiseless(t, shot);
      if (!r.simulated() || r.verdict.foul || !r.verdict.switch_sides) continue;
      safeties.push_back({shot, opponent_success(shot)});
    }
  }
  REQUIRE(safeties.size() >= 2);
  const auto [worst, best] =
      std::minmax_element(safeties.begin(), safeties.end(),
                          [](const auto& x, const auto& y) { return x.opponent > y.opponent; });
  INFO("greedy keeps the turn after the worst " << worst->opponent << ", the best "
                                                << best->opponent);
  REQUIRE(worst->opponent > best->opponent + 0.3);

  // The worst first, with equal depth-1 estimates: only depth 2 can tell them apart.
  std::vector<agent::planner::Variant> variants(2);
  variants[0].shot = worst->shot;
  variants[1].shot = best->shot;
  variants[0].safety = variants[1].safety = true;
  const std::vector<rules::GameState> placed = {s};
  agent::planner::Selection sel;
  sel.best = 0;
  sel.stats.resize(2);
  for (auto& st : sel.stats) st.samples = 32;
  PlannerParams params = depthTwo();
  params.lookahead_finalists = 2;
  params.lookahead_outcomes = 32;
  agent::planner::WorkerPool pool(1);
  std::vector<agent::planner::Scratch> scratch(1);
  const agent::planner::Lookahead la = agent::planner::lookAhead(
      variants, placed, sel, params, noise, pool, scratch, 9, Clock::time_point::max());
  REQUIRE(la.best >= 0);
  CHECK(la.best == 1);
  REQUIRE(la.opponent_chance.size() == 2);
  CHECK(la.opponent_chance[0] > la.opponent_chance[1]);
}

TEST_CASE("depth 2 without noise: the shot chosen leaves a shot to play next", "[agent][planner]") {
  // Off-break at x0, seed 1919, game 107, before shot 6: the depth-1 choice pocketed the 4 and
  // left the cue ball with no straight-in shot; the next shot lost the turn (the game's one loss
  // over 200).
  const auto parsed = rules::parseGameState(
      "1 0 599.412 600 1 16 0.028575 1 0 0.25944656453303738264 1.7477847304736684464 "
      "0.028574999999999999706 6 1 0.028575000000000190525 1.0899474444352375002 "
      "0.028574999999999999706 6 2 0.02857499999999991297 1.1277453882353420944 "
      "0.028574999999999999706 8 3 1.0870491711937271262 2.1585940828757528287 "
      "0.028574999999999999706 1 4 0.12717633734893751818 2.0194787780359253482 "
      "0.028574999999999999706 1 5 0.61381794212769724695 0.031380647399830298439 "
      "0.028574999999999999706 6 6 0.028575000000000072564 1.1180631613782003875 "
      "0.028574999999999999706 5 7 0.04498083337465971776 0.061375912555860535902 "
      "0.028574999999999999706 1 8 0.31641746146742821821 0.032267228283743981665 "
      "0.028574999999999999706 1 9 0.56800226613976778633 0.46432627539856469179 "
      "0.028574999999999999706 10 10 1.0414922338295657944 0.031848979760085827095 "
      "0.028574999999999999706 8 11 1.0659332841808593084 2.1797099698886177599 "
      "0.028574999999999999706 1 12 0.54942351315354442942 0.045643274756968665873 "
      "0.028574999999999999706 10 13 1.0855767016161175231 0.075933447546637750092 "
      "0.028574999999999999706 10 14 1.0763287888329087227 0.066685534763429046845 "
      "0.028574999999999999706 7 15 0.045939080858940425922 2.1755823349284200141  0 1");
  REQUIRE(parsed.ok());
  const rules::GameState& s = parsed.value();
  REQUIRE(rules::isShotRequired(s));
  // Two shots played by the planner without noise, each judged by the rules: does the turn last?
  const auto two_shots = [&](const PlannerParams& params) {
    agent::planner::JPoolPlanner planner(params, 1, 1);
    rules::GameState t = s;
    int kept = 0, searched = 0;
    for (int shot = 0; shot < 2; ++shot) {
      const agent::planner::Plan p = planner.plan(t, physics::Noise::none(), Clock::unlimited());
      searched += p.lookahead_outcomes;
      const rules::ShotReport r = planner_test::playNoiseless(t, p.shot);
      if (!r.simulated() || r.verdict.foul || r.verdict.switch_sides) break;
      ++kept;
    }
    return std::make_pair(kept, searched);
  };
  PlannerParams depth_one;
  depth_one.noiseless_finalists = 0;
  const auto [kept_before, searched_before] = two_shots(depth_one);
  CHECK(searched_before == 0);
  CHECK(kept_before == 1);  // the 4 goes down, and the next shot loses the turn

  const auto [kept_now, searched_now] = two_shots(PlannerParams{});
  CHECK(searched_now > 0);
  CHECK(kept_now == 2);
  // The ball count and noise floor that bound depth 2 under noise do not bound it here.
  PlannerParams bounded;
  bounded.lookahead_max_balls = 1;
  bounded.lookahead_min_noise = 4.0;
  const auto [kept_bounded, searched_bounded] = two_shots(bounded);
  CHECK(searched_bounded == searched_now);
  CHECK(kept_bounded == 2);
}

TEST_CASE(
    "depth 2 by the planner itself: of two leaves with one depth-1 value, the one that "
    "leaves a next shot",
    "[agent][planner]") {
  // Off-break at x1, seed 3939, game 293, before shot 8 (stripes; the 9 and the 10 left, then
  // the 8). Two ways of potting the 9 in the same pocket: a follow shot and a draw shot. Term A
  // is near 0 for both (no direct shot on the 10 from either leave); the draw leaves a bank or a
  // kick on the 10, the follow leaves nothing.
  const auto parsed = rules::parseGameState(planner_test::kGame293BeforeShot8);
  REQUIRE(parsed.ok());
  const rules::GameState& s = parsed.value();
  const physics::Noise noise = physics::Noise::fastfiz(1.0);
  std::vector<agent::planner::Variant> variants(2);
  variants[0].shot.params = {0.0, 14.2875, 5.0, 68.43115925082428, 2.6};    // follow
  variants[1].shot.params = {0.0, -14.2875, 20.0, 68.38115925082428, 2.6};  // draw
  for (auto& v : variants) {
    v.shot.ball = 9;
    v.shot.pocket = physics::Pocket::kE;
  }
  PlannerParams params = depthTwo();
  params.lookahead_finalists = 2;
  params.lookahead_outcomes = 12;
  params.lookahead_plan_samples = 48;

  // Independent of depth 2: each shot played under the noise, then the planner plays the next
  // one under the noise, and the rules say whether the turn lasted both.
  physics::Simulator sim;
  agent::planner::JPoolPlanner player(planner_test::fastParams(), 1, 5);
  const auto kept_twice = [&](const rules::GameShot& first) {
    physics::Rng rng(31);
    int both = 0;
    constexpr int kTrials = 24;
    for (int i = 0; i < kTrials; ++i) {
      rules::GameState t = s;
      rules::GameShot shot = first;
      noise.apply(shot.params, rng);
      const rules::ShotReport r = rules::executeShot(t, shot, sim, rng);
      if (!r.simulated() || r.verdict.foul || r.verdict.switch_sides) continue;
      rules::GameShot next =
          player.plan(t, noise, Clock::unlimited(), static_cast<std::uint64_t>(i)).shot;
      noise.apply(next.params, rng);
      const rules::ShotReport r2 = rules::executeShot(t, next, sim, rng);
      both += r2.simulated() && !r2.verdict.foul && !r2.verdict.switch_sides;
    }
    return static_cast<double>(both) / kTrials;
  };
  const double follow = kept_twice(variants[0].shot), draw = kept_twice(variants[1].shot);
  INFO("played two shots deep: follow " << follow << ", draw " << draw);
  REQUIRE(draw > follow + 0.25);

  const std::vector<rules::GameState> placed = {s};
  agent::planner::Selection sel;
  sel.best = 0;  // the follow first, with equal depth-1 estimates
  sel.stats.resize(2);
  for (auto& st : sel.stats) st.samples = 32;
  agent::planner::WorkerPool pool(1);
  std::vector<agent::planner::Scratch> scratch(1);
  agent::planner::JPoolPlanner second(agent::planner::secondLevelParams(params), 1, 7);
  const agent::planner::PlanNext plan_next = [&](const rules::GameState& next, std::uint64_t seed) {
    const agent::planner::Plan q = second.plan(next, noise, Clock::unlimited(), seed);
    return agent::planner::NextPlan{q.success, q.value};
  };
  const agent::planner::Lookahead la = agent::planner::lookAhead(
      variants, placed, sel, params, noise, pool, scratch, 9, Clock::time_point::max(), &plan_next);
  REQUIRE(la.chance.size() == 2);
  INFO("depth 2's chances: follow " << la.chance[0] << ", draw " << la.chance[1]);
  CHECK(la.best == 1);
  CHECK(std::abs(la.chance[0] - follow) < 0.25);
  CHECK(std::abs(la.chance[1] - draw) < 0.25);
  // The cheap next shot (straight-in shots only) sees no more than the depth-1 term did.
  const agent::planner::Lookahead cheap = agent::planner::lookAhead(
      variants, placed, sel, params, noise, pool, scratch, 9, Clock::time_point::max());
  INFO("the cheap next shot's chances: follow " << cheap.chance[0] << ", draw " << cheap.chance[1]);
  CHECK(cheap.chance[1] < draw - 0.2);
}
