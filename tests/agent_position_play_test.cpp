// Position play in the jpool planner (issue 8 item 2, listing 3.1; item 5's ball in hand): the
// speeds that stop the cue ball in a crossing zone, and the ball-in-hand spots from the shape
// zones. Checked against the simulator and greedy's straight-in shot list (agent/players.h), not
// against the zones' own ratings.
#include <catch2/catch.hpp>

#include <set>

#include "agent/planner/aiming.h"
#include "agent/planner/placement.h"
#include "agent/planner/position_speed.h"
#include "agent/players.h"
#include "agent/position/shape_zones.h"
#include "agent/shots/step_tree.h"
#include "cli/eval.h"
#include "physics/constants.h"
#include "rules/game.h"

using namespace ghostball;
using agent::planner::PlannerParams;

namespace {

// After `shot` from `s` (noiseless): did the shooter keep the turn, and does the cue ball leave
// a straight-in shot that pots without noise (greedy's list, played at its fixed speed)?
struct Leaves {
  bool kept = false;
  bool next_pot = false;
};

Leaves replay(const rules::GameState& s, const rules::GameShot& shot) {
  physics::Simulator sim;
  physics::Rng rng(1);
  rules::GameState after = s;
  const rules::ShotReport r = rules::executeShot(after, shot, sim, rng);
  Leaves out;
  out.kept = r.result == rules::ShotResult::kOk &&
             after.cur_player_started == s.cur_player_started &&
             after.turn_type == rules::TurnType::kNormal;
  if (!out.kept) return out;
  const physics::Ball* cue = after.table.find(physics::kCueBall);
  for (const agent::GhostShot& g :
       agent::ghostShots(after.table, cue->pos, agent::legalTargets(after))) {
    rules::GameShot next;
    next.ball = g.ball;
    next.pocket = g.pocket;
    const auto legal = agent::planner::legalParams(
        after.table, {0.0, 0.0, 5.0, g.phi, agent::GreedyPlayer::kSpeed}, 5.0);
    if (!legal) continue;
    next.params = *legal;
    rules::GameState t = after;
    physics::Rng rng2(1);
    if (rules::executeShot(t, next, sim, rng2).result == rules::ShotResult::kOk &&
        t.cur_player_started == after.cur_player_started) {
      out.next_pot = true;
      break;
    }
  }
  return out;
}

}  // namespace

TEST_CASE(
    "position speeds: the cue ball stops where the next ball pots more often than on the grid",
    "[agent][planner][position]") {
  const PlannerParams params;
  agent::planner::Scratch scratch;
  int position_n = 0, position_kept = 0, position_next = 0;
  int grid_n = 0, grid_next = 0;
  std::set<long> speeds;  // mm/s: the position speeds are not the grid's
  for (const rules::GameState& s : cli::generatePositions(30, 7)) {
    if (rules::isPositionRequired(s)) continue;
    const std::uint32_t targets = agent::planner::targetMask(s);
    const agent::planner::Evaluator evaluator(params, s, physics::Noise::fastfiz(1.0));
    agent::position::ShapeZones zones;
    agent::position::ShapeZoneOptions zo;
    zo.pocketable = targets | agent::shots::ballBit(physics::kEightBall);
    zones.compute(s.table, zo);
    agent::shots::ShotGenerator gen;
    agent::shots::ShotOptions so;
    so.pocketable = so.first_hit = targets;
    const auto& shots = gen.generate(s.table, so);
    for (std::size_t c = 0; c < shots.size() && c < 4; ++c) {
      agent::planner::PositionInput in;
      in.aim.placed = &s;
      in.aim.evaluator = &evaluator;
      in.zones = &zones;
      in.exclude = agent::shots::ballBit(physics::kEightBall);
      const auto pv =
          agent::planner::positionVariants(in, shots[c], static_cast<int>(c), 0.0, 0.0, scratch);
      for (const auto& v : pv.variants) {
        if (!v) continue;
        CHECK(v->position);
        ++position_n;
        speeds.insert(std::lround(v->shot.params.v * 1000.0));
        const Leaves l = replay(s, v->shot);
        position_kept += l.kept;
        position_next += l.next_pot;
      }
      for (const double speed : params.speeds) {
        const auto v = agent::planner::aimCandidate(in.aim, shots[c], static_cast<int>(c), 0.0, 0.0,
                                                    speed, scratch);
        if (!v) continue;
        ++grid_n;
        grid_next += replay(s, v->shot).next_pot;
      }
    }
  }
  const double position_rate = double(position_next) / std::max(1, position_n);
  const double grid_rate = double(grid_next) / std::max(1, grid_n);
  INFO("position variants " << position_n << ": kept " << position_kept << ", next pot "
                            << position_next << " (" << position_rate << "); grid " << grid_n
                            << ": next pot " << grid_next << " (" << grid_rate << ")");
  REQUIRE(position_n >= 20);
  CHECK(position_kept == position_n);  // every one was aimed to pot without noise
  CHECK(speeds.size() > params.speeds.size());
  // Measured at this commit: 34 of 37 (0.92) against 211 of 328 (0.64).
  CHECK(position_rate > grid_rate + 0.15);
}

TEST_CASE("ball in hand: half the spots are the shape zones' best points, for different balls",
          "[agent][planner][position]") {
  agent::planner::Scratch scratch;
  int tables = 0, spots_checked = 0, spots_potting = 0, multi_ball = 0;
  for (rules::GameState s : cli::generatePositions(30, 9)) {
    s.turn_type = rules::TurnType::kBallInHand;
    const std::uint32_t targets = agent::planner::targetMask(s);
    physics::TableState off = s.table;
    off.find(physics::kCueBall)->state = physics::BallState::kNotInPlay;
    agent::position::ShapeZones zones;
    agent::position::ShapeZoneOptions zo;
    zo.pocketable = targets;
    zones.compute(off, zo);
    const auto best = zones.placement();
    if (!best) continue;
    ++tables;
    const auto spots = agent::planner::placementSpots(s, targets, 6, scratch);
    REQUIRE(spots.size() == 6);
    CHECK(norm(spots.front() - best->point) < 1e-12);  // the zones' own best point leads
    std::set<physics::BallId> balls;
    for (std::size_t i = 0; i < 3; ++i) {
      CHECK(agent::planner::validPlacement(s, spots[i]));
      rules::GameState placed = s;
      placed.turn_type = rules::TurnType::kNormal;
      placed.table.setBall(physics::kCueBall, physics::BallState::kStationary, spots[i]);
      // From a zone spot the zone's straight-in shot exists and pots (greedy's list, simulated).
      const auto ghost = agent::ghostShots(placed.table, spots[i], agent::legalTargets(placed));
      ++spots_checked;
      for (const agent::GhostShot& g : ghost) {
        rules::GameShot shot;
        shot.ball = g.ball;
        shot.pocket = g.pocket;
        const auto legal =
            agent::planner::legalParams(placed.table, {0.0, 0.0, 5.0, g.phi, 2.0}, 5.0);
        if (!legal) continue;
        shot.params = *legal;
        rules::GameState t = placed;
        physics::Simulator sim;
        physics::Rng rng(1);
        if (rules::executeShot(t, shot, sim, rng).result == rules::ShotResult::kOk &&
            t.cur_player_started == placed.cur_player_started) {
          ++spots_potting;
          balls.insert(g.ball);
          break;
        }
      }
    }
    multi_ball += balls.size() >= 2;
  }
  INFO(tables << " tables, " << spots_potting << " of " << spots_checked
              << " zone spots pot straight in; " << multi_ball << " tables with 2+ balls");
  REQUIRE(tables >= 20);
  CHECK(spots_potting >= 0.9 * spots_checked);
  CHECK(multi_ball >= tables / 2);
}
