// GreedyPlayer: the best straight-in ghost-ball shot by pocket-window margin, on the planner's
// aiming geometry (agent/shots/geometry.h: pocket mouths, ghost balls, cut angles, clear paths).
#include <algorithm>
#include <cmath>

#include "agent/players.h"
#include "agent/shots/geometry.h"
#include "physics/constants.h"
#include "physics/preconditions.h"
#include "physics/table.h"
#include "rules/game.h"

namespace ghostball::agent {
namespace {

using physics::BallId;
using physics::kBallRadius;
using physics::Pocket;
using physics::Vec2;

using shots::cutAngle;
using shots::ghostBallAlong;
using shots::Obstacles;
using shots::PocketMouth;

constexpr double R = kBallRadius;
constexpr double W = physics::kTableWidth;
constexpr double L = physics::kTableLength;
constexpr double kMaxCutDegrees = 75.0;
constexpr double kClearance = 2.0 * R + 1e-3;  // m, a ball closer than this to a path blocks it
constexpr BallId kNineBallId = 9;
constexpr double kMaxCombinationCutDegrees = 40.0;  // the lowest ball's cut onto the 9

Vec2 middle(const PocketMouth& m) {
  return (m.first + m.second) * 0.5;
}

bool onTable(Vec2 p, double y_min = R) {
  constexpr double m = 1e-6;
  return p.x >= R + m && p.x <= W - R - m && p.y >= y_min + m && p.y <= L - R - m;
}

bool pathClear(const Obstacles& obstacles, Vec2 a, Vec2 b, BallId skip1, BallId skip2) {
  return shots::segmentClear(a, b, obstacles, shots::ballBit(skip1) | shots::ballBit(skip2),
                             kClearance);
}

double degrees(Vec2 v) {
  double deg = physics::radiansToDegrees(std::atan2(v.y, v.x));
  if (deg < 0.0) deg += 360.0;
  if (deg >= 360.0) deg -= 360.0;
  return deg;
}

bool behindLineRequired(const rules::GameState& s) {
  return s.turn_type == rules::TurnType::kBreak || s.turn_type == rules::TurnType::kBehindLine;
}

bool group(BallId id, bool solids) {
  return solids ? (id >= 1 && id <= 7) : (id >= 9 && id <= 15);
}

rules::GameShot makeShot(const physics::ShotParams& p, Vec2 cue, BallId ball, Pocket pocket) {
  rules::GameShot s;
  s.params = p;
  s.cue_x = cue.x;
  s.cue_y = cue.y;
  s.ball = ball;
  s.pocket = pocket;
  return s;
}

// One noiseless simulation of `shot` and the referee's verdict on it.
struct Check {
  bool simulated = false;
  rules::Verdict verdict;
};
Check check(physics::Simulator& sim, const rules::GameState& state, rules::GameShot shot) {
  Check c;
  rules::GameState placed = state;
  shot.time_spent = 0.0;
  physics::Rng rng(1);
  const rules::ShotReport r = rules::prepareShot(placed, shot, rules::Ruleset::kFastFiz, rng);
  if (!r.needs_physics) return c;
  physics::TableState post = placed.table;
  const physics::ShotOutcome out = sim.simulate(post, shot.params);
  if (!out.ok()) return c;
  c.simulated = true;
  c.verdict = rules::judgeShot(placed, shot, out.summary, post);
  return c;
}

bool pocketsLegally(const Check& c) {
  if (!c.simulated) return false;
  if (c.verdict.game_over) return c.verdict.shooter_wins;
  return !c.verdict.foul && !c.verdict.switch_sides;
}

}  // namespace

std::vector<BallId> legalTargets(const rules::GameState& state) {
  std::vector<BallId> out;
  const physics::TableState& t = state.table;
  if (state.game_type == rules::GameType::kNineBall) {
    BallId lowest = physics::kUnknownBall;
    for (const physics::Ball& b : t) {
      if (b.id != physics::kCueBall && physics::isInPlay(b.state)) lowest = std::min(lowest, b.id);
    }
    if (lowest != physics::kUnknownBall) out.push_back(lowest);
    return out;
  }
  for (const physics::Ball& b : t) {
    if (b.id == physics::kCueBall || b.id == physics::kEightBall || !physics::isInPlay(b.state)) {
      continue;
    }
    if (state.open_table || group(b.id, state.solids)) out.push_back(b.id);
  }
  if (out.empty() && !state.open_table) {
    const physics::Ball* eight = t.find(physics::kEightBall);
    if (eight != nullptr && physics::isInPlay(eight->state)) out.push_back(physics::kEightBall);
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<GhostShot> ghostShots(const physics::TableState& table, Vec2 cue,
                                  const std::vector<BallId>& targets) {
  std::vector<GhostShot> out;
  const Obstacles obstacles = shots::obstaclesOf(table);
  for (BallId id : targets) {
    const physics::Ball* ball = table.find(id);
    if (ball == nullptr || !physics::isInPlay(ball->state)) continue;
    const Vec2 p = ball->pos;
    for (const PocketMouth& w : shots::pocketMouths()) {
      const Vec2 mid = middle(w);
      const Vec2 to_pocket = mid - p;
      const double dist = norm(to_pocket);
      if (dist < 1e-9) continue;
      const Vec2 u = to_pocket / dist;
      const Vec2 ghost = ghostBallAlong(p, u);
      if (!onTable(ghost)) continue;
      const Vec2 aim = ghost - cue;
      const double aim_len = norm(aim);
      if (aim_len < 1e-6) continue;
      const double cut = physics::radiansToDegrees(cutAngle(aim, u));
      if (cut > kMaxCutDegrees) continue;
      if (!pathClear(obstacles, cue, ghost, physics::kCueBall, id)) continue;
      if (!pathClear(obstacles, p, mid, physics::kCueBall, id)) continue;
      // The window's half-angle as seen from the ball (the smaller side), scaled down by the
      // cut (a cut magnifies aiming error) and by the cue's travel to the ghost position.
      const double window =
          std::min(cutAngle(to_pocket, w.first - p), cutAngle(to_pocket, w.second - p));
      GhostShot g;
      g.ball = id;
      g.pocket = w.pocket;
      g.cue = cue;
      g.ghost = ghost;
      g.phi = degrees(aim);
      g.cut = cut;
      g.margin = window * std::cos(physics::degreesToRadians(cut)) / (1.0 + aim_len);
      out.push_back(g);
    }
  }
  std::sort(out.begin(), out.end(),
            [](const GhostShot& a, const GhostShot& b) { return a.margin > b.margin; });
  return out;
}

std::vector<GhostShot> nineBallCombinations(const physics::TableState& table, Vec2 cue,
                                            BallId lowest) {
  std::vector<GhostShot> out;
  const physics::Ball* first = table.find(lowest);
  const physics::Ball* nine = table.find(kNineBallId);
  if (lowest == kNineBallId || first == nullptr || nine == nullptr ||
      !physics::isInPlay(first->state) || !physics::isInPlay(nine->state)) {
    return out;
  }
  const Obstacles obstacles = shots::obstaclesOf(table);
  for (const PocketMouth& w : shots::pocketMouths()) {
    const Vec2 mid = middle(w);
    const Vec2 to_pocket = mid - nine->pos;
    const double dist = norm(to_pocket);
    if (dist < 1e-9) continue;
    const Vec2 u9 = to_pocket / dist;
    const Vec2 ghost9 = ghostBallAlong(nine->pos, u9);  // where the lowest must meet the 9
    const Vec2 run = ghost9 - first->pos;
    const double run_len = norm(run);
    if (run_len < 1e-6 || !onTable(ghost9)) continue;
    const Vec2 u1 = run / run_len;
    const double cut9 = physics::radiansToDegrees(cutAngle(run, u9));
    if (cut9 > kMaxCombinationCutDegrees) continue;
    const Vec2 ghost1 = ghostBallAlong(first->pos, u1);  // the cue ball's centre at first contact
    if (!onTable(ghost1)) continue;
    const Vec2 aim = ghost1 - cue;
    const double aim_len = norm(aim);
    if (aim_len < 1e-6) continue;
    const double cut1 = physics::radiansToDegrees(cutAngle(aim, u1));
    if (cut1 > kMaxCutDegrees) continue;
    if (!pathClear(obstacles, cue, ghost1, physics::kCueBall, lowest)) continue;
    if (!pathClear(obstacles, first->pos, ghost9, lowest, kNineBallId)) continue;
    if (!pathClear(obstacles, nine->pos, mid, physics::kCueBall, kNineBallId)) continue;
    const double window = std::min(cutAngle(to_pocket, w.first - nine->pos),
                                   cutAngle(to_pocket, w.second - nine->pos));
    GhostShot g;
    g.ball = kNineBallId;
    g.pocket = w.pocket;
    g.cue = cue;
    g.ghost = ghost1;
    g.phi = degrees(aim);
    g.cut = cut1;
    // A combination multiplies the two cuts' aiming errors and the two travels.
    g.margin = window * std::cos(physics::degreesToRadians(cut1)) *
               std::cos(physics::degreesToRadians(cut9)) / ((1.0 + aim_len) * (1.0 + run_len));
    out.push_back(g);
  }
  std::sort(out.begin(), out.end(),
            [](const GhostShot& a, const GhostShot& b) { return a.margin > b.margin; });
  return out;
}

std::optional<physics::ShotParams> aimParams(const physics::TableState& table, double phi,
                                             double v) {
  for (double theta : {5.0, 10.0, 15.0, 20.0, 30.0, 40.0, 50.0, 60.0}) {
    const physics::ShotParams p{0.0, 0.0, theta, phi, v};
    if (physics::checkShotPreconditions(table, p) == 0) return p;
  }
  return std::nullopt;
}

std::optional<Vec2> GreedyPlayer::placeCue(const rules::GameState& state,
                                           const std::vector<BallId>& targets) {
  if (!rules::isPositionRequired(state)) return std::nullopt;
  const double y_min = behindLineRequired(state) ? physics::kHeadStringY : R;
  const auto valid = [&](Vec2 p) {
    if (!onTable(p, y_min)) return false;
    physics::TableState t = state.table;
    t.setBall(physics::kCueBall, physics::BallState::kStationary, p);
    return physics::checkBallPlacement(t) == 0;
  };
  std::vector<Vec2> spots;
  // Straight in: behind each target on its line to each pocket.
  for (BallId id : targets) {
    const physics::Ball* b = state.table.find(id);
    if (b == nullptr) continue;
    for (const PocketMouth& w : shots::pocketMouths()) {
      const Vec2 d = middle(w) - b->pos;
      const double n = norm(d);
      if (n < 1e-9) continue;
      for (double back : {0.12, 0.25, 0.45}) spots.push_back(b->pos - d * ((2.0 * R + back) / n));
    }
  }
  // A coarse grid for what the lines miss (and for behind the line).
  for (int i = 1; i <= 7; ++i) {
    for (int j = 1; j <= 15; ++j) {
      const Vec2 p{W * i / 8.0, y_min + (L - R - y_min) * j / 16.0};
      spots.push_back(p);
    }
  }
  double best = -1.0;
  std::optional<Vec2> best_spot;
  for (Vec2 p : spots) {
    if (!valid(p)) continue;
    physics::TableState t = state.table;
    t.setBall(physics::kCueBall, physics::BallState::kStationary, p);
    const std::vector<GhostShot> g = ghostShots(t, p, targets);
    const double score = g.empty() ? 0.0 : g.front().margin;
    if (score > best) {
      best = score;
      best_spot = p;
    }
  }
  if (!best_spot) best_spot = Vec2{0.5 * W, y_min + 0.05};
  return best_spot;
}

rules::GameShot GreedyPlayer::breakShot(const rules::GameState& state, const physics::Noise&,
                                        const Clock& budget) {
  Vec2 cue{0.5 * W, physics::kHeadStringY};
  const physics::Ball* c = state.table.find(physics::kCueBall);
  if (c != nullptr && physics::isInPlay(c->state) && c->pos.y >= physics::kHeadStringY &&
      onTable(c->pos, physics::kHeadStringY - 1e-6)) {
    cue = c->pos;
  }
  // FastFiz's default break, then small variations, each checked once: the first that keeps the
  // table (SR_OK) is played, else the first legal one.
  const bool nine = state.game_type == rules::GameType::kNineBall;
  std::optional<rules::GameShot> fallback;
  for (double v : {6.0, 7.0, 5.0, 8.0}) {
    for (double dphi : {0.0, 0.3, -0.3, 0.8, -0.8}) {
      const rules::GameShot s =
          makeShot({0.0, 0.0, 5.0, 270.0 + dphi, v}, cue, physics::kUnknownBall, Pocket::kUnknown);
      const Check r = check(sim_, state, s);
      if (!r.simulated) continue;
      if (!r.verdict.switch_sides && !r.verdict.game_over) return s;
      // 9-ball: the 9 down on the break wins (spec §10.5).
      if (nine && r.verdict.game_over && r.verdict.shooter_wins) return s;
      if (!fallback && !r.verdict.foul) fallback = s;
      if (budget.remainingSeconds() < 0.05) break;
    }
  }
  if (fallback) return *fallback;
  return makeShot({0.0, 0.0, 5.0, 270.0, 6.0}, cue, physics::kUnknownBall, Pocket::kUnknown);
}

rules::GameShot GreedyPlayer::shot(const rules::GameState& state, const physics::Noise&,
                                   const Clock& budget) {
  const std::vector<BallId> targets = legalTargets(state);
  const std::optional<Vec2> placed = placeCue(state, targets);
  physics::TableState table = state.table;
  Vec2 cue{0.5 * W, physics::kHeadStringY};
  if (placed) {
    cue = *placed;
    table.setBall(physics::kCueBall, physics::BallState::kStationary, cue);
  } else if (const physics::Ball* c = table.find(physics::kCueBall); c != nullptr) {
    cue = c->pos;
  }

  std::vector<GhostShot> candidates = ghostShots(table, cue, targets);
  if (state.game_type == rules::GameType::kNineBall && targets.size() == 1) {
    // 9-ball: the 9 by combination off the lowest ball wins, so the ones that line up are tried
    // first (spec §10.5: any legal shot that drops the 9 wins).
    std::vector<GhostShot> combos = nineBallCombinations(table, cue, targets.front());
    if (combos.size() > kMaxCombinationChecks) combos.resize(kMaxCombinationChecks);
    candidates.insert(candidates.begin(), combos.begin(), combos.end());
  }
  int checks = 0;
  for (const GhostShot& g : candidates) {
    if (checks >= kMaxChecks || budget.remainingSeconds() < 0.05) break;
    const std::optional<physics::ShotParams> p = aimParams(table, g.phi, kSpeed);
    if (!p) continue;
    const rules::GameShot s = makeShot(*p, cue, g.ball, g.pocket);
    ++checks;
    if (pocketsLegally(check(sim_, state, s))) return s;
  }
  // Nothing drops: if the best candidate's check failed, play it anyway when it was at least not
  // a foul; otherwise hit a legal target full in the face (a poor safety), calling nothing.
  std::optional<rules::GameShot> first;
  for (BallId id : targets) {
    const physics::Ball* b = table.find(id);
    if (b == nullptr) continue;
    const std::optional<physics::ShotParams> p = aimParams(table, degrees(b->pos - cue), 1.5);
    if (!p) continue;
    const rules::GameShot s = makeShot(*p, cue, physics::kUnknownBall, Pocket::kUnknown);
    if (!first) first = s;
    if (checks >= kMaxChecks + 6 || budget.remainingSeconds() < 0.05) break;
    ++checks;
    const Check r = check(sim_, state, s);
    if (r.simulated && !r.verdict.foul) return s;
  }
  if (first) return *first;
  if (const std::optional<physics::ShotParams> p = aimParams(table, 90.0, 1.5)) {
    return makeShot(*p, cue, physics::kUnknownBall, Pocket::kUnknown);
  }
  return makeShot({0.0, 0.0, 60.0, 90.0, 1.5}, cue, physics::kUnknownBall, Pocket::kUnknown);
}

}  // namespace ghostball::agent
