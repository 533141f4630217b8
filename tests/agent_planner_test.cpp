// The jpool planner (agent/planner/, issue 8): reproducible shots, a straight-in pot, the
// successive-halving selection against an independent estimate, the parameter file, deadlines,
// ball-in-hand placement and `ghostball plan`'s replayable output.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "agent/break/stored_break.h"
#include "agent/planner/aiming.h"
#include "agent/planner/jpool_player.h"
#include "agent/planner/params.h"
#include "agent/planner/selection.h"
#include "agent/planner/time_budget.h"
#include "agent/player.h"
#include "agent/shots/step_tree.h"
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
using agent::planner::Plan;
using agent::planner::PlannerParams;

namespace {

using planner_test::fewBalls;

// Ball 1 a hand's width from the SW corner on the diagonal, the cue ball behind it on the same
// line: a straight-in shot (cut angle 0).
rules::GameState straightIn() {
  return fewBalls({0.5, 0.5}, {0.25, 0.25}, {0.8, 1.6});
}

using planner_test::afterBreak;
using planner_test::fastParams;
using planner_test::playNoiseless;

}  // namespace

TEST_CASE("jpool: the same seed gives the same shot, whatever the thread count",
          "[agent][planner]") {
  const rules::GameState s = afterBreak(3);
  REQUIRE(rules::isShotRequired(s));
  const physics::Noise noise = physics::Noise::fastfiz(1.0);
  JPoolPlanner one(fastParams(), 1, 42);
  JPoolPlanner again(fastParams(), 1, 42);
  JPoolPlanner two(fastParams(), 2, 42);
  const Plan a = one.plan(s, noise, Clock::unlimited());
  const Plan b = again.plan(s, noise, Clock::unlimited());
  const Plan c = two.plan(s, noise, Clock::unlimited());
  REQUIRE(a.total_samples > 0);
  CHECK(a.shot.params == b.shot.params);
  CHECK(a.shot.params == c.shot.params);
  CHECK(a.shot.ball == c.shot.ball);
  CHECK(a.shot.pocket == c.shot.pocket);
  CHECK(a.success == c.success);
  CHECK(a.total_samples == c.total_samples);
}

TEST_CASE("jpool: pockets a straight-in shot and its estimate matches independent trials",
          "[agent][planner]") {
  const rules::GameState s = straightIn();
  const physics::Noise noise = physics::Noise::fastfiz(1.0);
  JPoolPlanner planner(fastParams(), 1, 7);
  const Plan p = planner.plan(s, noise, Clock::unlimited());
  REQUIRE(p.kind == "pot");
  CHECK(p.shot.ball == 1);
  // Without noise the shot pockets ball 1 and keeps the turn.
  rules::GameState clean = s;
  const rules::ShotReport r = playNoiseless(clean, p.shot);
  CHECK(r.result == rules::ShotResult::kOk);
  CHECK_FALSE(physics::isInPlay(clean.table.find(1)->state));
  // Under the server's noise model (our own draws, not the planner's) it succeeds nearly always.
  physics::Simulator sim;
  physics::Rng rng(2024);
  int kept = 0;
  constexpr int kTrials = 100;
  for (int i = 0; i < kTrials; ++i) {
    rules::GameState t = s;
    rules::GameShot noisy = p.shot;
    noise.apply(noisy.params, rng);
    const rules::ShotReport nr = rules::executeShot(t, noisy, sim, rng);
    if (nr.result == rules::ShotResult::kOk) ++kept;
  }
  CHECK(kept >= 90);
  CHECK(p.success >= 0.9);
}

TEST_CASE("jpool: successive halving prefers the easy shot to a long thin cut",
          "[agent][planner]") {
  // Ball 1 in front of the SW corner; the cue ball straight behind it (easy) or far up the
  // table at a steep angle (hard). Both are real variants aimed by the planner's aiming step.
  const physics::Vec2 one{0.25, 0.25};
  const rules::GameState easy_state = fewBalls({0.5, 0.5}, one, {0.9, 2.0});
  const PlannerParams params = fastParams();
  const agent::planner::Evaluator evaluator(params, easy_state, physics::Noise::fastfiz(1.0));
  agent::planner::Scratch scratch;
  agent::shots::Shot easy;
  easy.ball = 1;
  easy.pocket = physics::Pocket::kSW;
  easy.phi_deg = 225.0;
  // The hard one: cue ball far off to the side (a cut of about 40°); ghost ball 2R behind ball 1
  // on the line to SW.
  rules::GameState hard_state = easy_state;
  hard_state.table.setBall(physics::kCueBall, physics::BallState::kStationary, {1.0, 0.35});
  const double g = 2.0 * physics::kBallRadius / std::sqrt(2.0);
  const physics::Vec2 ghost{one.x + g, one.y + g};
  const physics::Vec2 d = ghost - physics::Vec2{1.0, 0.35};
  agent::shots::Shot hard = easy;
  hard.phi_deg = physics::radiansToDegrees(std::atan2(d.y, d.x)) + 360.0;
  std::vector<rules::GameState> placed = {hard_state, easy_state};
  agent::planner::AimInput hin{&placed[0], 0, &evaluator, 0.125};
  agent::planner::AimInput ein{&placed[1], 1, &evaluator, 0.125};
  const auto hv = agent::planner::aimCandidate(hin, hard, 0, 0.0, 0.0, 2.6, scratch);
  const auto ev = agent::planner::aimCandidate(ein, easy, 0, 0.0, 0.0, 1.8, scratch);
  REQUIRE(hv);
  REQUIRE(ev);
  // Independent check that the hard variant really is worse: our own noisy trials.
  const physics::Noise noise = physics::Noise::fastfiz(1.0);
  const auto rate = [&](const agent::planner::Variant& v, const rules::GameState& from) {
    physics::Simulator sim;
    physics::Rng rng(99);
    int ok = 0;
    for (int i = 0; i < 200; ++i) {
      rules::GameState t = from;
      rules::GameShot noisy = v.shot;
      noise.apply(noisy.params, rng);
      if (rules::executeShot(t, noisy, sim, rng).result == rules::ShotResult::kOk) ++ok;
    }
    return ok / 200.0;
  };
  const double hard_rate = rate(*hv, hard_state);
  const double easy_rate = rate(*ev, easy_state);
  INFO("easy " << easy_rate << " hard " << hard_rate);
  REQUIRE(easy_rate > hard_rate + 0.2);
  // The hard variant first, so index order cannot pick the easy one.
  const std::vector<agent::planner::Variant> variants = {*hv, *ev};
  agent::planner::WorkerPool pool(1);
  std::vector<agent::planner::Scratch> scratches(1);
  const agent::planner::Selection sel = agent::planner::selectBySuccessiveHalving(
      variants, placed, evaluator, noise, pool, scratches, 5, Clock::time_point::max());
  CHECK(sel.best == 1);
  CHECK(sel.stats[1].success > sel.stats[0].success);
  CHECK(std::abs(sel.stats[1].success - easy_rate) < 0.15);
}

TEST_CASE("jpool: parameters round-trip through JSON and bad files give clear errors",
          "[agent][planner]") {
  PlannerParams p;
  p.lambda_a = 3.5;
  p.samples_total = 123;
  p.speeds = {1.0, 2.0};
  p.allow_rails = false;
  const PlannerParams back = agent::planner::paramsFromJson(agent::planner::paramsToJson(p));
  CHECK(back == p);
  CHECK_FALSE(back == PlannerParams{});

  const std::string path = "planner_params_test.json";
  {
    std::ofstream f(path);
    f << R"({"lambda_a": 8, "samples_total": 200})";
  }
  const PlannerParams loaded = agent::planner::loadParams(path);
  CHECK(loaded.lambda_a == 8.0);
  CHECK(loaded.samples_total == 200);
  CHECK(loaded.lambda_b == PlannerParams{}.lambda_b);  // left out: the default

  const auto message = [&](const std::string& text) {
    {
      std::ofstream f(path);
      f << text;
    }
    try {
      agent::planner::loadParams(path);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK_THAT(message(R"({"lamda_a": 8})"), Catch::Contains(path) && Catch::Contains("lamda_a"));
  CHECK_THAT(message(R"({"samples_total": "many"})"), Catch::Contains("samples_total"));
  CHECK_THAT(message(R"({"samples_total": 2, "samples_first_round": 8})"),
             Catch::Contains("samples_total"));
  CHECK_THAT(message("{not json"), Catch::Contains(path) && Catch::Contains("JSON"));
  std::remove(path.c_str());
  CHECK_THROWS_WITH(agent::planner::loadParams("/nonexistent/planner.json"),
                    Catch::Contains("/nonexistent/planner.json"));
  agent::PlayerOptions o;
  o.params_file = "/nonexistent/planner.json";
  CHECK_THROWS_AS(agent::makePlayer("jpool", 1, o), std::invalid_argument);
}

TEST_CASE("jpool: a deadline in the past still gives a legal shot", "[agent][planner]") {
  const rules::GameState s = afterBreak(5);
  JPoolPlanner planner(PlannerParams{}, 1, 1);
  Clock past = Clock::in(0.0);
  const Plan p = planner.plan(s, physics::Noise::fastfiz(1.0), past);
  CHECK(p.total_samples == 0);  // it did not keep searching past the deadline
  physics::TableState t = s.table;
  CHECK(physics::checkShotPreconditions(t, p.shot.params) == 0);
  rules::GameState after = s;
  const rules::ShotReport r = playNoiseless(after, p.shot);
  CHECK(r.result != rules::ShotResult::kBadParams);
  CHECK(r.result != rules::ShotResult::kShotImpossible);
}

TEST_CASE("jpool: with a game clock the shot's budget is its share of the clock, not 2 s",
          "[agent][planner]") {
  using agent::planner::shotBudgetSeconds;
  const PlannerParams p;
  // No clock: the unlimited budget.
  CHECK(shotBudgetSeconds(Clock::unlimited(), 7, p) == p.unlimited_shot_seconds);
  // 600 s with 8 balls left: (600 - 1) / (8 × 1.6 + 2) ≈ 40 s, capped at max_shot_seconds, far
  // above the unlimited budget's 2 s.
  CHECK(shotBudgetSeconds(Clock::in(600.0), 8, p) == p.max_shot_seconds);
  CHECK(p.max_shot_seconds > p.unlimited_shot_seconds);
  // 20 s with 7 left: (20 - 1) / (7 × 1.6 + 2) ≈ 1.44 s, the clock's share (the test's own
  // run time only lowers it).
  const double share = shotBudgetSeconds(Clock::in(20.0), 7, p);
  CHECK(share <= 19.0 / 13.2);
  CHECK(share > 18.0 / 13.2);
  // Nothing left beyond the reserve: no time.
  CHECK(shotBudgetSeconds(Clock::in(0.5), 3, p) == 0.0);
}

TEST_CASE("jpool: ball-in-hand and behind-the-line placements are legal", "[agent][planner]") {
  for (const rules::TurnType turn : {rules::TurnType::kBallInHand, rules::TurnType::kBehindLine}) {
    // The cue ball's old spot overlaps ball 1, so keeping it would be an overlap.
    const rules::GameState s = fewBalls({0.4, 0.9}, {0.4, 0.9}, {0.8, 1.2}, {}, turn);
    JPoolPlanner planner(fastParams(), 1, 3);
    const Plan p = planner.plan(s, physics::Noise::fastfiz(1.0), Clock::unlimited());
    REQUIRE(p.place_cue);
    const physics::Vec2 cue{p.shot.cue_x, p.shot.cue_y};
    physics::TableState t = s.table;
    t.setBall(physics::kCueBall, physics::BallState::kStationary, cue);
    CHECK(physics::checkBallPlacement(t) == 0);
    CHECK(cue.x > physics::kBallRadius);
    CHECK(cue.x < physics::kTableWidth - physics::kBallRadius);
    if (turn == rules::TurnType::kBehindLine) CHECK(cue.y >= physics::kHeadStringY);
    CHECK(physics::checkShotPreconditions(t, p.shot.params) == 0);
    rules::GameState after = s;
    const rules::ShotReport r = playNoiseless(after, p.shot);
    CHECK(r.result != rules::ShotResult::kBadParams);
    CHECK(r.result != rules::ShotResult::kShotImpossible);
  }
}

TEST_CASE("ghostball plan: JSON whose shot replays to the expected state",
          "[agent][planner][cli]") {
  const rules::GameState s = straightIn();
  cli::PlanOptions o;
  o.state = rules::formatGameState(s);
  o.noise = 0.5;
  std::istringstream in;
  std::ostringstream out;
  REQUIRE(cli::runPlan(o, in, out) == 0);
  const nlohmann::json j = nlohmann::json::parse(out.str());
  // The shot as the JSON gives it, replayed through the rules without noise.
  rules::GameShot shot;
  shot.params = {j["params"]["a"].get<double>(), j["params"]["b"].get<double>(),
                 j["params"]["theta"].get<double>(), j["params"]["phi"].get<double>(),
                 j["params"]["v"].get<double>()};
  CHECK(j["cue"].is_null());
  shot.ball = static_cast<physics::BallId>(j["ball"].get<int>());
  shot.pocket = static_cast<physics::Pocket>(j["pocket"].get<int>());
  shot.decision = static_cast<rules::Decision>(j["decision"].get<int>());
  auto parsed = rules::parseGameState(j["state"].get<std::string>());
  REQUIRE(parsed);
  rules::GameState replay = parsed.value();
  physics::Simulator sim;
  physics::Rng rng(cli::kExpectedRngSeed);
  const rules::ShotReport r = rules::executeShot(replay, shot, sim, rng);
  CHECK(rules::formatGameState(replay) == j["expected"]["state"].get<std::string>());
  CHECK(j["expected"]["result"] == "SR_OK");
  CHECK(r.result == rules::ShotResult::kOk);
  CHECK(j["estimate"]["success"].get<double>() > 0.9);
  CHECK(j["kind"] == "pot");

  // Bad input is an error naming the problem, not a crash.
  o.state = "1 0 garbage";
  CHECK_THROWS_AS(cli::runPlan(o, in, out), std::runtime_error);
}

TEST_CASE("ghostball plan --two-shot: where depth-1 values tie, the audit tells the leaves apart",
          "[agent][planner][cli]") {
  // Off-break at x1, seed 3939, game 293, before shot 8 (stripes; the 9 and the 10 left, then
  // the 8): the ways of potting the 9 leave the 10 without a direct shot or with a thin one, so
  // term A is near 0 on all of them and their mean values lie within a point; two shots deep
  // they do not (a bank or a kick on the 10 is there from some leaves, nothing from others).
  cli::PlanOptions o;
  o.state = planner_test::kGame293BeforeShot8;
  o.noise = 1.0;
  o.two_shot = 8;
  o.two_shot_variants = 4;
  std::istringstream in;
  std::ostringstream out;
  REQUIRE(cli::runPlan(o, in, out) == 0);
  const nlohmann::json j = nlohmann::json::parse(out.str());
  REQUIRE(j["two_shot"].size() == 4);
  int chosen = 0;
  double value_lo = 1e9, value_hi = -1e9, twice_lo = 1.0, twice_hi = 0.0;
  for (const nlohmann::json& r : j["two_shot"]) {
    chosen += r["chosen"].get<bool>();
    const double once = r["kept_once"].get<double>(), twice = r["kept_twice"].get<double>();
    CHECK(once >= 0.0);
    CHECK(once <= 1.0);
    CHECK(twice <= once);  // the second shot is played only from a turn kept
    value_lo = std::min(value_lo, r["value"].get<double>());
    value_hi = std::max(value_hi, r["value"].get<double>());
    twice_lo = std::min(twice_lo, twice);
    twice_hi = std::max(twice_hi, twice);
  }
  CHECK(chosen == 1);  // the plan's own shot is the most sampled
  CHECK(j["two_shot"][0]["chosen"].get<bool>());
  CHECK(value_hi - value_lo < 1.0);
  CHECK(twice_hi - twice_lo > 0.3);
  // Off, the answer has no audit.
  o.two_shot = 0;
  std::ostringstream plain;
  REQUIRE(cli::runPlan(o, in, plain) == 0);
  CHECK_FALSE(nlohmann::json::parse(plain.str()).contains("two_shot"));
}

TEST_CASE("jpool: registered as a player", "[agent][planner]") {
  const std::vector<std::string> names = agent::playerNames();
  CHECK(std::find(names.begin(), names.end(), "jpool") != names.end());
  auto p = agent::makePlayer("jpool", 1, agent::PlayerOptions{});
  REQUIRE(p);
  CHECK(p->name() == "jpool");
}

TEST_CASE("jpool: a decision turn is chosen by evaluating the shot it leaves", "[agent][planner]") {
  // The 8 was pocketed on the break and re-spotted; the breaker may play on or re-rack.
  rules::GameState s = straightIn();
  s.turn_type = rules::TurnType::kEightBallPocketedOnBreak;
  s.open_table = true;
  PlannerParams params = fastParams();
  JPoolPlanner keen(params, 1, 2);
  const Plan on = keen.plan(s, physics::Noise::fastfiz(1.0), Clock::unlimited());
  CHECK(on.kind == "decision");
  CHECK(on.success > 0.9);  // the straight-in shot it would play
  CHECK(on.shot.decision == rules::Decision::kKeepShooting);
  // The same estimate against a bar it cannot reach: re-rack.
  params.keep_shooting_min = 1.01;
  JPoolPlanner strict(params, 1, 2);
  const Plan off = strict.plan(s, physics::Noise::fastfiz(1.0), Clock::unlimited());
  CHECK(off.shot.decision == rules::Decision::kRerack);
  for (const Plan& p : {on, off}) {
    rules::GameState t = s;
    CHECK(playNoiseless(t, p.shot).result == rules::ShotResult::kOk);
  }
}

TEST_CASE("jpool: the φ sweep finds a pot where the step trees have none", "[agent][planner]") {
  // From a game at no noise: the 8 is the shooter's last ball, inside the stripes' cluster; no
  // step-tree shot reaches it (checked below), yet a cushion-first shot drops it.
  const auto parsed = rules::parseGameState(
      "1 0 0 0 1 16 0.028575 1 0 0.99017569636061530947 0.99639527743251854464 0.02857499999999"
      "9999706 10 1 1.0511356655441383978 0.041492411474658395798 0.028574999999999999706 6 2 0"
      ".028575000000000017053 1.0958043422167391689 0.028574999999999999706 9 3 1.0874250000000"
      "00086 1.1375233110659963565 0.028574999999999999706 7 4 0.035869020831693118612 2.165512"
      "2749011730399 0.028574999999999999706 7 5 0.044149214619591647946 2.1737924686890717219 "
      "0.028574999999999999706 8 6 1.0757700386441837459 2.1698732154252957649 0.02857499999999"
      "9999706 6 7 0.02857499999999997542 1.1130211140214743004 0.028574999999999999706 1 8 0.5"
      "742139242836655777 0.38305286408106298257 0.028574999999999999706 1 9 0.5195066970455006"
      "7607 0.30524825395762561486 0.028574999999999999706 1 10 0.63140821485035092397 0.290205"
      "32108160462803 0.028574999999999999706 1 11 0.62686559896375781964 0.2273513714311680700"
      "1 0.028574999999999999706 1 12 0.49367800036169595668 0.35630856839597552232 0.028574999"
      "999999999706 1 13 0.55797373853866383264 0.24778245939491619354 0.028574999999999999706 "
      "1 14 1.0651470622007934708 0.11037560480391611639 0.028574999999999999706 1 15 1.0737879"
      "820563809297 0.22143103856275833663  0 1");
  REQUIRE(parsed);
  const rules::GameState s = parsed.value();
  agent::shots::ShotGenerator gen;
  agent::shots::ShotOptions so;
  so.pocketable = so.first_hit = agent::shots::ballBit(physics::kEightBall);
  REQUIRE(gen.generate(s.table, so).empty());
  JPoolPlanner planner(fastParams(), 1, 4);
  const Plan p = planner.plan(s, physics::Noise::none(), Clock::unlimited());
  CHECK(p.kind == "pot");
  CHECK(p.shot.ball == physics::kEightBall);
  rules::GameState after = s;
  playNoiseless(after, p.shot);
  CHECK(after.turn_type == rules::TurnType::kWin);
  CHECK(after.cur_player_started == s.cur_player_started);  // the shooter is the winner
}

TEST_CASE("jpool: term G plays the 8 out of its cluster while the group still has balls",
          "[agent][planner]") {
  // From `ghostball eval positions --count 400 --seed 5`: stripes to shoot with five balls left;
  // the 8 sits among 2, 3, 5, 6 and 9 below the foot spot. The no-noise off-break losses were
  // all games where the group was cleared and the 8 was still buried like this.
  const auto parsed = rules::parseGameState(
      "1 0 0 0 0 16 0.028575 1 0 0.55444373328761864528 0.56635331086161933012 0.0285749999999999"
      "99706 8 1 1.0428086425245897129 2.20283461154489002 0.028574999999999999706 1 2 0.52556356"
      "048499652811 0.50704052876813032746 0.028574999999999999706 1 3 0.5891246523420632375 0.51"
      "096070953723160546 0.028574999999999999706 1 4 0.26934974639655157036 0.047475531262300481"
      "317 0.028574999999999999706 1 5 0.55804372816162606252 0.45980106129161169015 0.0285749999"
      "99999999706 1 6 0.61630806529164461338 0.45864038420681257913 0.028574999999999999706 5 7 "
      "0.043496727940790340383 0.062860017989730176957 0.028574999999999999706 1 8 0.519380235059"
      "01165233 0.40280408388181948576 0.028574999999999999706 1 9 0.58801467586265832033 0.40802"
      "984491086219387 0.028574999999999999706 1 10 0.67261510208044683612 0.4271893762209610923 "
      "0.028574999999999999706 8 11 1.0811572338851773711 2.1644860201843005854 0.028574999999999"
      "999706 1 12 0.50014014672678430706 0.063729045608732062811 0.028574999999999999706 1 13 0."
      "92872478409700698343 0.17703177580277976166 0.028574999999999999706 1 14 0.730616110596759"
      "01636 0.29440125157226088026 0.028574999999999999706 7 15 0.048581182478541581893 2.178224"
      "4365480214476  0 0");
  REQUIRE(parsed);
  const rules::GameState s = parsed.value();
  const physics::Vec2 eight_before = s.table.find(physics::kEightBall)->pos;
  const auto eight_moved = [&](const PlannerParams& params) {
    JPoolPlanner planner(params, 1, 1);
    const Plan p = planner.plan(s, physics::Noise::none(), Clock::unlimited());
    rules::GameState after = s;
    const rules::ShotReport r = playNoiseless(after, p.shot);
    CHECK(r.result == rules::ShotResult::kOk);  // the turn is kept either way
    return norm(after.table.find(physics::kEightBall)->pos - eight_before);
  };
  PlannerParams with_g;
  REQUIRE(with_g.lambda_eight > 0.0);  // on by default
  PlannerParams without_g = with_g;
  without_g.lambda_eight = 0.0;
  CHECK(eight_moved(with_g) > 0.05);     // m: the 8 is knocked out of the cluster
  CHECK(eight_moved(without_g) < 0.01);  // the control: without G the 8 stays put
}

TEST_CASE("jpool breaks with the run-out break from x1 up, and with the breaks its params name",
          "[agent][planner][break]") {
  physics::Rng rng(7);
  const rules::GameState rack = rules::rackedState(rules::GameType::kEightBall, rng);
  const agent::StoredBreak* runout = agent::runoutBreak(1.0);
  REQUIRE(runout != nullptr);
  const auto breaksWith = [&](const PlannerParams& params, double noise) {
    JPoolPlanner planner(params, 1, 3);
    const Plan p = planner.plan(rack, physics::Noise::fastfiz(noise), Clock::unlimited());
    CHECK(p.kind == "break");
    return p.shot;
  };
  const auto same = [](const rules::GameShot& a, const rules::GameShot& b) {
    return a.params == b.params && a.cue_x == b.cue_x && a.cue_y == b.cue_y;
  };
  PlannerParams params = fastParams();
  REQUIRE(params.runout_break);  // on by default
  CHECK(same(breaksWith(params, 1.0), runout->shot));
  CHECK(same(breaksWith(params, 2.0), runout->shot));
  // No run-out break was measured better at x0.5: the sampled choice among the others.
  CHECK(agent::runoutBreak(0.5) == nullptr);
  CHECK_FALSE(same(breaksWith(params, 0.5), runout->shot));
  PlannerParams sampled = params;
  sampled.runout_break = false;
  CHECK_FALSE(same(breaksWith(sampled, 1.0), runout->shot));
  // `breaks` names the only break to play (table 4.1 (a) here), whatever the noise.
  PlannerParams named = params;
  named.breaks = {2.122, 4.795, 21.027, 307.421, 4.354, 0.756, 1.808};
  for (const double noise : {1.0, 0.5}) {
    const rules::GameShot s = breaksWith(named, noise);
    CHECK(s.params.v == 4.354);
    CHECK(s.params.phi == 307.421);
    CHECK(s.cue_x == 0.756);
    CHECK(s.cue_y == 1.808);
  }
}

TEST_CASE("jpool: term A's sigma follows the game's noise within its clamp", "[agent][planner]") {
  // A cue ball at a long cut on ball 1 (SW corner): a narrow next shot, A strictly inside (0, 1).
  const physics::Vec2 cue{1.0, 2.1};
  const rules::GameState s = fewBalls(cue, {0.25, 0.25}, {0.5, 1.5});
  const std::uint32_t mask = agent::shots::ballBit(1);
  agent::planner::Scratch scratch;
  const auto termA = [&](double sigma_deg, double min_scale, double max_scale, double noise) {
    PlannerParams p = fastParams();
    p.position_sigma_deg = sigma_deg;
    p.position_sigma_min_scale = min_scale;
    p.position_sigma_max_scale = max_scale;
    const agent::planner::Evaluator e(p, s, physics::Noise::fastfiz(noise));
    return e.position(s.table, cue, mask, scratch);
  };
  const double x1 = termA(0.3, 1.0, 1.0, 1.0);
  INFO("A at x1 " << x1);
  REQUIRE(x1 > 0.05);
  REQUIRE(x1 < 0.95);
  // Clamped to [1, 1]: the fixed sigma of before, whatever the noise.
  CHECK(termA(0.3, 1.0, 1.0, 2.0) == x1);
  CHECK(termA(0.3, 1.0, 1.0, 0.0) == x1);
  // Scaled: at x2 the sigma is twice x1's, exactly the x1 term of a doubled sigma.
  const double x2 = termA(0.3, 1.0, 4.0, 2.0);
  CHECK(x2 == termA(0.6, 1.0, 1.0, 1.0));
  CHECK(x2 < x1);
  CHECK(termA(0.3, 1.0, 4.0, 4.0) < x2);
  CHECK(termA(0.3, 1.0, 4.0, 8.0) == termA(0.3, 1.0, 4.0, 4.0));  // the clamp's top
  CHECK(termA(0.3, 1.0, 4.0, 0.5) == x1);                         // and its floor
  CHECK(termA(0.3, 0.5, 4.0, 0.5) > x1);                          // a lower floor: x0.5 is surer
  CHECK(termA(0.3, 0.5, 4.0, 0.25) == termA(0.3, 0.5, 4.0, 0.5));
  // Without noise there is no aiming error to model: the x1 sigma, whatever the floor.
  CHECK(termA(0.3, 0.5, 4.0, 0.0) == x1);
}

TEST_CASE("jpool: term A sees banks and kicks where no direct shot is left", "[agent][planner]") {
  // Off-break at x1, seed 3939, game 293, before shot 8: two leaves of the planner's variants
  // (stripes; the 10 is the last ball of the group, tight on the east rail). From neither does
  // the 10 have a direct shot, so A was 0 on both and the choice between them blind; from the
  // second a bank into the SW corner is there. The game chose a leave like the first and lost.
  const auto parse = [](const char* text) {
    const auto parsed = rules::parseGameState(text);
    REQUIRE(parsed.ok());
    return parsed.value();
  };
  const rules::GameState nothing = parse(
      "1 0 598.766 600 1 16 0.028575 1 0 0.92119729252828896904 1.0083538653845447453 "
      "0.028574999999999999706 1 1 0.3830404319263995272 1.4853906564069545571 "
      "0.028574999999999999706 1 2 0.91751625896908739488 1.1616140842587647786 "
      "0.028574999999999999706 7 3 0.058286554812740698495 2.1879298088822207724 "
      "0.028574999999999999706 1 4 1.0537454216956010367 0.65840956269832828784 "
      "0.028574999999999999706 1 5 0.20136046103731417012 1.9539250620759769372 "
      "0.028574999999999999706 1 6 0.48880460433678979415 0.92132190404181912857 "
      "0.028574999999999999706 1 7 0.3914897507705141777 2.1982553036359533394 "
      "0.028574999999999999706 1 8 0.14088879043491825405 1.0149444367956892421 "
      "0.028574999999999999706 9 9 1.087425000000000086 1.124745730653380571 "
      "0.028574999999999999706 1 10 1.0783802433261937548 0.55673262251134680856 "
      "0.028574999999999999706 10 11 1.057853648379822209 0.048210394310342519208 "
      "0.028574999999999999706 5 12 0.042941378490965978476 0.06341536743955425437 "
      "0.028574999999999999706 8 13 1.0574898035293198717 2.1881534505401605273 "
      "0.028574999999999999706 10 14 1.0536528852353306274 0.044009631165850812695 "
      "0.028574999999999999706 5 15 0.054895082742416390076 0.051461663188103773381  0 0");
  const rules::GameState bank = parse(
      "1 0 598.766 600 1 16 0.028575 1 0 0.56227248447767186335 0.54909259770719454075 "
      "0.028574999999999999706 1 1 0.3830404319263995272 1.4853906564069545571 "
      "0.028574999999999999706 1 2 0.91171027391541470397 1.0441974201150270307 "
      "0.028574999999999999706 7 3 0.058286554812740698495 2.1879298088822207724 "
      "0.028574999999999999706 1 4 1.0537454216956010367 0.65840956269832828784 "
      "0.028574999999999999706 1 5 0.20136046103731417012 1.9539250620759769372 "
      "0.028574999999999999706 1 6 0.48880460433678979415 0.92132190404181912857 "
      "0.028574999999999999706 1 7 0.3914897507705141777 2.1982553036359533394 "
      "0.028574999999999999706 1 8 0.14088879043491825405 1.0149444367956892421 "
      "0.028574999999999999706 9 9 1.087425000000000086 1.1156911560252729121 "
      "0.028574999999999999706 1 10 1.0783802433261937548 0.55673262251134680856 "
      "0.028574999999999999706 10 11 1.057853648379822209 0.048210394310342519208 "
      "0.028574999999999999706 5 12 0.042941378490965978476 0.06341536743955425437 "
      "0.028574999999999999706 8 13 1.0574898035293198717 2.1881534505401605273 "
      "0.028574999999999999706 10 14 1.0536528852353306274 0.044009631165850812695 "
      "0.028574999999999999706 5 15 0.054895082742416390076 0.051461663188103773381  0 0");
  const physics::Noise noise = physics::Noise::fastfiz(1.0);
  agent::planner::Scratch scratch;
  const auto termA = [&](const rules::GameState& s, double indirect_below) {
    PlannerParams p;
    p.position_indirect_below = indirect_below;
    const agent::planner::Evaluator e(p, s, noise);
    return e.position(s.table, s.table.find(physics::kCueBall)->pos, agent::planner::targetMask(s),
                      scratch);
  };
  CHECK(termA(nothing, 0.0) == 0.0);  // direct shots only: both leaves rate the same
  CHECK(termA(bank, 0.0) == 0.0);
  const double with_bank = termA(bank, 0.5);
  INFO("A of the bank leave " << with_bank);
  CHECK(with_bank > 0.3);
  CHECK(termA(nothing, 0.5) < 0.1);
  // What the planner then makes from each, sampled under the same noise.
  const auto next_success = [&](const rules::GameState& s) {
    JPoolPlanner planner(PlannerParams{}, 1, 5);
    return planner.plan(s, noise, Clock::unlimited()).success;
  };
  CHECK(next_success(bank) > 0.7);
  CHECK(next_success(nothing) < 0.2);
}
