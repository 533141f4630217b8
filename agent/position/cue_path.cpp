#include "agent/position/cue_path.h"

#include <algorithm>
#include <cmath>

#include "physics/constants.h"
#include "physics/motion.h"

namespace ghostball::agent::position {
namespace {

constexpr int kMaxSamplesPerStretch = 2000;  // a 20 m stretch at 1 cm: beyond any FastFiz shot

}  // namespace

void cuePathFromLog(const physics::EventLog& log, CuePath& out, double max_step) {
  out.points.clear();
  out.first_contact = -1;
  out.pocketed = false;
  const double step = std::max(max_step, 1e-4);
  bool started = false;
  physics::Ball cue;
  double t = 0.0;  // s, the time of `cue`'s state
  for (const physics::Event& e : log) {
    const bool first = e.ball1 == physics::kCueBall;
    const bool second =
        e.type == physics::EventType::kBallCollision && e.ball2 == physics::kCueBall;
    if (!first && !second) continue;
    const physics::Ball& after = first ? e.ball1_after : e.ball2_after;
    if (!started) {
      started = e.type == physics::EventType::kCueStrike;
      if (!started) continue;
    } else {
      // The stretch since the last event: friction accelerates a ball by at most μ_s·g (spec
      // §4; a sliding ball with spin can speed up), so |v|·dt + ½·μ_s·g·dt² bounds its length.
      const double dt = e.time - t;
      const double bound =
          norm(cue.vel) * dt + 0.5 * physics::kMuSliding * physics::kGravity * dt * dt;
      const int n = std::clamp(static_cast<int>(std::ceil(bound / step)), 1, kMaxSamplesPerStretch);
      for (int i = 1; i < n; ++i) {
        physics::Ball b = cue;
        if (!physics::advance(b, dt * i / n)) break;
        out.points.push_back(b.pos);
      }
    }
    out.points.push_back(after.pos);
    cue = after;
    t = e.time;
    if (e.type == physics::EventType::kBallCollision && out.first_contact < 0) {
      out.first_contact = static_cast<int>(out.points.size()) - 1;
    }
    if (e.type == physics::EventType::kPocketed) {
      out.pocketed = true;
      break;
    }
  }
}

std::vector<Vec2> afterFirstContact(const CuePath& path) {
  if (path.first_contact < 0) return {};
  return {path.points.begin() + path.first_contact, path.points.end()};
}

}  // namespace ghostball::agent::position
