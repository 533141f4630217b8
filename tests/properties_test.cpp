// Whole-shot invariants over a few hundred seeded random shots (racks and random 3–8 ball
// tables): energy bookkeeping, no final overlaps, pocketed balls stay put, determinism, log
// independence and firstBallHit.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "physics/motion.h"
#include "physics/preconditions.h"
#include "physics/rack.h"
#include "physics/rng.h"
#include "physics/simulator.h"
#include "spec_reference.h"

using namespace ghostball::physics;
using spec::R;

namespace {

struct Scenario {
  std::string name;
  TableState table;
  ShotParams shot;
};

double uniform(Rng& rng, double lo, double hi) {
  return lo + (hi - lo) * rng.uniform();
}

// Strictly inside the cushion lines and on the table side of every corner pocket line (§1).
bool onPlayingArea(Vec2 p) {
  const double d = 0.11 / std::sqrt(2.0);
  const double m = 1e-4;
  return p.x > R + m && p.x < spec::W - R - m && p.y > R + m && p.y < spec::L - R - m &&
         p.x + p.y > d + R + m && p.x - p.y < spec::W - d - R - m &&
         p.y - p.x < spec::L - d - R - m && p.x + p.y < spec::W + spec::L - d - R - m;
}

ShotParams randomShot(Rng& rng, double phi_lo, double phi_hi, double v_lo, double v_hi) {
  ShotParams s;
  do {
    s.a = uniform(rng, -18.0, 18.0);
    s.b = uniform(rng, -18.0, 18.0);
  } while (s.a * s.a + s.b * s.b > 20.0 * 20.0);
  s.theta = uniform(rng, 2.0, 45.0);
  s.phi = uniform(rng, phi_lo, phi_hi);
  s.v = uniform(rng, v_lo, v_hi);
  return s;
}

// Finds a shot the preconditions accept (the cue stick can be blocked by balls or cushions).
bool possibleShot(Rng& rng, const TableState& t, ShotParams& out, double phi_lo, double phi_hi,
                  double v_lo, double v_hi) {
  for (int attempt = 0; attempt < 50; ++attempt) {
    out = randomShot(rng, phi_lo, phi_hi, v_lo, v_hi);
    if (checkShotPreconditions(t, out) == 0) return true;
  }
  return false;
}

std::vector<Scenario> makeScenarios() {
  std::vector<Scenario> out;
  // Breaks: the dithered rack, the cue anywhere behind the head string, aimed roughly at the
  // rack.
  for (std::uint64_t seed = 1; seed <= 120; ++seed) {
    Rng rng(seed);
    TableState t = rackEightBall(rng);
    const Vec2 cue{uniform(rng, 0.2, 0.9), uniform(rng, 1.677, 2.0)};
    t.balls[0].pos = cue;
    const Vec2 apex = t.balls[1].pos;
    const double aim = std::atan2(apex.y - cue.y, apex.x - cue.x) * 180.0 / spec::kPi;
    ShotParams shot;
    if (!possibleShot(rng, t, shot, aim - 3.0, aim + 3.0, 3.0, 10.0)) continue;
    out.push_back({"break seed " + std::to_string(seed), t, shot});
  }
  // Random tables with 3–8 balls (cue + distinct object balls) and random shots.
  for (std::uint64_t seed = 1000; seed < 1300; ++seed) {
    Rng rng(seed);
    const int n = 3 + static_cast<int>(rng.uniform() * 6.0);
    std::vector<int> ids;
    for (int id = 1; id <= 15; ++id) ids.push_back(id);
    for (int k = 14; k > 0; --k) {  // Fisher–Yates with the seeded generator
      const int j = static_cast<int>(rng.uniform() * (k + 1));
      std::swap(ids[k], ids[j]);
    }
    TableState t;
    for (int k = 0; k < n; ++k) {
      const BallId id = k == 0 ? kCueBall : ids[k - 1];
      for (int tries = 0; tries < 1000; ++tries) {
        const Vec2 p{uniform(rng, 0.0, spec::W), uniform(rng, 0.0, spec::L)};
        if (!onPlayingArea(p)) continue;
        bool clear = true;
        for (const Ball& b : t) clear = clear && norm(b.pos - p) > 2.0 * R + 1e-5;
        if (!clear) continue;
        t.setBall(id, BallState::kStationary, p);
        break;
      }
    }
    if (t.count != n) continue;
    ShotParams shot;
    if (!possibleShot(rng, t, shot, 0.0, 360.0, 0.2, 7.0)) continue;
    out.push_back({"table seed " + std::to_string(seed), t, shot});
  }
  return out;
}

const std::vector<Scenario>& scenarios() {
  static const std::vector<Scenario> all = makeScenarios();
  return all;
}

bool sameSummary(const ShotSummary& p, const ShotSummary& q) {
  if (p.num_pocketed != q.num_pocketed) return false;
  for (int k = 0; k < p.num_pocketed; ++k) {
    if (p.pocketed[k].ball != q.pocketed[k].ball || p.pocketed[k].pocket != q.pocketed[k].pocket)
      return false;
  }
  return p.first_collision_ball1 == q.first_collision_ball1 &&
         p.first_collision_ball2 == q.first_collision_ball2 && p.rail_contacts == q.rail_contacts &&
         p.rail_contacts_after_first_contact == q.rail_contacts_after_first_contact &&
         p.scratch == q.scratch &&
         spec::same(p.max_ball1_y_to_first_contact, q.max_ball1_y_to_first_contact) &&
         p.num_events == q.num_events && spec::same(p.duration, q.duration);
}

// Replays the log to know every ball's motion at every event time: each ball is taken from its
// last snapshot (or the initial table) and advanced analytically to the event time.
class Replay {
 public:
  explicit Replay(const TableState& start) : table_(start) {
    for (int i = 0; i < start.count; ++i) since_[i] = 0.0;
  }
  Ball at(int i, double t) const {
    Ball b = table_.balls[i];
    if (isInPlay(b.state) && t > since_[i]) (void)advance(b, t - since_[i]);
    return b;
  }
  double energy(double t) const {
    double e = 0.0;
    for (int i = 0; i < table_.count; ++i) {
      const Ball b = at(i, t);
      if (isInPlay(b.state)) e += spec::kineticEnergy(b);
    }
    return e;
  }
  void update(const Ball& snapshot, double t) {
    const int i = table_.indexOf(snapshot.id);
    table_.balls[i] = snapshot;
    since_[i] = t;
  }
  int index(BallId id) const { return table_.indexOf(id); }

 private:
  TableState table_;
  double since_[kMaxBalls] = {};
};

}  // namespace

TEST_CASE("scenario generator produces a few hundred possible shots", "[properties]") {
  CHECK(scenarios().size() >= 300);
}

TEST_CASE(
    "energy: motion, cushions, pockets and state changes never add kinetic energy, "
    "ball collisions conserve momentum and change energy only by their friction terms",
    "[properties]") {
  // Energy per unit mass, E = ½|v|² + ⅕R²|ω|² (I = 2/5 m R², the inertia the §4 equations use;
  // with the cue-strike I of §2 = 0.39 m R² sliding friction would not be dissipative).
  // Slack 1e-9 relative (+1e-18 absolute): the replay advances each ball in one step from its
  // last snapshot while the simulator advances it piecewise at every event; the analytic motion
  // composes exactly but the rounding (~1e-16 per step over up to thousands of steps) does not,
  // and the simulator's zeroing of components < 1e-11 happens at different moments.
  // Ball collisions are checked separately: §7.1's spin transfer gives ball1 −Δω (a real
  // frictional contact torques both balls the same way), so a rolling ball cutting a resting
  // ball at < 45° gains up to ~1% energy, and a moving target is forced into natural roll
  // (collisions_test.cpp has the hand-derived cases).
  constexpr double kRel = 1e-9;
  constexpr double kAbs = 1e-18;
  int collisions = 0, collisions_gaining = 0;
  double worst_gain_resting = 0.0;  // relative to the table's total energy
  double worst_gain_moving = 0.0;
  Simulator sim;
  for (const Scenario& sc : scenarios()) {
    INFO(sc.name);
    TableState t = sc.table;
    EventLog log;
    const ShotOutcome out = sim.simulate(t, sc.shot, &log);
    CHECK(out.ok());
    if (!out.ok()) continue;
    Replay replay(sc.table);
    double previous_after = 0.0;  // everything rests before the strike
    for (std::size_t k = 0; k < log.size(); ++k) {
      const Event& e = log[k];
      INFO("event " << k << " " << eventTypeName(e.type) << " t=" << e.time);
      const double before = replay.energy(e.time);
      CHECK(before <= previous_after * (1.0 + kRel) + kAbs);  // motion between events

      const bool collision = e.type == EventType::kBallCollision;
      Ball b1_before, b2_before;
      if (collision) {
        b1_before = replay.at(replay.index(e.ball1), e.time);
        b2_before = replay.at(replay.index(e.ball2), e.time);
      }
      replay.update(e.ball1_after, e.time);
      if (collision) replay.update(e.ball2_after, e.time);
      const double after = replay.energy(e.time);

      if (e.type == EventType::kCueStrike) {
        // Energy comes from the cue here only.
      } else if (!collision) {
        CHECK(after <= before * (1.0 + kRel) + kAbs);
      } else {
        ++collisions;
        const Ball& b1 = e.ball1_after;
        const Ball& b2 = e.ball2_after;
        // Linear momentum: both friction terms are equal and opposite; only the < 1e-10 m/s
        // zeroing of §3/§7.1 step 5 can remove momentum.
        const Vec2 dp = (b1.vel + b2.vel) - (b1_before.vel + b2_before.vel);
        CHECK(norm(dp) < 1e-9);
        // Translational energy: the normal swap conserves it; the tangential impulse
        // k = μbb v0x vBB.y/|vBB| changes it by −k(v1t − v2t) + k² with |k| ≤ μbb |v1|.
        const double s1 = norm(b1_before.vel), s2 = norm(b2_before.vel);
        const double kmax = spec::kMuBB * s1;
        const double trans_before =
            spec::translationalEnergy(b1_before) + spec::translationalEnergy(b2_before);
        const double trans_after = spec::translationalEnergy(b1) + spec::translationalEnergy(b2);
        CHECK(trans_after <= trans_before + kmax * (s1 + s2) + kmax * kmax + 1e-12);
        const double pair_before = spec::kineticEnergy(b1_before) + spec::kineticEnergy(b2_before);
        const double pair_after = spec::kineticEnergy(b1) + spec::kineticEnergy(b2);
        if (isMoving(b2_before.state)) {
          // Both forced to natural roll, ωz kept: E = 7/5 · ½|v|² + ⅕R²ωz² per ball.
          const double bound =
              1.4 * (trans_before + kmax * (s1 + s2) + kmax * kmax) +
              0.2 * R * R *
                  (b1_before.spin.z * b1_before.spin.z + b2_before.spin.z * b2_before.spin.z);
          CHECK(pair_after <= bound * (1.0 + kRel) + 1e-12);
        } else {
          // Resting target: |Δω| ≤ 2.5 μbb |v1| / R, applied as −Δω to ball1 and +Δω to ball2.
          const double dw = 2.5 * spec::kMuBB * s1 / R;
          const double bound =
              trans_before + kmax * (s1 + s2) + kmax * kmax +
              0.2 * R * R *
                  (2.0 * dw * (norm(b1_before.spin) + norm(b2_before.spin)) + 2.0 * dw * dw);
          CHECK(pair_after - pair_before <= bound - trans_before + 1e-12);
        }
        if (after > before * (1.0 + kRel) + kAbs) {
          ++collisions_gaining;
          double& worst = isMoving(b2_before.state) ? worst_gain_moving : worst_gain_resting;
          worst = std::max(worst, after / before - 1.0);
        }
      }
      previous_after = after;
    }
  }
  CHECK(collisions > 1000);
  // For the record (not asserted, it is a property of the spec model): over these scenarios
  // about a third of the ball collisions raise the table's total KE, by at most ~1.4% with a
  // resting target and ~28% with a moving one. Both counters are kept for a debugger.
  (void)collisions_gaining;
  (void)worst_gain_resting;
  (void)worst_gain_moving;
}

TEST_CASE("no two in-play balls overlap by more than 1e-9 m at the end", "[properties]") {
  Simulator sim;
  for (const Scenario& sc : scenarios()) {
    INFO(sc.name);
    TableState t = sc.table;
    const ShotOutcome out = sim.simulate(t, sc.shot);
    CHECK(out.ok());
    for (int i = 0; i < t.count; ++i) {
      if (!isInPlay(t.balls[i].state)) continue;
      CHECK(t.balls[i].state == BallState::kStationary);  // the queue ran dry
      for (int j = i + 1; j < t.count; ++j) {
        if (!isInPlay(t.balls[j].state)) continue;
        CHECK(norm(t.balls[i].pos - t.balls[j].pos) >= 2.0 * R - 1e-9);
      }
    }
  }
}

TEST_CASE("a pocketed ball never appears in a later event and stays in its pocket",
          "[properties]") {
  Simulator sim;
  int pocketings = 0;
  for (const Scenario& sc : scenarios()) {
    INFO(sc.name);
    TableState t = sc.table;
    EventLog log;
    const ShotOutcome out = sim.simulate(t, sc.shot, &log);
    CHECK(out.ok());
    struct Down {
      BallId id;
      Pocket pocket;
      Vec2 pos;
    };
    std::vector<Down> down;
    for (const Event& e : log) {
      for (const Down& d : down) {
        CHECK(e.ball1 != d.id);
        if (e.type == EventType::kBallCollision) CHECK(e.ball2 != d.id);
      }
      if (e.type == EventType::kPocketed) {
        ++pocketings;
        CHECK(e.ball1_after.state == pocketedState(e.pocket));
        CHECK(e.ball1_after.vel == Vec2{});
        CHECK(e.ball1_after.spin == Vec3{});
        down.push_back({e.ball1, e.pocket, e.ball1_after.pos});
      }
    }
    for (const Down& d : down) {
      const Ball* b = t.find(d.id);
      REQUIRE(b != nullptr);
      CHECK(b->state == pocketedState(d.pocket));
      CHECK(b->pos == d.pos);  // keeps the position it had at the pocket line
    }
    // The summary lists the same pocketings, in order.
    REQUIRE(out.summary.num_pocketed == static_cast<int>(down.size()));
    for (std::size_t k = 0; k < down.size(); ++k) {
      CHECK(out.summary.pocketed[k].ball == down[k].id);
      CHECK(out.summary.pocketed[k].pocket == down[k].pocket);
    }
    // Balls that did not drop are not pocketed at the end.
    for (const Ball& b : t) {
      const bool dropped =
          std::any_of(down.begin(), down.end(), [&](const Down& d) { return d.id == b.id; });
      if (!dropped) CHECK_FALSE(isPocketed(b.state));
    }
  }
  CHECK(pocketings > 50);
}

TEST_CASE("simulating twice gives bit-identical final states, logs and summaries", "[properties]") {
  Simulator reused;
  for (const Scenario& sc : scenarios()) {
    INFO(sc.name);
    TableState t1 = sc.table, t2 = sc.table;
    EventLog log1, log2;
    Simulator fresh;
    const ShotOutcome o1 = fresh.simulate(t1, sc.shot, &log1);
    const ShotOutcome o2 = reused.simulate(t2, sc.shot, &log2);
    CHECK(spec::sameTable(t1, t2));
    REQUIRE(log1.size() == log2.size());
    bool logs_same = true;
    for (std::size_t k = 0; k < log1.size(); ++k)
      logs_same = logs_same && spec::sameEvent(log1[k], log2[k]);
    CHECK(logs_same);
    CHECK(o1.error == o2.error);
    CHECK(sameSummary(o1.summary, o2.summary));
  }
}

TEST_CASE("simulating with and without an event log gives bit-identical results", "[properties]") {
  Simulator sim;
  for (const Scenario& sc : scenarios()) {
    INFO(sc.name);
    TableState with_log = sc.table, without_log = sc.table;
    EventLog log;
    const ShotOutcome a = sim.simulate(with_log, sc.shot, &log);
    const ShotOutcome b = sim.simulate(without_log, sc.shot);
    CHECK(spec::sameTable(with_log, without_log));
    CHECK(a.error == b.error);
    CHECK(sameSummary(a.summary, b.summary));
    // The summary agrees with the log it summarises.
    CHECK(a.summary.num_events == static_cast<int>(log.size()));
    if (!log.empty()) CHECK(spec::same(a.summary.duration, log.back().time));
    const auto rails = std::count_if(
        log.begin(), log.end(), [](const Event& e) { return e.type == EventType::kRailCollision; });
    CHECK(a.summary.rail_contacts == static_cast<int>(rails));
    // Event times never go backwards.
    for (std::size_t k = 1; k < log.size(); ++k) CHECK(log[k].time >= log[k - 1].time);
  }
}

TEST_CASE("firstBallHit agrees with the first BALL_COLLISION in the log", "[properties]") {
  Simulator sim;
  int with_contact = 0;
  for (const Scenario& sc : scenarios()) {
    INFO(sc.name);
    TableState t = sc.table;
    EventLog log;
    const ShotOutcome out = sim.simulate(t, sc.shot, &log);
    const TableState untouched = sc.table;
    const BallId first = sim.firstBallHit(untouched, sc.shot);
    CHECK(spec::sameTable(untouched, sc.table));  // not modified
    const auto it = std::find_if(
        log.begin(), log.end(), [](const Event& e) { return e.type == EventType::kBallCollision; });
    if (it == log.end()) {
      CHECK(first == kUnknownBall);
    } else {
      ++with_contact;
      CHECK(it->ball1 == kCueBall);  // only the cue ball moves before the first contact
      CHECK(first == it->ball2);
    }
    CHECK(out.summary.firstBallHit() == first);
  }
  CHECK(with_contact > 150);
}
