#include "tests/support/round_trip.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

#include "agent/inverse/collision_inverse.h"
#include "agent/inverse/motion_inverse.h"
#include "agent/inverse/rail_inverse.h"
#include "agent/inverse/shot_inverse.h"
#include "physics/collisions.h"
#include "physics/constants.h"
#include "physics/motion.h"
#include "physics/rng.h"
#include "physics/simulator.h"

namespace ghostball::agent::inverse {
namespace {

using physics::Ball;
using physics::BallState;
using physics::EventLog;
using physics::EventType;
using physics::kBallRadius;
using physics::kCueBall;
using physics::TableState;
using Clock = std::chrono::steady_clock;

constexpr double kMillimetre = 1e-3;  // m, the bar
constexpr double kForever = 1e3;      // s, longer than any lone ball moves
constexpr int kMaxDrawsPerCase = 200;
const Vec2 kCentre{0.5 * physics::kTableWidth, 0.5 * physics::kTableLength};

double uniform(physics::Rng& rng, double lo, double hi) {
  return lo + (hi - lo) * rng.uniform();
}

// Tip offsets (mm) uniform in the disc of radius `fraction` R.
void randomOffset(physics::Rng& rng, double fraction, double& a, double& b) {
  const double r = std::sqrt(rng.uniform()) * fraction * kBallRadius * 1000.0;
  const double angle = uniform(rng, 0.0, 2.0 * physics::kPi);
  a = r * std::cos(angle);
  b = r * std::sin(angle);
}

physics::ShotParams randomShot(physics::Rng& rng, double v_lo, double v_hi) {
  physics::ShotParams s;
  randomOffset(rng, 0.6, s.a, s.b);
  s.theta = uniform(rng, 5.0, 45.0);
  s.phi = uniform(rng, 0.0, 360.0);
  s.v = uniform(rng, v_lo, v_hi);
  return s;
}

TableState loneCue(Vec2 pos) {
  TableState t;
  t.setBall(kCueBall, BallState::kStationary, pos);
  return t;
}

Ball ballAt(Vec2 pos, const BallMotion& m) {
  Ball b;
  b.id = kCueBall;
  b.pos = pos;
  b.vel = m.vel;
  b.spin = m.spin;
  b.state = BallState::kStationary;
  physics::classify(b);
  return b;
}

BallMotion motionOf(const Ball& b) {
  return {b.vel, b.spin};
}

Vec2 restOf(Ball b) {
  advanceLone(b, kForever);
  return b.pos;
}

// Simulates `shot` on `table`; false unless it ran cleanly.
bool simulate(physics::Simulator& sim, TableState table, const physics::ShotParams& shot,
              EventLog& log, TableState* end = nullptr) {
  log.clear();
  const auto out = sim.simulate(table, shot, &log);
  if (end) *end = table;
  return out.ok();
}

// The state of ball `id` at time `t`, from its last logged event at or before t.
std::optional<Ball> stateAt(const EventLog& log, physics::BallId id, double t) {
  const physics::Event* last = nullptr;
  for (const auto& e : log) {
    if (e.time > t) break;
    if (e.ball1 == id) last = &e;
    if (e.type == EventType::kBallCollision && e.ball2 == id) last = &e;
  }
  if (!last) return std::nullopt;
  Ball b = last->ball1 == id ? last->ball1_after : last->ball2_after;
  if (!physics::advance(b, t - last->time)) return std::nullopt;
  return b;
}

struct Recorder {
  RoundTripStats& stats;
  void solved(double miss_m) {
    ++stats.solved;
    stats.worst_m = std::max(stats.worst_m, miss_m);
    if (miss_m <= kMillimetre) ++stats.within_1mm;
  }
};

// Times `f` (a pure inverse call) over kTimedRepeats calls, so that the clock's own ~20 ns
// do not dominate the fastest inverses; one sample per case, in µs per call.
constexpr int kTimedRepeats = 8;
template <typename F>
auto timed(RoundTripStats& stats, F&& f) {
  const auto t0 = Clock::now();
  auto result = f();
  for (int i = 1; i < kTimedRepeats; ++i) result = f();
  const auto t1 = Clock::now();
  stats.call_us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count() /
                          kTimedRepeats);
  return result;
}

// --- §3.2.1: points on simulated paths -------------------------------------------------------

// A lone-ball shot from the centre whose first event after the strike comes at log[1].
bool loneShot(physics::Simulator& sim, physics::Rng& rng, EventLog& log,
              physics::ShotParams& shot) {
  shot = randomShot(rng, 0.3, 3.0);
  return simulate(sim, loneCue(kCentre), shot, log) && log.size() >= 3 &&
         log[0].ball1_after.state == BallState::kSliding;
}

bool tripMotion(RoundTrip which, physics::Simulator& sim, physics::Rng& rng, EventLog& log,
                RoundTripStats& stats) {
  physics::ShotParams shot;
  if (!loneShot(sim, rng, log, shot)) return false;
  const bool sliding = which == RoundTrip::kSliding || which == RoundTrip::kSlidingSlip ||
                       which == RoundTrip::kSlidingShot;
  if (!sliding &&
      (log[1].type != EventType::kStateChange || log[1].ball1_after.state != BallState::kRolling))
    return false;
  const double t0 = sliding ? 0.0 : log[1].time;
  const double t1 = sliding ? log[1].time : log[2].time;
  const double t = t0 + uniform(rng, 0.05, 0.95) * (t1 - t0);
  const auto at = stateAt(log, kCueBall, t);
  if (!at) return false;
  ++stats.cases;
  const Vec2 target = at->pos - kCentre;
  const Vec2 rest_target = restOf(*at);
  std::optional<BallMotion> start;
  double travel = 0.0;
  if (which == RoundTrip::kSlidingSlip) {
    const double slip = norm(slipOf(motionOf(*at)));
    const auto r = timed(stats, [&] { return reachSlidingWithSlip(target, at->vel, slip); });
    if (r) start = r->start, travel = r->time;
  } else if (sliding) {
    const auto r = timed(stats, [&] { return reachSliding(target, motionOf(*at)); });
    if (r) start = r->start, travel = r->time;
  } else {
    const double speed = norm(at->vel);
    const Vec2 dir = at->vel / speed;
    const auto r = timed(stats, [&] {
      return which == RoundTrip::kRollingGiven ? reachRolling(target, dir, speed, t - log[1].time)
                                               : reachRollingLeastSlip(target, dir, speed);
    });
    if (r) start = r->start, travel = r->sliding_time + r->rolling_time;
  }
  if (!start) return true;
  if (which == RoundTrip::kSlidingShot || which == RoundTrip::kRollingShot) {
    // Through the cue: every returned shot must put the simulated cue ball on the target.
    // ωz at the start is known only if it has not decayed to 0 by the target (§3.2.1.1);
    // otherwise, and for the rolling family, the elevation is chosen: the lowest from 5° up.
    const StrikeSolutions s =
        which == RoundTrip::kSlidingShot && at->spin.z != 0.0
            ? shotsForCueMotion(*start, shot.theta)
            : shotsForCueMotionLowest(start->vel, {start->spin.x, start->spin.y}, 5.0);
    if (s.count == 0) return true;
    double miss = 0.0;
    for (int k = 0; k < s.count; ++k) {
      std::optional<Ball> there;
      if (simulate(sim, loneCue(kCentre), s.shots[k], log)) there = stateAt(log, kCueBall, travel);
      for (const auto& e : log)
        if ((e.type == EventType::kRailCollision || e.type == EventType::kPocketed) &&
            e.time < travel)
          there.reset();
      miss = std::max(miss, there ? norm(there->pos - at->pos) : 1e9);
    }
    Recorder{stats}.solved(miss);
    return true;
  }
  Ball again = ballAt(kCentre, *start);
  advanceLone(again, travel);
  const double miss_point = norm(again.pos - at->pos);
  if (which == RoundTrip::kSlidingSlip) {
    // What this inverse promises is D, v_D and the slip's size, not its direction: an earlier
    // root of its equation is as valid and has another rest point. Velocity errors count as
    // the metres they would make in 1 s.
    constexpr double kSecond = 1.0;  // s
    const double miss_vel = norm(again.vel - at->vel) * kSecond;
    const double miss_slip =
        std::fabs(norm(slipOf(motionOf(again))) - norm(slipOf(motionOf(*at)))) * kSecond;
    Recorder{stats}.solved(std::max(miss_point, std::max(miss_vel, miss_slip)));
    return true;
  }
  const double miss_rest = norm(restOf(again) - rest_target);
  Recorder{stats}.solved(std::max(miss_point, miss_rest));
  return true;
}

bool tripHalting(physics::Simulator& sim, physics::Rng& rng, EventLog& log, RoundTripStats& stats) {
  const physics::ShotParams shot = randomShot(rng, 0.2, 1.2);
  TableState end;
  if (!simulate(sim, loneCue(kCentre), shot, log, &end)) return false;
  for (const auto& e : log)
    if (e.type != EventType::kCueStrike && e.type != EventType::kStateChange) return false;
  ++stats.cases;
  const Vec2 c = timed(stats, [&] { return haltingOffset(shot); });
  Recorder{stats}.solved(norm(kCentre + c - end.find(kCueBall)->pos));
  return true;
}

// --- §3.2.4 and the V0 helpers ----------------------------------------------------------------

bool tripShot(physics::Simulator& sim, physics::Rng& rng, EventLog& log, RoundTripStats& stats) {
  physics::ShotParams shot = randomShot(rng, 0.3, 4.0);
  if (rng.uniform() < 0.2) shot.a = 0.0;  // θ is then free: pass the true one
  if (rng.uniform() < 0.2) shot.b = -uniform(rng, 0.7, 0.95) * kBallRadius * 1000.0;  // draw
  TableState end;
  if (!simulate(sim, loneCue(kCentre), shot, log, &end)) return false;
  ++stats.cases;
  const BallMotion observed = motionOf(log[0].ball1_after);
  const Vec2 target = end.find(kCueBall)->pos;
  const StrikeSolutions s = timed(stats, [&] { return shotsForCueMotion(observed, shot.theta); });
  if (s.count == 0) return true;
  if (s.count == 2) ++stats.two_roots;
  double miss = 0.0;
  for (int k = 0; k < s.count; ++k) {
    TableState again;
    miss = std::max(miss, simulate(sim, loneCue(kCentre), s.shots[k], log, &again)
                              ? norm(again.find(kCueBall)->pos - target)
                              : 1e9);
  }
  Recorder{stats}.solved(miss);
  return true;
}

bool tripSpeedToHalt(physics::Simulator& sim, physics::Rng& rng, EventLog& log,
                     RoundTripStats& stats) {
  physics::ShotParams shot = randomShot(rng, 1.0, 1.0);
  const double distance = uniform(rng, 0.05, 0.5);
  ++stats.cases;
  const auto v = timed(stats, [&] { return speedToHaltAt(shot.a, shot.b, shot.theta, distance); });
  if (!v) return true;
  shot.v = *v;
  TableState end;
  if (!simulate(sim, loneCue(kCentre), shot, log, &end)) return true;
  // Only a lone ball that meets nothing tests the free-path prediction.
  for (const auto& e : log)
    if (e.type != EventType::kCueStrike && e.type != EventType::kStateChange)
      return --stats.cases, false;
  Recorder{stats}.solved(std::fabs(norm(end.find(kCueBall)->pos - kCentre) - distance));
  return true;
}

// For a case speedToArriveWith gave up on: true if no V0 in (0, 10] on a 0.5 mm/s grid has a
// first-arrival speed at `distance` that crosses `speed` continuously (steps under 1 cm/s; a
// path that turns back makes the arrival speed jump). The path scales as V0² and its speeds
// as V0, so one finely sampled V0 = 1 path answers for every V0.
bool noSpeedArrives(const physics::ShotParams& shot, double distance, double speed) {
  const BallMotion unit = strikeMotion({shot.a, shot.b, shot.theta, 0.0, 1.0});
  const double end = movingTime(unit);
  constexpr int kPathSamples = 20000;
  std::vector<double> farthest(kPathSamples + 1);  // running maximum of the distance out
  std::vector<double> vel(kPathSamples + 1);
  double so_far = 0.0;
  for (int i = 0; i <= kPathSamples; ++i) {
    const MotionAt m = freeMotionAfter(unit, end * i / kPathSamples);
    so_far = std::max(so_far, norm(m.offset));
    farthest[i] = so_far;
    vel[i] = norm(m.motion.vel);
  }
  const auto arrival = [&](double v0) {  // speed at the first sample `distance` out, or −1
    const auto it = std::lower_bound(farthest.begin(), farthest.end(), distance / (v0 * v0));
    return it == farthest.end() ? -1.0 : vel[static_cast<std::size_t>(it - farthest.begin())] * v0;
  };
  double previous = -1.0;
  for (int k = 1; k <= 20000; ++k) {
    const double a = arrival(0.0005 * k);
    if (a >= 0.0 && previous >= 0.0 && (a - speed) * (previous - speed) <= 0.0 &&
        std::fabs(a - previous) < 0.01)
      return false;
    previous = a;
  }
  return true;
}

bool tripSpeedToArrive(physics::Simulator& sim, physics::Rng& rng, EventLog& log,
                       RoundTripStats& stats) {
  physics::ShotParams shot = randomShot(rng, 1.0, 1.0);
  const double distance = uniform(rng, 0.05, 0.45);
  const double speed = uniform(rng, 0.05, 1.5);
  ++stats.cases;
  const auto v =
      timed(stats, [&] { return speedToArriveWith(shot.a, shot.b, shot.theta, distance, speed); });
  if (!v) {
    if (noSpeedArrives(shot, distance, speed)) ++stats.confirmed_unsolvable;
    return true;
  }
  shot.v = *v;
  if (!simulate(sim, loneCue(kCentre), shot, log)) return true;
  // When is the simulated ball `distance` from its start for the first time? Bracket on a 1 ms
  // grid, then bisect; its speed there is what the inverse promised. A speed error counts as
  // the metres it would make in 1 s (the speed need not fall monotonically: a curving
  // sliding ball can slow and speed up again, so "where it slows to `speed`" is no measure).
  const auto distanceAt = [&](double t) {
    const auto b = stateAt(log, kCueBall, t);
    return b ? norm(b->pos - kCentre) : 0.0;
  };
  const double end = log.back().time;
  double lo = 0.0;
  double hi = -1.0;
  for (double t = 1e-3; t < end + 1e-3; t += 1e-3) {
    if (distanceAt(t) >= distance) {
      hi = t;
      break;
    }
    lo = t;
  }
  if (hi < 0.0) return Recorder{stats}.solved(1e9), true;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (distanceAt(mid) >= distance ? hi : lo) = mid;
  }
  for (const auto& e : log)
    if ((e.type == EventType::kRailCollision || e.type == EventType::kPocketed) && e.time < hi)
      return --stats.cases, false;
  constexpr double kSecond = 1.0;  // s
  Recorder{stats}.solved(std::fabs(norm(stateAt(log, kCueBall, hi)->vel) - speed) * kSecond);
  return true;
}

// --- §3.2.2: a cue ball into one resting object ball -----------------------------------------

struct Hit {
  Ball cue_before;    // at contact, just before
  Ball cue_after;     // just after
  Ball object_after;  // just after
  Vec2 object_pos;
  Vec2 cue_start;
  Vec2 normal;  // cue → object at contact
};

std::optional<Hit> randomHit(physics::Simulator& sim, physics::Rng& rng, EventLog& log,
                             bool straight_path) {
  const Vec2 cue{uniform(rng, 0.2, 0.9), uniform(rng, 1.3, 1.9)};
  const double dist = uniform(rng, 0.3, 0.9);
  const double dir = uniform(rng, 1.1 * physics::kPi, 1.9 * physics::kPi);
  const Vec2 object = cue + Vec2{std::cos(dir), std::sin(dir)} * dist;
  if (object.x < 0.1 || object.x > physics::kTableWidth - 0.1 || object.y < 0.1) return {};
  // Aim at a ghost ball for a random cut up to 60°.
  const double cut = uniform(rng, -1.05, 1.05);
  const Vec2 n{std::cos(dir + cut), std::sin(dir + cut)};
  const Vec2 ghost = object - n * (2.0 * kBallRadius);
  physics::ShotParams shot = randomShot(rng, 0.5, 3.0);
  shot.phi = physics::radiansToDegrees(std::atan2(ghost.y - cue.y, ghost.x - cue.x));
  if (shot.phi < 0.0) shot.phi += 360.0;
  if (straight_path) shot.a = 0.0, shot.theta = uniform(rng, 5.0, 25.0);
  TableState table = loneCue(cue);
  table.setBall(1, BallState::kStationary, object);
  if (!simulate(sim, table, shot, log)) return {};
  for (const auto& e : log) {
    if (e.type == EventType::kRailCollision) return {};
    if (e.type != EventType::kBallCollision) continue;
    if (e.ball1 != kCueBall || e.ball2 != 1) return {};
    Hit h;
    // The cue ball just before contact: its last earlier event, advanced to the contact time.
    const physics::Event* prev = nullptr;
    for (const auto& p : log) {
      if (&p == &e) break;
      if (p.ball1 == kCueBall) prev = &p;
    }
    if (!prev) return {};
    h.cue_before = prev->ball1_after;
    if (!physics::advance(h.cue_before, e.time - prev->time)) return {};
    h.cue_after = e.ball1_after;
    h.object_after = e.ball2_after;
    h.object_pos = object;
    h.cue_start = cue;
    const Vec2 d = object - h.cue_before.pos;
    h.normal = d / norm(d);
    return h;
  }
  return {};
}

// The object and cue balls' rest points after a collision re-simulated from `cue_before`.
struct Rests {
  Vec2 cue, object;
};
Rests collideAndRest(Vec2 cue_pos, const BallMotion& cue_before, Vec2 object_pos) {
  Ball cue = ballAt(cue_pos, cue_before);
  Ball object;
  object.id = 1;
  object.pos = object_pos;
  object.state = BallState::kStationary;
  physics::resolveBallCollision(cue, object);
  return {restOf(cue), restOf(object)};
}

bool tripCollision(RoundTrip which, physics::Simulator& sim, physics::Rng& rng, EventLog& log,
                   RoundTripStats& stats) {
  const auto hit = randomHit(sim, rng, log, which == RoundTrip::kObjectAim);
  if (!hit) return false;
  ++stats.cases;
  const Vec2 n = hit->normal;
  const Vec2 cue_rest = restOf(hit->cue_after);
  const Vec2 object_rest = restOf(hit->object_after);
  const BallMotion before_f{toCollisionFrame(n, hit->cue_before.vel),
                            toCollisionFrame(n, hit->cue_before.spin)};
  const BallMotion cue_after_f{toCollisionFrame(n, hit->cue_after.vel),
                               toCollisionFrame(n, hit->cue_after.spin)};
  const BallMotion object_after_f{toCollisionFrame(n, hit->object_after.vel),
                                  toCollisionFrame(n, hit->object_after.spin)};
  const auto toTable = [&](const BallMotion& m) {
    return BallMotion{fromCollisionFrame(n, m.vel), fromCollisionFrame(n, m.spin)};
  };
  switch (which) {
    case RoundTrip::kObjectAim: {
      const double speed = norm(hit->cue_before.vel);
      const Vec2 e = hit->cue_before.vel / speed;
      const Vec3 w = hit->cue_before.spin;
      const Vec3 per_speed{(w.x * e.x + w.y * e.y) / speed, (-w.x * e.y + w.y * e.x) / speed,
                           w.z / speed};
      const auto aim = timed(stats, [&] {
        return aimForObjectVelocity(hit->object_pos, hit->object_after.vel, hit->cue_start,
                                    per_speed);
      });
      if (!aim) return true;
      const Rests r = collideAndRest(aim->ghost, {aim->cue_vel, aim->cue_spin}, hit->object_pos);
      Recorder{stats}.solved(norm(r.object - object_rest));
      return true;
    }
    case RoundTrip::kObjectExit: {
      const auto needs = timed(stats, [&] { return cueForObjectExit(object_after_f); });
      if (!needs) return true;
      // The approach angle (v1y) is the caller's choice: keep the simulated one.
      const double v1y = before_f.vel.y;
      const BallMotion pre{{needs->normal_speed, v1y},
                           {before_f.spin.x, needs->spin_y, (needs->slip_y - v1y) / kBallRadius}};
      const Rests r = collideAndRest(hit->cue_before.pos, toTable(pre), hit->object_pos);
      Recorder{stats}.solved(norm(r.object - object_rest));
      return true;
    }
    case RoundTrip::kCueBeforeHit: {
      const auto pre = timed(
          stats, [&] { return cueBeforeHit(before_f.vel.x, cue_after_f.vel.y, cue_after_f.spin); });
      if (!pre) return true;
      const Rests r = collideAndRest(hit->cue_before.pos, toTable(*pre), hit->object_pos);
      Recorder{stats}.solved(norm(r.cue - cue_rest));
      return true;
    }
    default: {
      const auto both = timed(stats, [&] {
        return cueForBoth(object_after_f.vel, cue_after_f.vel.y, cue_after_f.spin);
      });
      if (!both) return true;
      const Rests r =
          collideAndRest(hit->cue_before.pos, toTable(both->cue_before), hit->object_pos);
      Recorder{stats}.solved(std::max(norm(r.cue - cue_rest), norm(r.object - object_rest)));
      return true;
    }
  }
}

// --- §3.2.3 ------------------------------------------------------------------------------------

bool tripRail(physics::Simulator& sim, physics::Rng& rng, EventLog& log, RoundTripStats& stats) {
  const Vec2 start{uniform(rng, 0.1, 1.0), uniform(rng, 0.1, 2.1)};
  const physics::ShotParams shot = randomShot(rng, 0.5, 3.0);
  if (!simulate(sim, loneCue(start), shot, log)) return false;
  for (std::size_t i = 1; i < log.size(); ++i) {
    const auto& e = log[i];
    if (e.type == EventType::kPocketed) return false;
    if (e.type != EventType::kRailCollision) continue;
    ++stats.cases;
    const Ball& after = e.ball1_after;
    const auto before = timed(stats, [&] { return beforeRail(motionOf(after), e.rail); });
    if (!before) return true;
    Ball again = ballAt(after.pos, *before);
    physics::resolveRailCollision(again, e.rail);
    Recorder{stats}.solved(norm(restOf(again) - restOf(after)));
    return true;
  }
  return false;
}

}  // namespace

double RoundTripStats::medianMicroseconds() const {
  if (call_us.empty()) return 0.0;
  std::vector<double> v = call_us;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

std::string_view roundTripName(RoundTrip which) {
  switch (which) {
    case RoundTrip::kSliding:
      return "reachSliding (3.2.1.1)";
    case RoundTrip::kRolling:
      return "reachRollingLeastSlip (3.2.1.2)";
    case RoundTrip::kSlidingSlip:
      return "reachSlidingWithSlip (3.2.1.1)";
    case RoundTrip::kRollingGiven:
      return "reachRolling, given t_D (3.2.1.2)";
    case RoundTrip::kHalting:
      return "haltingOffset (3.2.1.3)";
    case RoundTrip::kShot:
      return "shotsForCueMotion (3.2.4)";
    case RoundTrip::kSpeedToHalt:
      return "speedToHaltAt";
    case RoundTrip::kSpeedToArrive:
      return "speedToArriveWith";
    case RoundTrip::kObjectAim:
      return "aimForObjectVelocity (3.2.2.1)";
    case RoundTrip::kObjectExit:
      return "cueForObjectExit (3.2.2.1)";
    case RoundTrip::kCueBeforeHit:
      return "cueBeforeHit (3.2.2.2)";
    case RoundTrip::kBoth:
      return "cueForBoth (3.2.2.3)";
    case RoundTrip::kRail:
      return "beforeRail (3.2.3)";
    case RoundTrip::kSlidingShot:
      return "reachSliding -> shot, simulated";
    case RoundTrip::kRollingShot:
      return "reachRollingLeastSlip -> shot, sim";
  }
  return "?";
}

bool advanceLone(Ball& ball, double t) {
  double left = t;
  while (left > 0.0 && physics::isMoving(ball.state)) {
    const double tt = physics::transitionTime(ball);
    const double step = tt >= 0.0 && tt < left ? tt : left;
    if (!physics::advance(ball, step)) return false;
    left -= step;
  }
  if (left > 0.0 && ball.state == BallState::kSpinning && !physics::advance(ball, left))
    return false;
  return true;
}

RoundTripStats runRoundTrip(RoundTrip which, int cases, std::uint64_t seed) {
  RoundTripStats stats;
  stats.name = roundTripName(which);
  physics::Rng rng(seed);
  physics::Simulator sim;
  EventLog log;
  log.reserve(64);
  for (int draws = 0; stats.cases < cases && draws < cases * kMaxDrawsPerCase; ++draws) {
    switch (which) {
      case RoundTrip::kSliding:
      case RoundTrip::kRolling:
      case RoundTrip::kRollingGiven:
      case RoundTrip::kSlidingSlip:
      case RoundTrip::kSlidingShot:
      case RoundTrip::kRollingShot:
        tripMotion(which, sim, rng, log, stats);
        break;
      case RoundTrip::kHalting:
        tripHalting(sim, rng, log, stats);
        break;
      case RoundTrip::kShot:
        tripShot(sim, rng, log, stats);
        break;
      case RoundTrip::kSpeedToHalt:
        tripSpeedToHalt(sim, rng, log, stats);
        break;
      case RoundTrip::kSpeedToArrive:
        tripSpeedToArrive(sim, rng, log, stats);
        break;
      case RoundTrip::kObjectAim:
      case RoundTrip::kObjectExit:
      case RoundTrip::kCueBeforeHit:
      case RoundTrip::kBoth:
        tripCollision(which, sim, rng, log, stats);
        break;
      case RoundTrip::kRail:
        tripRail(sim, rng, log, stats);
        break;
    }
  }
  return stats;
}

}  // namespace ghostball::agent::inverse
