// The baseline players: conceder, random and greedy (issue 4). greedy is the baseline every
// later player must beat.
#pragma once

#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include "agent/player.h"
#include "physics/simulator.h"
#include "physics/vec.h"
#include "rules/game_state.h"

namespace ghostball::agent {

// Concedes whenever it may (every non-terminal state): the thesis's "Conceeder", the partner of
// the win-off-the-break test.
class ConcederPlayer final : public Player {
 public:
  std::string_view name() const override { return "conceder"; }
  rules::GameShot decide(const rules::GameState& state, const physics::Noise& noise,
                         const Clock& budget) override;

 protected:
  rules::GameShot breakShot(const rules::GameState&, const physics::Noise&, const Clock&) override {
    return concession();
  }
  rules::GameShot shot(const rules::GameState&, const physics::Noise&, const Clock&) override {
    return concession();
  }
};

// Legal random shots: parameters drawn until they pass physics::checkShotPreconditions (on the
// table with the cue placed), a uniform cue placement that is valid
// (physics::checkBallPlacement) and, on TT_BREAK / TT_BEHIND_LINE, at y ≥ 1.677; a random call
// (an object ball in play and a pocket, or 16/6); a random allowed decision on decision turns.
class RandomPlayer final : public Player {
 public:
  explicit RandomPlayer(std::uint64_t seed) : rng_(seed) {}
  std::string_view name() const override { return "random"; }

 protected:
  rules::GameShot breakShot(const rules::GameState& state, const physics::Noise& noise,
                            const Clock& budget) override;
  rules::GameShot shot(const rules::GameState& state, const physics::Noise& noise,
                       const Clock& budget) override;
  rules::GameShot decision(const rules::GameState& state, const Clock& budget) override;

 private:
  double uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng_);
  }
  physics::Vec2 placement(const rules::GameState& state);
  std::mt19937_64 rng_;
};

// One straight-in candidate: hit `ball` with the cue ball through the ghost-ball position so
// that it runs to `pocket`.
struct GhostShot {
  physics::BallId ball = physics::kUnknownBall;
  physics::Pocket pocket = physics::Pocket::kUnknown;
  physics::Vec2 cue;    // m, the cue ball's position
  physics::Vec2 ghost;  // m, the cue ball's centre at contact
  double phi = 0.0;     // degrees, [0, 360)
  double cut = 0.0;     // degrees, the cut angle
  double margin = 0.0;  // rad, the score (larger is easier): pocket window × cut, see .cpp
};

// The balls the shooter may legally aim at first and call (8-ball: its group, any object ball
// but the 8 on an open table, the 8 when the group is cleared; 9-ball: the lowest ball).
std::vector<physics::BallId> legalTargets(const rules::GameState& state);

// Every unobstructed straight-in candidate from `cue` on `table` for `targets`, best first.
std::vector<GhostShot> ghostShots(const physics::TableState& table, physics::Vec2 cue,
                                  const std::vector<physics::BallId>& targets);

// The best straight-in ghost-ball shot by pocket-window margin at a fixed speed, each candidate
// checked by one noiseless simulation and rules::judgeShot (the first one that pockets legally
// is played; in 9-ball the lowest ball's straight-in shots, after the 9 by combination when it
// lines up); a naive ball-in-hand placement (the cue put behind an object ball on the line to a
// pocket, or the best point of a grid); a legal break (FastFiz's default break, checked).
class GreedyPlayer final : public Player {
 public:
  static constexpr double kSpeed = 2.5;  // m/s, the fixed cue speed of every pot attempt
  static constexpr int kMaxChecks = 12;  // simulations per decision at most
  static constexpr std::size_t kMaxCombinationChecks = 2;  // 9-ball: 9 combinations tried first
  std::string_view name() const override { return "greedy"; }

 protected:
  rules::GameShot breakShot(const rules::GameState& state, const physics::Noise& noise,
                            const Clock& budget) override;
  rules::GameShot shot(const rules::GameState& state, const physics::Noise& noise,
                       const Clock& budget) override;

 private:
  // Placement for ball in hand (or behind the line); nullopt when the cue is not placed.
  std::optional<physics::Vec2> placeCue(const rules::GameState& state,
                                        const std::vector<physics::BallId>& targets);
  physics::Simulator sim_;
};

// 9-ball combinations on the 9: the cue ball sends `lowest` into the 9's ghost ball for a pocket,
// both paths and the 9's run unobstructed; `ball` is the 9, `ghost` the lowest ball's ghost ball,
// best first. Empty when the 9 is the lowest or not on the table.
std::vector<GhostShot> nineBallCombinations(const physics::TableState& table, physics::Vec2 cue,
                                            physics::BallId lowest);

// The cue parameters of a ghost shot at speed v with the lowest cue elevation (from 5° up) that
// passes the preconditions on `table`; nullopt if none does.
std::optional<physics::ShotParams> aimParams(const physics::TableState& table, double phi,
                                             double v);

}  // namespace ghostball::agent
