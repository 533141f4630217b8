// The value of one simulated outcome (issue 8 item 3, thesis §4.3): the rules' verdict on the
// shot (a foul, a lost turn or a lost game is rated as such) and, for the turns that go on, the
// six-term rating A–F of eq. 4.2 with the weights of PlannerParams.
//
// Ball difficulty (the thesis's "ball rating", §4.3, higher = problem ball) is ours: the widest
// free pocket window of the ball (§2.1.1) against a saturation width, blended with how many
// balls crowd it (a cluster).
#pragma once

#include <array>
#include <cstdint>

#include "agent/planner/params.h"
#include "agent/position/crossing_zones.h"
#include "agent/position/cue_path.h"
#include "agent/position/pixel_rating.h"
#include "agent/position/shape_zones.h"
#include "agent/shots/geometry.h"
#include "agent/shots/step_tree.h"
#include "physics/noise.h"
#include "physics/rng.h"
#include "physics/simulator.h"
#include "rules/game.h"
#include "rules/game_state.h"

namespace ghostball::agent::planner {

// Per worker thread: reused for every simulated shot so the sampling loop does not allocate.
struct Scratch {
  physics::Simulator sim;
  position::PixelRater rater;
  physics::Rng rng{1};
  // Position play (position_speed.h): the strong probe's log and cue path, its crossing zones.
  physics::EventLog log;
  position::CuePath path;
  position::CrossingZones crossings;
  position::ShapeZones zones;      // ball-in-hand placement (placement.h)
  shots::ShotGenerator generator;  // depth 2's next shots (lookahead.h)
  // Term A's indirect shots (position_indirect_below): its own, since depth 2 rates outcomes
  // while it holds `generator`'s shots.
  shots::ShotGenerator position_generator;
  // The pocket windows the last simulated outcome's ball difficulties found, for its term A.
  position::KnownWindows windows;
};

// What happened in one simulated outcome.
struct Outcome {
  double value = 0.0;
  bool kept = false;  // the shooter keeps the turn (or wins)
  bool foul = false;
  bool impossible = false;  // the physics refused the (noisy) parameters: resubmitted by servers
  bool won = false;
  bool lost = false;
  physics::Vec2 cue_rest;  // m, where the cue ball stopped (if in play)
  // The first object ball that dropped and where (the sweep turns these into called pots).
  physics::BallId first_pocketed = physics::kUnknownBall;
  physics::Pocket first_pocket = physics::Pocket::kUnknown;
};

// Bit k set: ball k is a legal first hit / call for the player to shoot next, from the group
// state after a shot (8-ball: its group, any non-8 ball on an open table, the 8 once the group
// is cleared; 9-ball: the lowest ball).
std::uint32_t targetMask(rules::GameType game, const physics::TableState& table, bool open_table,
                         bool solids);
std::uint32_t targetMask(const rules::GameState& state);

// Bit k set: object ball k is in play (9-ball: any of them may drop on a legal shot).
std::uint32_t objectBallMask(const physics::TableState& table);
// The lowest and the second-lowest object balls in play, as bits (9-ball: the ball on and the
// one to play position for); 0 where there is none.
std::uint32_t nextLowestMask(const physics::TableState& table);
// A hook: no straight path of the cue ball at `cue` reaches any part of `ball` (the path's
// centre line sampled across the ball's width, every other ball in play an obstacle).
bool hooked(const physics::TableState& table, physics::Vec2 cue, physics::BallId ball);

// The game's noise as a multiple of E_FastFiz (φ's σ stands for all five; 0 without noise).
double noiseScale(const physics::Noise& noise);

// Term A's σ over position_sigma_deg for this noise (params.h).
double positionSigmaScale(const PlannerParams& params, const physics::Noise& noise);

class Evaluator {
 public:
  // `before`: the state the decision is made on (its ball difficulties feed term F); `noise`:
  // the game's, which sets term A's σ (params.h).
  Evaluator(const PlannerParams& params, const rules::GameState& before,
            const physics::Noise& noise);

  // Simulates `executed` (the shot's parameters, noise already applied) from `placed` (the
  // state prepareShot left for `shot`) and rates the result from the shooter's side.
  Outcome simulate(const rules::GameState& placed, const rules::GameShot& shot,
                   const physics::ShotParams& executed, Scratch& scratch) const;

  // The shooter's position term A for a cue ball at `cue` on `table` with targets `mask`.
  // `known`: pocket windows of `table` already found.
  double position(const physics::TableState& table, physics::Vec2 cue, std::uint32_t mask,
                  Scratch& scratch, const position::KnownWindows* known = nullptr) const;

  const PlannerParams& params() const { return params_; }

 private:
  // Where the balls stood before the shot and no longer stand as they did after it: the
  // positions a ball left or reached (at most two per object ball).
  struct Moved {
    std::array<physics::Vec2, 2 * physics::kMaxBalls> pos{};
    int count = 0;
  };
  // Whether object ball `ball` was on the table before the shot at exactly where it is now.
  bool stoodStill(const physics::Ball& ball) const {
    const physics::Vec2 then = before_pos_[ball.id];
    return (before_in_play_ & shots::ballBit(ball.id)) != 0 && then.x == ball.pos.x &&
           then.y == ball.pos.y;
  }
  // Also leaves the ball's window per pocket in `found` (pocketWindow's, the cue ball ignored).
  double difficulty(const physics::TableState& table, const shots::Obstacles& obstacles,
                    const physics::Ball& ball, const Moved* moved,
                    std::array<std::optional<shots::AngleWindow>, 6>& found) const;

  // Per ball id, its pocket windows before the shot (and the mouth as seen from it), so that
  // after a shot only the windows a moved ball can narrow or free are computed again. The same
  // obstacles block the same parts, so a kept window is the one pocketWindow would find, to the
  // bit.
  struct BallWindows {
    std::array<std::optional<shots::PocketWedge>, 6> wedge{};
    std::array<std::optional<shots::AngleWindow>, 6> window{};
  };

  const PlannerParams& params_;
  rules::GameType game_;
  double position_sigma_deg_;                        // term A's σ under this game's noise
  std::array<double, physics::kMaxBalls> before_{};  // difficulty per ball id before the shot
  std::array<physics::Vec2, physics::kMaxBalls> before_pos_{};
  std::uint32_t before_in_play_ = 0;  // ballBit per object ball on the table before the shot
  std::array<BallWindows, physics::kMaxBalls> windows_{};
};

}  // namespace ghostball::agent::planner
