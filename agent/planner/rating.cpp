#include "agent/planner/rating.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <numbers>

#include "agent/shots/geometry.h"
#include "physics/constants.h"

namespace ghostball::agent::planner {
namespace {

using physics::Ball;
using physics::BallId;
using physics::kBallRadius;
using physics::Vec2;

// A pocket window this wide (degrees, seen from the ball) makes a ball easy: difficulty 0 on the
// window side. About the widest window of a ball a diamond from a corner pocket.
constexpr double kEasyWindowDeg = 6.0;
// Balls whose centres are closer than this crowd each other (m): one ball diameter of gap.
constexpr double kClusterDistance = 4.0 * kBallRadius;
constexpr double kWindowShare = 0.7;  // the rest of the difficulty is the cluster share

bool inGroup(BallId id, bool solids) {
  return solids ? (id >= 1 && id <= 7) : (id >= 9 && id <= 15);
}

}  // namespace

std::uint32_t targetMask(rules::GameType game, const physics::TableState& table, bool open_table,
                         bool solids) {
  std::uint32_t mask = 0;
  if (game == rules::GameType::kNineBall) {
    for (const Ball& b : table) {
      if (b.id == physics::kCueBall || !physics::isInPlay(b.state)) continue;
      if (mask == 0 || shots::ballBit(b.id) < mask) mask = shots::ballBit(b.id);
    }
    return mask;
  }
  bool eight = false;
  for (const Ball& b : table) {
    if (b.id == physics::kCueBall || !physics::isInPlay(b.state)) continue;
    if (b.id == physics::kEightBall) {
      eight = true;
      continue;
    }
    if (open_table || inGroup(b.id, solids)) mask |= shots::ballBit(b.id);
  }
  if (mask == 0 && !open_table && eight) mask = shots::ballBit(physics::kEightBall);
  return mask;
}

std::uint32_t objectBallMask(const physics::TableState& table) {
  std::uint32_t mask = 0;
  for (const Ball& b : table) {
    if (b.id != physics::kCueBall && physics::isInPlay(b.state)) mask |= shots::ballBit(b.id);
  }
  return mask;
}

std::uint32_t nextLowestMask(const physics::TableState& table) {
  const std::uint32_t all = objectBallMask(table);
  const std::uint32_t lowest = all & (~all + 1u);
  const std::uint32_t rest = all & ~lowest;
  return lowest | (rest & (~rest + 1u));
}

bool hooked(const physics::TableState& table, Vec2 cue, BallId ball) {
  const Ball* target = table.find(ball);
  if (target == nullptr || !physics::isInPlay(target->state)) return false;
  const Vec2 d = target->pos - cue;
  const double dist = norm(d);
  if (dist < 2.0 * kBallRadius + 1e-9) return false;  // touching: it can be hit
  const Vec2 u = d / dist;
  const Vec2 n{-u.y, u.x};
  // Contacts from a thin hit on one side to the other: the cue ball's centre at contact lies
  // 2R from the target's, offset `f`·2R across the line of centres.
  for (const double f : {0.0, 0.35, -0.35, 0.7, -0.7, 0.92, -0.92}) {
    const double across = 2.0 * kBallRadius * f;
    const double along = std::sqrt(4.0 * kBallRadius * kBallRadius - across * across);
    const Vec2 contact = target->pos + n * across - u * along;
    const Vec2 path = contact - cue;
    const double len2 = normSquared(path);
    bool clear = true;
    for (const Ball& o : table) {
      if (o.id == ball || o.id == physics::kCueBall || !physics::isInPlay(o.state)) continue;
      const double t = len2 > 0.0 ? std::clamp(dot(o.pos - cue, path) / len2, 0.0, 1.0) : 0.0;
      if (normSquared(o.pos - (cue + path * t)) < 4.0 * kBallRadius * kBallRadius) {
        clear = false;
        break;
      }
    }
    if (clear) return false;
  }
  return true;
}

std::uint32_t targetMask(const rules::GameState& s) {
  return targetMask(s.game_type, s.table, s.open_table, s.solids);
}

double noiseScale(const physics::Noise& noise) {
  return noise.sigma.phi / physics::kFastFizSigmas.phi;
}

double positionSigmaScale(const PlannerParams& params, const physics::Noise& noise) {
  const double k = noiseScale(noise);
  // Without noise there is no aiming error to model: A then rates position as at x1, where its
  // sigma was tuned (x0 over 200 games: 199 with this, 197 with the x0.5 sigma).
  if (k <= 0.0) return 1.0;
  return std::clamp(k, params.position_sigma_min_scale, params.position_sigma_max_scale);
}

Evaluator::Evaluator(const PlannerParams& params, const rules::GameState& before,
                     const physics::Noise& noise)
    : params_(params),
      game_(before.game_type),
      position_sigma_deg_(params.position_sigma_deg * positionSigmaScale(params, noise)) {
  const shots::Obstacles obstacles = shots::obstaclesOf(before.table);
  for (const Ball& b : before.table) {
    if (b.id >= physics::kMaxBalls) continue;
    before_pos_[b.id] = b.pos;
    if (b.id != physics::kCueBall && physics::isInPlay(b.state)) {
      before_in_play_ |= shots::ballBit(b.id);
      BallWindows& w = windows_[b.id];
      before_[b.id] = difficulty(before.table, obstacles, b, nullptr, w.window);
      for (const shots::PocketMouth& m : shots::pocketMouths()) {
        w.wedge[static_cast<std::size_t>(m.pocket)] = shots::pocketWedge(b.pos, m.pocket, false);
      }
    }
  }
}

double Evaluator::difficulty(const physics::TableState& table, const shots::Obstacles& obstacles,
                             const Ball& ball, const Moved* moved,
                             std::array<std::optional<shots::AngleWindow>, 6>& found) const {
  // The windows before the shot still hold where the ball itself stands where it stood and no
  // ball that moved blocks any part of them, before or after (the cue ball never counts).
  const BallWindows* before = moved != nullptr && stoodStill(ball) ? &windows_[ball.id] : nullptr;
  double widest = 0.0;
  for (const shots::PocketMouth& m : shots::pocketMouths()) {
    const auto k = static_cast<std::size_t>(m.pocket);
    bool still = before != nullptr;
    if (still && before->wedge[k]) {
      for (int i = 0; i < moved->count && still; ++i) {
        still = !shots::blockedPart(*before->wedge[k], ball.pos,
                                    moved->pos[static_cast<std::size_t>(i)]);
      }
    }
    found[k] =
        still ? before->window[k]
              : shots::pocketWindow(ball.pos, m.pocket, obstacles,
                                    shots::ballBit(ball.id) | shots::ballBit(physics::kCueBall),
                                    position::kKnownMinWidth);
    if (found[k]) widest = std::max(widest, found[k]->marginDegrees());
  }
  int crowd = 0;
  for (const Ball& o : table) {
    if (o.id == ball.id || o.id == physics::kCueBall || !physics::isInPlay(o.state)) continue;
    if (norm(o.pos - ball.pos) < kClusterDistance) ++crowd;
  }
  const double window_part = 1.0 - std::min(1.0, widest / kEasyWindowDeg);
  const double cluster_part = std::min(1.0, crowd / 2.0);
  return kWindowShare * window_part + (1.0 - kWindowShare) * cluster_part;
}

double Evaluator::position(const physics::TableState& table, Vec2 cue, std::uint32_t mask,
                           Scratch& scratch, const position::KnownWindows* known) const {
  if (mask == 0) return 0.0;
  position::PixelOptions o;
  o.pocketable = mask;
  scratch.rater.reset(table, o, known);
  const position::PixelCell c = scratch.rater.rate(cue);
  const double sigma = std::numbers::sqrt2 * position_sigma_deg_;
  const double direct = c.margin_deg > 0.0f ? std::erf(c.margin_deg / sigma) : 0.0;
  if (direct >= params_.position_indirect_below) return direct;
  // `table` holds the cue ball at `cue` (the callers rate a cue ball at rest on it).
  shots::ShotOptions indirect;
  indirect.depth = params_.max_object_balls;
  indirect.direct = !params_.allow_rails;
  indirect.pocketable = game_ == rules::GameType::kNineBall ? objectBallMask(table) : mask;
  indirect.first_hit = mask;
  indirect.min_margin_deg = params_.min_margin_deg;
  const std::vector<shots::Shot>& shots = scratch.position_generator.generate(table, indirect);
  if (shots.empty()) return direct;  // easiest first
  return std::max(direct,
                  std::erf(shots.front().margin_deg * params_.position_indirect_scale / sigma));
}

Outcome Evaluator::simulate(const rules::GameState& placed, const rules::GameShot& shot,
                            const physics::ShotParams& executed, Scratch& scratch) const {
  Outcome out;
  physics::TableState post = placed.table;
  const physics::ShotOutcome sim = scratch.sim.simulate(post, executed);
  if (!sim.ok()) {
    out.impossible = true;
    // Servers resubmit an impossible shot with fresh noise; rating it as a lost turn is a
    // pessimistic stand-in that steers away from parameters noise often makes illegal.
    out.value = params_.value_lost_turn;
    return out;
  }
  const rules::Verdict v = rules::judgeShot(placed, shot, sim.summary, post);
  for (int i = 0; i < sim.summary.num_pocketed; ++i) {
    const physics::PocketedBall& pb = sim.summary.pocketed[static_cast<std::size_t>(i)];
    if (pb.ball == physics::kCueBall) continue;
    out.first_pocketed = pb.ball;
    out.first_pocket = pb.pocket;
    break;
  }
  const Ball* cue = post.find(physics::kCueBall);
  const bool cue_in_play = cue != nullptr && physics::isInPlay(cue->state);
  if (cue_in_play) out.cue_rest = cue->pos;
  if (v.game_over) {
    out.won = v.shooter_wins;
    out.lost = !v.shooter_wins;
    out.kept = v.shooter_wins;
    out.value = v.shooter_wins ? params_.value_win : params_.value_loss;
    return out;
  }
  if (v.foul) {
    out.foul = true;
    out.value = params_.value_foul;
    return out;
  }
  const PlannerParams& p = params_;
  const bool shooter_solids = v.open_table ? placed.solids : v.shooter_solids;
  const std::uint32_t own = targetMask(game_, post, v.open_table, shooter_solids);
  const std::uint32_t opp = game_ == rules::GameType::kNineBall
                                ? own
                                : targetMask(game_, post, v.open_table, !shooter_solids);
  const shots::Obstacles obstacles = shots::obstaclesOf(post);
  Moved moved_balls;
  scratch.windows.balls = 0;
  std::uint32_t stayed = 0;  // on the table before and after, where they were
  for (const Ball& b : post) {
    if (b.id == physics::kCueBall || b.id >= physics::kMaxBalls) continue;
    if (!physics::isInPlay(b.state)) continue;
    if (stoodStill(b)) {
      stayed |= shots::ballBit(b.id);
      continue;
    }
    moved_balls.pos[static_cast<std::size_t>(moved_balls.count++)] = b.pos;
  }
  for (BallId id = 1; id < physics::kMaxBalls; ++id) {
    const std::uint32_t bit = shots::ballBit(id);
    if ((before_in_play_ & bit) != 0 && (stayed & bit) == 0) {
      moved_balls.pos[static_cast<std::size_t>(moved_balls.count++)] = before_pos_[id];
    }
  }
  // 9-ball: every ball left is the shooter's to run in turn (D, F: a cluster broken up now is a
  // ball made easy later), and the opponent's when the turn passes (E). 8-ball: the groups.
  const bool nine = game_ == rules::GameType::kNineBall;
  const std::uint32_t own_balls = nine ? objectBallMask(post) : own;
  // D, E, F over the balls still on the table; C over the pocketed ones.
  double own_sum = 0.0, opp_sum = 0.0, moved = 0.0, pocketed = 0.0;
  double eight_open = 0.0;  // term G
  int own_n = 0, opp_n = 0;
  for (const Ball& b : post) {
    if (b.id == physics::kCueBall || b.id >= physics::kMaxBalls) continue;
    if (!physics::isInPlay(b.state)) {
      if (sim.summary.wasPocketed(b.id)) pocketed += before_[b.id];
      continue;
    }
    const double d = difficulty(post, obstacles, b, &moved_balls, scratch.windows.window[b.id]);
    scratch.windows.balls |= shots::ballBit(b.id);
    const bool eight = game_ == rules::GameType::kEightBall && b.id == physics::kEightBall;
    if (eight) eight_open = 1.0 - d;
    const bool target = (own_balls & shots::ballBit(b.id)) != 0;
    if (target) {
      own_sum += d;
      ++own_n;
    } else if ((opp & shots::ballBit(b.id)) != 0) {
      opp_sum += d;
      ++opp_n;
    }
    // The 8 is the shooter's last ball whoever's group is left: opening it is the shooter's gain.
    const bool mine = target || eight;
    if (norm(b.pos - before_pos_[b.id]) > 1e-6)
      moved += mine ? before_[b.id] - d : d - before_[b.id];
  }
  const double term_d = own_n ? 1.0 - own_sum / own_n : 1.0;
  double term_e = opp_n ? opp_sum / opp_n : 0.0;
  if (nine) term_e = v.switch_sides && own_n ? own_sum / own_n : 0.0;
  if (v.switch_sides) {
    const double opp_position =
        cue_in_play ? position(post, out.cue_rest, opp, scratch, &scratch.windows) : 1.0;
    out.value = p.value_lost_turn + p.lambda_b * (1.0 - opp_position) + p.lambda_e * term_e;
    if (game_ == rules::GameType::kNineBall && cue_in_play && own != 0 &&
        hooked(post, out.cue_rest, static_cast<BallId>(std::countr_zero(own)))) {
      // Term H: a hook; the opponent (now on placed.fouls_opp fouls) must escape it legally.
      out.value += placed.fouls_opp >= 2 ? p.lambda_hook_two_fouls : p.lambda_hook;
    }
    return out;
  }
  out.kept = true;
  const double term_a =
      cue_in_play ? position(post, out.cue_rest, own, scratch, &scratch.windows) : 0.0;
  out.value = p.value_keep_turn + p.lambda_a * term_a + p.lambda_c * pocketed +
              p.lambda_d * term_d + p.lambda_e * term_e + p.lambda_f * moved +
              p.lambda_eight * eight_open;
  return out;
}

}  // namespace ghostball::agent::planner
