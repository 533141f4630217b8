#include "agent/planner/placement.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "agent/shots/geometry.h"
#include "physics/constants.h"
#include "physics/preconditions.h"
#include "physics/table.h"

namespace ghostball::agent::planner {
namespace {

using physics::kBallRadius;
using physics::Vec2;
constexpr double W = physics::kTableWidth;
constexpr double L = physics::kTableLength;
constexpr double kMinSeparation = 0.05;            // m between two spots offered
constexpr double kBacks[] = {0.10, 0.22, 0.40};    // m of cue travel before the ghost ball
constexpr double kCutsDeg[] = {0.0, 12.0, -12.0};  // a slight cut lets the cue ball move on

bool behindLine(const rules::GameState& s) {
  return s.turn_type == rules::TurnType::kBreak || s.turn_type == rules::TurnType::kBehindLine;
}

}  // namespace

bool validPlacement(const rules::GameState& state, Vec2 cue) {
  constexpr double m = 1e-6;
  const double y_min = behindLine(state) ? physics::kHeadStringY : kBallRadius;
  // FastFiz accepts a cue ball on the head string itself (spec §10.2).
  const double y_low = behindLine(state) ? y_min : y_min + m;
  if (!(cue.x >= kBallRadius + m && cue.x <= W - kBallRadius - m && cue.y >= y_low &&
        cue.y <= L - kBallRadius - m)) {
    return false;
  }
  physics::TableState t = state.table;
  t.setBall(physics::kCueBall, physics::BallState::kStationary, cue);
  return physics::checkBallPlacement(t) == 0;
}

std::vector<Vec2> placementSpots(const rules::GameState& state, std::uint32_t targets, int count,
                                 Scratch& scratch) {
  std::vector<Vec2> spots;
  for (const physics::Ball& b : state.table) {
    if (b.id == physics::kCueBall || !physics::isInPlay(b.state)) continue;
    if ((targets & shots::ballBit(b.id)) == 0) continue;
    for (const shots::PocketMouth& m : shots::pocketMouths()) {
      const Vec2 mid = (m.first + m.second) * 0.5;
      const Vec2 d = mid - b.pos;
      const double n = norm(d);
      if (n < 1e-9) continue;
      const double to_pocket = std::atan2(d.y, d.x);
      const Vec2 ghost = b.pos - d * (2.0 * kBallRadius / n);
      for (const double cut : kCutsDeg) {
        const double back_dir = to_pocket + physics::degreesToRadians(cut) + std::numbers::pi;
        const Vec2 u{std::cos(back_dir), std::sin(back_dir)};
        for (const double back : kBacks) spots.push_back(ghost + u * back);
      }
    }
  }
  const double y_min = behindLine(state) ? physics::kHeadStringY : kBallRadius;
  for (int i = 1; i <= 7; ++i) {
    for (int j = 1; j <= 15; ++j) spots.push_back({W * i / 8.0, y_min + (L - y_min) * j / 16.0});
  }
  position::PixelOptions o;
  o.pocketable = targets;
  physics::TableState off = state.table;
  if (physics::Ball* c = off.find(physics::kCueBall)) c->state = physics::BallState::kNotInPlay;
  scratch.rater.reset(off, o);
  struct Scored {
    Vec2 p;
    double score;
  };
  std::vector<Scored> scored;
  for (const Vec2 p : spots) {
    if (!validPlacement(state, p)) continue;
    scored.push_back({p, scratch.rater.rate(p).margin_deg});
  }
  std::stable_sort(scored.begin(), scored.end(),
                   [](const Scored& a, const Scored& b) { return a.score > b.score; });
  std::vector<Vec2> out;
  for (const Scored& s : scored) {
    if (static_cast<int>(out.size()) >= count) break;
    bool near = false;
    for (const Vec2 q : out) near = near || norm(q - s.p) < kMinSeparation;
    if (!near) out.push_back(s.p);
  }
  return out;
}

}  // namespace ghostball::agent::planner
