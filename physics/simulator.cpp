#include "physics/simulator.h"

#include <gsl/gsl_poly.h>

#include <algorithm>
#include <bit>
#include <cassert>
#include <cmath>

#include "physics/collisions.h"
#include "physics/constants.h"
#include "physics/cue_strike.h"
#include "physics/motion.h"
#include "physics/preconditions.h"
#include "physics/quartic.h"

namespace ghostball::physics {
namespace {

constexpr double R = kBallRadius;

// Internal early exit for the POOLFIZ_ERROR and zero-vector failures (no heap, no throw).
struct Failure {
  ShotError error;
};

// §6.2: fixOverlap's test, evaluated left to right as FastFiz does: ((4R·R − dx²) − dy²).
// Near contact `4R² − |d|²` disagrees with it in the last bit.
bool overlapsFastFiz(Vec2 pi, Vec2 pj) {
  const double dx = pi.x - pj.x;
  const double dy = pi.y - pj.y;
  return 4.0 * R * R - dx * dx - dy * dy > 0.0;
}

}  // namespace

std::string_view shotErrorName(ShotError e) {
  switch (e) {
    case ShotError::kNone:
      return "OK";
    case ShotError::kInvalidCueParams:
      return "INVALID_CUE_PARAMS";
    case ShotError::kPoolfizError:
      return "POOLFIZ_ERROR";
    case ShotError::kZeroVector:
      return "ZERO_VECTOR";
  }
  return "UNKNOWN_ERROR";
}

void Simulator::push(double time, EventType type, int i, int j, std::uint8_t where, bool exact) {
  queue_[queue_size_++] = {
      time,  next_seq_++, type, static_cast<std::int8_t>(i), static_cast<std::int8_t>(j),
      where, exact};
}

Simulator::Pending Simulator::popEarliest() {
  // FastFiz takes the earliest time, the earliest insertion on a tie. An inexact time counts
  // as kLazyWindow earlier than it is, so that it is made exact before anything it could
  // precede or tie with is taken.
  for (;;) {
    int best = -1;
    double best_key = 0.0;
    for (int k = 0; k < queue_size_; ++k) {
      const Pending& p = queue_[k];
      const double key = p.exact ? p.time : p.time - kLazyWindow;
      if (best < 0 || key < best_key ||
          (key == best_key && (!p.exact || queue_[best].exact) && p.seq < queue_[best].seq)) {
        best = k;
        best_key = key;
      }
    }
    Pending& e = queue_[best];
    if (!e.exact) {
      const LazyRoot& lazy = lazy_roots_[e.i][e.j];
      double root = 0.0;
      if (!earliestRootGsl(lazy.coeffs, lazy.min_root, root)) {
        queue_[best] = queue_[--queue_size_];  // GSL sees no root after all: no event
        continue;
      }
      assert(std::fabs(lazy.base + root - e.time) <= kMaxRootError);
      e.time = lazy.base + root;
      e.exact = true;
      continue;
    }
    const Pending out = e;
    queue_[best] = queue_[--queue_size_];
    return out;
  }
}

void Simulator::removeInvolving(int ball) {
  int kept = 0;
  for (int k = 0; k < queue_size_; ++k) {
    if (queue_[k].i != ball && queue_[k].j != ball) queue_[kept++] = queue_[k];
  }
  queue_size_ = kept;
}

bool Simulator::fixOverlap(TableState& state, std::uint32_t moved) {
  // The previous call left no overlap, and balls that did not move cannot have created one,
  // so a read-only check of the pairs with a moved ball decides whether FastFiz's full
  // passes would change anything. Only then run them, exactly as FastFiz does.
  // Two balls can overlap only while their boxes meet (near_). Before the strike (every ball
  // "moved") near_ is not set up for resting pairs, so every pair is checked.
  bool any = exhaustive_;
  const std::uint32_t all = (1u << state.count) - 1u;
  if ((moved & all) == all) {
    for (int i = 0; i < state.count && !any; ++i) {
      if (!isInPlay(state.balls[i].state)) continue;
      for (int j = 0; j < i && !any; ++j) {
        any = isInPlay(state.balls[j].state) &&
              overlapsFastFiz(state.balls[i].pos, state.balls[j].pos);
      }
    }
  }
  // The test is symmetric in the two balls, so a pair of moved balls is checked once: from the
  // first of them, with the ones already visited taken out of the others' rows.
  std::uint32_t visited = 0;
  for (std::uint32_t rest = moved & all; rest != 0 && !any && (moved & all) != all;
       rest &= rest - 1) {
    const int i = std::countr_zero(rest);
    visited |= 1u << i;
    const Ball& bi = state.balls[i];
    if (!isInPlay(bi.state)) continue;
    for (std::uint32_t others = near_[i] & ~visited; others != 0; others &= others - 1) {
      const Ball& bj = state.balls[std::countr_zero(others)];
      if (isInPlay(bj.state) && overlapsFastFiz(bi.pos, bj.pos)) {
        any = true;
        break;
      }
    }
  }
  if (!any) return true;
  // A pass moves a ball by at most 15 × 1e-11 m, so within 100 passes only pairs closer than
  // 2R + 1e-7 m can ever overlap. Running FastFiz's passes over just those pairs, in its
  // loop order, performs the very same nudges in the same order.
  constexpr double kNear2 = (2.0 * R + 1e-7) * (2.0 * R + 1e-7);
  std::int8_t near_i[kMaxBalls * (kMaxBalls - 1) / 2];
  std::int8_t near_j[kMaxBalls * (kMaxBalls - 1) / 2];
  int near_count = 0;
  auto consider = [&](int i, int j) {
    if (!isInPlay(state.balls[j].state)) return;
    if (exhaustive_ || normSquared(state.balls[i].pos - state.balls[j].pos) < kNear2) {
      near_i[near_count] = static_cast<std::int8_t>(i);
      near_j[near_count] = static_cast<std::int8_t>(j);
      ++near_count;
    }
  };
  // Such pairs have meeting boxes, so once every row of near_ is set up (rows of balls resting
  // since the start are not) the pairs come from near_. Setting them up costs more than one scan
  // of every pair, so it is done from a shot's fourth repair on (breaks need dozens).
  if (!near_complete_ && !exhaustive_ && ++overlap_repairs_ > 3) {
    for (int k = 0; k < state.count; ++k) updateNear(state.count, k);
    near_complete_ = true;
  }
  for (int i = 0; i < state.count; ++i) {
    if (!isInPlay(state.balls[i].state)) continue;
    if (near_complete_) {
      for (std::uint32_t rest = near_[i] & ((1u << i) - 1u); rest != 0; rest &= rest - 1) {
        consider(i, std::countr_zero(rest));
      }
    } else {
      for (int j = 0; j < i; ++j) consider(i, j);
    }
  }
  for (int pass = 0; pass < kMaxOverlapPasses; ++pass) {
    bool overlapped = false;
    for (int k = 0; k < near_count; ++k) {
      Ball& bi = state.balls[near_i[k]];
      Ball& bj = state.balls[near_j[k]];
      if (!overlapsFastFiz(bi.pos, bj.pos)) continue;
      const Vec2 d = bi.pos - bj.pos;
      overlapped = true;
      bi.pos += d / norm(d) * kOverlapNudge;
      const Vec2 back = bj.pos - bi.pos;
      bj.pos += back / norm(back) * kOverlapNudge;
    }
    if (!overlapped) return true;
  }
  return false;
}

const Simulator::Friction& Simulator::friction(const TableState& state, int b) {
  Friction& f = friction_[b];
  if (friction_stamp_[b] != stamp_) {
    friction_stamp_[b] = stamp_;
    f.defined = frictionDirection(state.balls[b], f.direction, f.mu);
  }
  return f;
}

void Simulator::predictPair(const TableState& state, int i, int j, int b1, int b2) {
  const Ball& ball1 = state.balls[i];
  const Ball& ball2 = state.balls[j];
  if (!isInPlay(ball2.state)) return;
  const Box& box1 = boxes_[i];
  const Box& box2 = boxes_[j];
  if (!exhaustive_ && (box1.x_max < box2.x_min || box2.x_max < box1.x_min ||
                       box1.y_max < box2.y_min || box2.y_max < box1.y_min)) {
    return;  // the two paths never come within 2R (+1e-5 m) before either ball's horizon
  }
  const Friction& f1 = friction(state, i);
  if (!f1.defined) return;
  const Vec2 h1 = f1.direction;
  const double mu1 = f1.mu;
  // Bit-exact with FastFiz (checked against the fixture times): each ball's term of A is
  // (½ g μ)·ĥ, and the t² coefficient is summed per component, x first, left to right.
  Vec2 accel2;  // ½ g μ2·ĥ2
  if (isMoving(ball2.state)) {
    const Friction& f2 = friction(state, j);
    if (!f2.defined) return;
    accel2 = f2.direction * (0.5 * kGravity * f2.mu);
  }
  const Vec2 c = ball2.pos - ball1.pos;
  const Vec2 b = ball2.vel - ball1.vel;
  const Vec2 a = h1 * (0.5 * kGravity * mu1) - accel2;
  const double coeffs[5] = {c.x * c.x + c.y * c.y - 4.0 * R * R, 2.0 * dot(b, c),
                            b.x * b.x + 2.0 * a.x * c.x + b.y * b.y + 2.0 * a.y * c.y,
                            2.0 * dot(a, b), normSquared(a)};
  const bool separating = dot(ball1.pos - ball2.pos, ball1.vel - ball2.vel) > 0.0;
  const double min_root = separating ? kNearFutureEpsilon : 0.0;
  // A collision later than either ball's next own event never fires: that event removes it
  // first (§6.2). The margin keeps exact ties with FastFiz's queue order.
  const double horizon_abs = std::min(horizon_[i], horizon_[j]);
  const double horizon = horizon_abs - now_ + kHorizonMargin * (1.0 + std::fabs(horizon_abs));
  if (coeffs[4] == 0.0) return;  // GSL reports an error for a zero leading coefficient
  double root = 0.0;
  if (exhaustive_) {
    if (!earliestRootGsl(coeffs, min_root, root)) return;
    const bool same = (i == b1 && j == b2) || (i == b2 && j == b1);
    if (same && root < kNearFutureEpsilon) return;
    push(now_ + root, EventType::kBallCollision, i, j, 0);
    return;
  }
  if (horizon <= min_root) return;
  switch (scanForFirstRoot(coeffs, min_root, horizon, root)) {
    case RootScan::kNoRoot:
      return;
    case RootScan::kSimpleRoot:
      // Most predicted collisions never fire. Queue this one at the scan's root and let
      // GSL fix the exact FastFiz time only when it reaches the front of the queue.
      if (root > kLazyRootMinimum) {
        LazyRoot& lazy = lazy_roots_[i][j];
        for (int k = 0; k < 5; ++k) lazy.coeffs[k] = coeffs[k];
        lazy.base = now_;
        lazy.min_root = min_root;
        push(now_ + root, EventType::kBallCollision, i, j, 0, false);
        return;
      }
      break;
    case RootScan::kUndecided:
      break;
  }
  if (!earliestRootGsl(coeffs, min_root, root)) return;
  const bool same_pair = (i == b1 && j == b2) || (i == b2 && j == b1);
  if (same_pair && root < kNearFutureEpsilon) return;
  push(now_ + root, EventType::kBallCollision, i, j, 0);
}

namespace {

// Widens [lo, hi] to hold p + v τ + a τ² for τ in [0, T].
void extendOverPath(double& lo, double& hi, double p, double v, double a, double T) {
  auto include = [&](double tau) {
    const double x = p + v * tau + a * tau * tau;
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  };
  include(T);
  if (a != 0.0) {
    const double vertex = -v / (2.0 * a);
    if (vertex > 0.0 && vertex < T) include(vertex);
  }
}

}  // namespace

void Simulator::updateBox(const TableState& state, int b) {
  const Ball& ball = state.balls[b];
  // Covers the ball's analytic path (the motion model the quartic uses) from now to its
  // horizon, grown by R plus a slack far above rounding and the 1e-11 m overlap nudges.
  constexpr double kInf = 1e300;
  constexpr double kSlack = 5e-6;  // m
  Box& box = boxes_[b];
  box = {ball.pos.x, ball.pos.x, ball.pos.y, ball.pos.y};
  if (isMoving(ball.state)) {
    const Friction& f = friction(state, b);
    const Vec2 h = f.direction;
    const double mu = f.mu;
    const double span = horizon_[b] - now_;
    if (!f.defined || !(span < 1e3)) {
      box = {-kInf, kInf, -kInf, kInf};
      return;
    }
    const double T = span + kHorizonMargin * (2.0 + std::fabs(horizon_[b]));
    const double k = 0.5 * mu * kGravity;
    extendOverPath(box.x_min, box.x_max, ball.pos.x, ball.vel.x, -k * h.x, T);
    extendOverPath(box.y_min, box.y_max, ball.pos.y, ball.vel.y, -k * h.y, T);
  }
  box.x_min -= R + kSlack;
  box.x_max += R + kSlack;
  box.y_min -= R + kSlack;
  box.y_max += R + kSlack;
}

void Simulator::updateNear(int count, int b) {
  const Box& box = boxes_[b];
  const std::uint32_t bit = 1u << b;
  std::uint32_t row = 0;
  for (int k = 0; k < count; ++k) {
    const Box& other = boxes_[k];
    const bool meet = k != b && !(box.x_max < other.x_min || other.x_max < box.x_min ||
                                  box.y_max < other.y_min || other.y_max < box.y_min);
    if (meet) {
      row |= 1u << k;
      near_[k] |= bit;
    } else {
      near_[k] &= ~bit;
    }
  }
  near_[b] = row;
}

Simulator::BoundaryHit Simulator::nextBoundary(const TableState& state, int b, double tau) {
  const Ball& ball = state.balls[b];
  if (!isMoving(ball.state)) return {};
  const Friction& f = friction(state, b);
  if (!f.defined) return {};
  const Vec2 h = f.direction;
  const double mu = f.mu;
  const double k = 0.5 * mu * kGravity;
  const Vec2 p = ball.pos;
  const Vec2 v = ball.vel;
  constexpr double W = kTableWidth;
  constexpr double L = kTableLength;
  constexpr double d = kCornerPocketInset;

  // A boundary the ball cannot reach before its own state change (tau s from now) never fires:
  // that transition is queued first and removes it, and the ball's horizon is the transition
  // either way. Such lines are skipped by the extent of the path over [0, tau] (the same
  // quadratic motion as the boundary equations), with a margin far above their rounding.
  constexpr double kReachMargin = 1e-9;  // m
  const double span = tau >= 0.0 ? tau * (1.0 + 1e-9) + 1e-12 : 1e300;
  const bool bounded = span < 1e3;
  double x_lo = p.x, x_hi = p.x, y_lo = p.y, y_hi = p.y;
  double sum_lo = p.x + p.y, sum_hi = sum_lo, diff_lo = p.x - p.y, diff_hi = diff_lo;
  if (bounded) {
    extendOverPath(x_lo, x_hi, p.x, v.x, -k * h.x, span);
    extendOverPath(y_lo, y_hi, p.y, v.y, -k * h.y, span);
    extendOverPath(sum_lo, sum_hi, p.x + p.y, v.x + v.y, -k * (h.x + h.y), span);
    extendOverPath(diff_lo, diff_hi, p.x - p.y, v.x - v.y, -k * (h.x - h.y), span);
  }
  auto reaches_below = [&](double lo, double line) {
    return !bounded || lo <= line + kReachMargin;
  };
  auto reaches_above = [&](double hi, double line) {
    return !bounded || hi >= line - kReachMargin;
  };

  double best_time = 0.0;
  EventType best_type = EventType::kNoEvent;
  std::uint8_t best_where = 0;
  auto consider = [&](bool reachable, double alpha, double beta, double gamma, bool is_rail,
                      auto classify_hit) {
    if (!reachable) return;
    double r0 = 0.0;
    double r1 = 0.0;
    const int n = gsl_poly_solve_quadratic(alpha, beta, gamma, &r0, &r1);
    double root;
    if (n >= 1 && r0 >= 0.0) {
      root = r0;
    } else if (n == 2 && r1 >= 0.0) {
      root = r1;
    } else {
      return;
    }
    const double t = now_ + root;
    if (is_rail && !fgreater(t, now_)) return;
    if (best_type != EventType::kNoEvent && !(t < best_time)) return;
    best_time = t;
    classify_hit(root, best_type, best_where);
  };
  auto rail = [](Rail r) {
    return [r](double, EventType& type, std::uint8_t& where) {
      type = EventType::kRailCollision;
      where = static_cast<std::uint8_t>(r);
    };
  };
  auto pocket = [](Pocket pk) {
    return [pk](double, EventType& type, std::uint8_t& where) {
      type = EventType::kPocketed;
      where = static_cast<std::uint8_t>(pk);
    };
  };
  // A side line is a pocket inside the window at the moment of contact, else a rail (§1).
  auto side = [&](Rail below, Pocket middle, Rail above) {
    return [=](double root, EventType& type, std::uint8_t& where) {
      const double y_hit = p.y + v.y * root - k * h.y * root * root;
      if (y_hit < kSidePocketLowY) {
        type = EventType::kRailCollision;
        where = static_cast<std::uint8_t>(below);
      } else if (y_hit > kSidePocketHighY) {
        type = EventType::kRailCollision;
        where = static_cast<std::uint8_t>(above);
      } else {
        type = EventType::kPocketed;
        where = static_cast<std::uint8_t>(middle);
      }
    };
  };
  consider(reaches_below(y_lo, R), -k * h.y, v.y, p.y - R, true, rail(Rail::kS));
  consider(reaches_above(y_hi, L - R), -k * h.y, v.y, p.y - L + R, true, rail(Rail::kN));
  consider(reaches_below(x_lo, R), -k * h.x, v.x, p.x - R, true,
           side(Rail::kSW, Pocket::kW, Rail::kNW));
  consider(reaches_above(x_hi, W - R), -k * h.x, v.x, p.x - W + R, true,
           side(Rail::kSE, Pocket::kE, Rail::kNE));
  consider(reaches_below(sum_lo, d + R), -k * (h.x + h.y), v.x + v.y, p.x + p.y - d - R, false,
           pocket(Pocket::kSW));
  consider(reaches_above(diff_hi, W - d - R), k * (h.y - h.x), v.x - v.y, p.x - p.y + d + R - W,
           false, pocket(Pocket::kSE));
  consider(reaches_below(diff_lo, d + R - L), k * (h.x - h.y), v.y - v.x, p.y - p.x + d + R - L,
           false, pocket(Pocket::kNW));
  consider(reaches_above(sum_hi, W + L - d - R), -k * (h.x + h.y), v.x + v.y,
           p.x + p.y + d + R - W - L, false, pocket(Pocket::kNE));
  return {best_time, best_type, best_where};
}

void Simulator::predictAfter(const TableState& state, int b1, int b2) {
  // Queue order matters for ties (§6.3): transitions, then pairs, then boundaries. The
  // boundary hits are computed first only so that the pair predictions know each ball's
  // horizon (its next own event, which removes every pair event beyond it).
  const int involved[2] = {b1, b2};
  BoundaryHit hits[2];
  for (int k = 0; k < 2; ++k) {
    const int b = involved[k];
    if (b < 0) continue;
    const double tau = transitionTime(state.balls[b]);
    horizon_[b] = kNoHorizon;
    if (tau >= 0.0) {
      push(now_ + tau, EventType::kStateChange, b, -1, 0);
      horizon_[b] = now_ + tau;
    }
    hits[k] = nextBoundary(state, b, tau);
    if (hits[k].type != EventType::kNoEvent) horizon_[b] = std::min(horizon_[b], hits[k].time);
    updateBox(state, b);
  }
  for (int b : involved) {
    if (b >= 0) updateNear(state.count, b);
  }
  // FastFiz's order: every moving i in vector order, then every j in vector order, where i
  // or j is involved. For an uninvolved i only j = b1, b2 qualify, taken in vector order.
  // Pairs whose boxes do not meet predict nothing, so only near pairs are visited (in the same
  // order), unless the simulator is exhaustive.
  const int low = b2 < 0 ? b1 : std::min(b1, b2);
  const int high = b2 < 0 ? -1 : std::max(b1, b2);
  auto pair = [&](int i, int j) {
    const Ball& bi = state.balls[i];
    const Ball& bj = state.balls[j];
    if (isMoving(bj.state) && bj.id < bi.id) return;  // each moving pair once, lower id first
    predictPair(state, i, j, b1, b2);
  };
  const std::uint32_t all = (1u << state.count) - 1u;
  for (int i = 0; i < state.count; ++i) {
    if (!isMoving(state.balls[i].state)) continue;
    const std::uint32_t candidates = exhaustive_ ? all & ~(1u << i) : near_[i];
    if (i == b1 || i == b2) {
      for (std::uint32_t rest = candidates; rest != 0; rest &= rest - 1) {
        pair(i, std::countr_zero(rest));
      }
    } else {
      if ((candidates >> low) & 1u) pair(i, low);
      if (high >= 0 && ((candidates >> high) & 1u)) pair(i, high);
    }
  }
  for (int k = 0; k < 2; ++k) {
    if (hits[k].type != EventType::kNoEvent) {
      push(hits[k].time, hits[k].type, involved[k], -1, hits[k].where);
    }
  }
}

ShotOutcome Simulator::run(TableState& state, const ShotParams& shot, EventLog* log,
                           bool stop_at_contact) {
  ShotOutcome out;
  int cue = state.indexOf(kCueBall);
  if (cue < 0) {
    // FastFiz appends a missing cue ball as NOTINPLAY at (0, 0) (§8).
    if (!state.setBall(kCueBall, BallState::kNotInPlay, {})) {
      out.error = ShotError::kPoolfizError;
      return out;
    }
    cue = state.count - 1;
  }
  out.precondition_bits = checkShotPreconditions(state, shot);
  if (out.precondition_bits != 0) {
    out.error = ShotError::kInvalidCueParams;
    return out;
  }

  queue_size_ = 0;
  next_seq_ = 0;
  now_ = 0.0;
  horizon_.fill(kNoHorizon);
  ++stamp_;
  for (int k = 0; k < state.count; ++k) updateBox(state, k);
  // near_ rows are needed only for moving balls, and for resting ones once they are involved in
  // an event (predictAfter refreshes them): two balls that have rested since the start are
  // never looked up as a pair.
  near_.fill(0);
  near_complete_ = false;
  overlap_repairs_ = 0;
  for (int k = 0; k < state.count; ++k) {
    if (isMoving(state.balls[k].state)) updateNear(state.count, k);
  }
  push(0.0, EventType::kCueStrike, cue, -1, 0);
  for (int iteration = 0; queue_size_ > 0; ++iteration) {
    if (iteration >= kMaxLoopIterations - 1) {
      out.error = ShotError::kPoolfizError;
      return out;
    }
    const Pending e = popEarliest();
    if (e.time < now_) {
      out.error = ShotError::kPoolfizError;
      return out;
    }
    const double dt = e.time - now_;
    std::uint32_t moved = iteration == 0 ? ~0u : 0u;
    for (int k = 0; k < state.count; ++k) {
      Ball& b = state.balls[k];
      if (isMoving(b.state)) moved |= 1u << k;
      // advance() leaves a resting ball as it is: only moving and spinning ones are advanced.
      if ((isMoving(b.state) || b.state == BallState::kSpinning) && !advanceInEventLoop(b, dt)) {
        out.error = ShotError::kZeroVector;
        return out;
      }
    }
    if (!fixOverlap(state, moved)) {
      out.error = ShotError::kPoolfizError;
      return out;
    }
    now_ = e.time;

    Ball& ball1 = state.balls[e.i];
    Event ev;
    ev.time = e.time;
    ev.type = e.type;
    ev.ball1 = ball1.id;
    switch (e.type) {
      case EventType::kCueStrike:
        if (isInPlay(ball1.state)) applyCueStrike(ball1, shot);
        break;
      case EventType::kStateChange:
        classify(ball1);
        break;
      case EventType::kBallCollision:
        ev.ball2 = state.balls[e.j].id;
        if (stop_at_contact) {
          out.summary.first_collision_ball1 = ev.ball1;
          out.summary.first_collision_ball2 = ev.ball2;
          return out;
        }
        resolveBallCollision(ball1, state.balls[e.j]);
        break;
      case EventType::kRailCollision:
        ev.rail = static_cast<Rail>(e.where);
        resolveRailCollision(ball1, ev.rail);
        break;
      case EventType::kPocketed:
        ev.pocket = static_cast<Pocket>(e.where);
        resolvePocketed(ball1, ev.pocket);
        break;
      default:
        break;
    }
    removeInvolving(e.i);
    if (e.j >= 0) removeInvolving(e.j);
    ++stamp_;
    predictAfter(state, e.i, e.j);

    ev.ball1_after = ball1;
    if (e.j >= 0) ev.ball2_after = state.balls[e.j];
    out.summary.add(ev);
    if (log) log->push_back(ev);
  }
  return out;
}

ShotOutcome Simulator::simulate(TableState& state, const ShotParams& shot, EventLog* log) {
  return run(state, shot, log, false);
}

BallId Simulator::firstBallHit(const TableState& state, const ShotParams& shot) {
  TableState copy = state;
  return run(copy, shot, nullptr, true).summary.first_collision_ball2;
}

ShotOutcome simulateShot(TableState& state, const ShotParams& shot, EventLog* log) {
  Simulator sim;
  return sim.simulate(state, shot, log);
}

}  // namespace ghostball::physics
