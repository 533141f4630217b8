// Step trees (issue 5 item 4, thesis §2.2): shots as chains of steps generated backwards from
// the pockets, each rated by the cue ball's margin of error and sorted easiest first.
//
// Steps live in one arena (a vector) and link by index; shots sharing a tail share its steps.
// A ShotGenerator keeps its arena between calls, so steady-state generation does not allocate.
#pragma once

#include <cstdint>
#include <vector>

#include "agent/shots/geometry.h"
#include "physics/events.h"
#include "physics/table_state.h"

namespace ghostball::agent::shots {

enum class StepType : std::uint8_t { kCueStrike, kPocket, kRail, kStrike, kKiss, kBoth };

// One event of a shot. `ball` travels from `start` over the directions `window` to the
// event: into `pocket` (kPocket), onto `cushion` (kRail), or into `other` at its ghost ball
// (kStrike), or onto `other` to be deflected along the stop-ball line (kKiss). `targets` are the
// event points at the window's two edges. `next` is the step that follows (the same ball after a
// rail, `other` after a strike), −1 after a pocket. A kBoth step is a strike whose striker's own
// path after the collision is followed too (§2.2.1, "ball both"): `next` continues with the
// struck ball, `branch` with the striker (kRail, kKiss and kPocket steps, −1 when it stopped).
struct Step {
  StepType type = StepType::kCueStrike;
  BallId ball = physics::kUnknownBall;
  BallId other = physics::kUnknownBall;
  Pocket pocket = Pocket::kUnknown;
  Cushion cushion = Cushion::kNone;
  Vec2 start;
  Vec2 target_first, target_second;
  AngleWindow window;
  std::int32_t next = -1;
  std::int32_t branch = -1;
};

enum class ShotType : std::uint8_t {
  kDirect,
  kBank,
  kKick,
  kKickBank,
  kCombination,
  kPulk,
  kKiss,
};
inline constexpr int kShotTypes = 7;
const char* shotTypeName(ShotType t);

struct Shot {
  std::int32_t root = -1;  // the kCueStrike step
  ShotType type = ShotType::kDirect;
  BallId ball = physics::kUnknownBall;  // the ball to be pocketed
  Pocket pocket = Pocket::kUnknown;
  BallId first = physics::kUnknownBall;  // the first object ball the cue ball strikes
  double margin_deg = 0.0;  // the cue ball's margin of error: the rating, larger is easier
  double phi_deg = 0.0;     // the cue ball's aim, FastFiz phi in [0, 360)
  int object_balls = 0;
  int cue_rails = 0;
  int object_rails = 0;
  int kisses = 0;
};

struct ShotOptions {
  int depth = 2;        // ball-ball strikes up to the pocketed ball (2: combinations)
  bool direct = false;  // true: no cushions and no kisses
  // Widen corner pocket windows over their adjacent cushions (pocketWindow's cushion_assist).
  bool cushion_assist = true;
  std::uint32_t pocketable = 0xFFFEu;  // bit k: ball k may be the pocketed ball
  std::uint32_t first_hit = 0xFFFEu;   // bit k: the cue ball may strike ball k first
  double max_cut_deg = 80.0;
  double min_margin_deg = 0.01;
  // Two balls closer than 2R + this (m) count as frozen: a pulk when they point at a pocket.
  double pulk_gap = 0.002;
};

class ShotGenerator {
 public:
  // The candidate shots on `table` for its cue ball, easiest first. Valid until the next call.
  const std::vector<Shot>& generate(const physics::TableState& table, const ShotOptions& options);

  // The "both" step (§2.2.1–2.2.2): turns the cue ball's strike of shot `shot` into a kBoth step
  // whose branch follows the cue ball from that contact, one step per cue-ball event of `log`
  // after it (the shot simulated, as JPool does "only if the shot is chosen for further
  // investigation"; a kiss shot's strike is the cue ball's second ball contact).
  // The branch's steps run between the event positions (target_first = target_second) and have
  // no window. Returns the branch's first step, or −1 when the cue ball strikes no ball in the
  // log or had no event after it. Valid until the next generate().
  std::int32_t addBranch(std::size_t shot, const physics::EventLog& log);

  const std::vector<Shot>& shots() const { return shots_; }
  const std::vector<Step>& steps() const { return steps_; }
  const Step& step(std::int32_t i) const { return steps_[static_cast<std::size_t>(i)]; }

 private:
  // A ball's chain to a pocket still waiting for its striker (thesis "undoneShots").
  struct Pending {
    std::int32_t step;  // the chain's first step; its ball is `ball`
    BallId ball;
    Vec2 pos;
    AngleWindow window;  // `ball`'s directions at `pos`
    std::uint32_t used;  // balls in the chain
    BallId pocketed;
    Pocket pocket;
    int object_balls;
    int object_rails;
    bool pulk;
  };
  std::int32_t add(const Step& s);
  void finish(const Pending& p, std::int32_t first_cue_step, const AngleWindow& cue_window,
              int cue_rails, BallId kissed = physics::kUnknownBall);

  std::vector<Step> steps_;
  std::vector<Shot> shots_;
  std::vector<Pending> undone_;
  std::vector<Pending> next_undone_;
};

// A seeded random position: the cue ball and `object_balls` object balls (ids 1..), uniform on
// the table, not overlapping and not past a pocket line. For tests and benchmarks.
physics::TableState randomTable(std::uint64_t seed, int object_balls);

}  // namespace ghostball::agent::shots
