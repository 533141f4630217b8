// Aiming geometry of the JPool planner (issue 5, thesis §2.1) on FastFiz's table (spec §1):
// pocket windows, ghost balls with the cue ball's margin of error, and cushion aiming with
// FastFiz's rail law (spec §7.2), not a mirror. Pure geometry: no physics is simulated here.
//
// Directions are angles in radians, counter-clockwise from +x (FastFiz's phi, in radians).
// A window of directions is [right, right + width]: seen by the travelling ball, `right` is its
// rightmost (clockwise) limiting direction and right + width its leftmost.
#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include "physics/ball.h"
#include "physics/constants.h"
#include "physics/table.h"
#include "physics/table_state.h"
#include "physics/vec.h"

namespace ghostball::agent::shots {

using physics::BallId;
using physics::Pocket;
using physics::Vec2;

struct AngleWindow {
  double right = 0.0;  // rad
  double width = 0.0;  // rad, > 0

  double left() const { return right + width; }
  double aim() const { return right + 0.5 * width; }  // the largest margin to both sides
  double marginDegrees() const;
};

// Angle helpers.
double angleOf(Vec2 v);      // atan2, in (−π, π]
double wrapAngle(double a);  // into (−π, π]
Vec2 unitVector(double angle);

// The line a ball's centre must cross to drop (spec §1): the corner pocket's diagonal between
// the two cushion lines, or the side pocket window on x = R / x = W − R. `first` and `second`
// are its ends.
struct PocketMouth {
  Pocket pocket;
  Vec2 first;
  Vec2 second;
};
const std::array<PocketMouth, 6>& pocketMouths();

// The balls that may block a path: in-play positions and ids, in table order.
struct Obstacles {
  std::array<Vec2, physics::kMaxBalls> pos{};
  std::array<BallId, physics::kMaxBalls> id{};
  int count = 0;
};
Obstacles obstaclesOf(const physics::TableState& table);
inline constexpr std::uint32_t ballBit(BallId id) {
  return std::uint32_t{1} << static_cast<unsigned>(id);
}
// Whether a ball's centre moving straight from `a` to `b` stays `clearance` (m) or more from
// every obstacle not in `ignore`; at 2R the balls do not touch.
bool segmentClear(Vec2 a, Vec2 b, const Obstacles& obstacles, std::uint32_t ignore,
                  double clearance = 2.0 * physics::kBallRadius);

// Item 1, §2.1.1: the directions from `ball` whose straight path pockets it in `pocket` (its
// centre crosses the mouth), narrowed by every obstacle not in `ignore` that the ball would
// touch on the way; the widest free sub-window is kept. Empty when closed (margins crossed)
// or narrower than `min_width` (rad). With `cushion_assist`, a corner pocket's window is first
// widened over each adjacent cushion as far as the rail law still sends the ball across the
// mouth (figure 2.1, right); the short rebound leg itself is not tested for blockers.
std::optional<AngleWindow> pocketWindow(Vec2 ball, Pocket pocket, const Obstacles& obstacles,
                                        std::uint32_t ignore, double min_width = 1e-6,
                                        bool cushion_assist = false);

// pocketWindow in two parts, for callers that keep a window and redo it only when a ball that
// can narrow it moves (the planner's ball difficulties): the mouth seen from `ball` before any
// obstacle (empty when the ball is not on the table side of the mouth), and the part of it a
// ball at `obstacle` blocks, relative to full.right and clipped to [0, full.width] (empty when
// none). pocketWindow is exactly these two with the widest free sub-window kept.
struct PocketWedge {
  AngleWindow full;
  double reach = 0.0;  // m, to the farther end of the mouth
  Vec2 right_edge{};   // unit vectors along full.right and full.left()
  Vec2 left_edge{};
};
std::optional<PocketWedge> pocketWedge(Vec2 ball, Pocket pocket, bool cushion_assist);
struct BlockedPart {
  double lo = 0.0;  // rad
  double hi = 0.0;  // rad, > lo
};
std::optional<BlockedPart> blockedPart(const PocketWedge& wedge, Vec2 ball, Vec2 obstacle);

// Item 2, §2.1.2: the ghost ball, where the striking ball's centre must be at contact to send
// `object` along `direction` (any length): object − 2R·direction/|direction|.
Vec2 ghostBall(Vec2 object, Vec2 direction);
// The same for a unit `direction`: object − 2R·direction.
Vec2 ghostBallAlong(Vec2 object, Vec2 unit_direction);
// The cut angle (rad) when a ball arriving along `approach` strikes an object ball so that it
// leaves along `object_direction`. Strikes with a cut angle ≥ 90° are not reachable: the
// striking ball would touch the object ball elsewhere first.
double cutAngle(Vec2 approach, Vec2 object_direction);
// §2.1.2.2: a kissing ball leaves along the stop-ball line, perpendicular to the line of
// centres, on the side of its incoming direction. Zero vector for a head-on contact.
Vec2 kissDeflection(Vec2 incoming, Vec2 mover_at_contact, Vec2 kissed);

// Item 3, §2.1.3: FastFiz's cushions are the four ball-centre lines (spec §1, §7.2).
enum class Cushion : std::uint8_t { kSouth = 0, kNorth = 1, kWest = 2, kEast = 3, kNone = 4 };
inline constexpr std::array<Cushion, 4> kCushions = {Cushion::kSouth, Cushion::kNorth,
                                                     Cushion::kWest, Cushion::kEast};
// The rail law: along the rail ×0.9, into the rail ×−0.6 (constants.h).
Vec2 railRebound(Vec2 velocity, Cushion cushion);
// The point on `cushion`'s line where a ball travelling straight from `from` must touch so that,
// after the rail law, it runs straight through `to`. Empty when a point is off the table side
// or the contact lies in a pocket mouth or within `margin` (m) of one. With k = 0.9/0.6 and
// h the distances from the line, s the coordinates along it: s_c = (s_to·h_from +
// k·h_to·s_from) / (h_from + k·h_to); a mirror would have k = 1.
std::optional<Vec2> railContact(Vec2 from, Vec2 to, Cushion cushion, double margin = 0.005);

// Where a ball must touch `kissed` (its centre 2R from it) to leave along the stop-ball line
// straight through `to`: (to − Q)·(kissed − Q) = 0. `side` picks one of the two solutions.
std::optional<Vec2> kissContact(Vec2 to, Vec2 kissed, int side);

// Item 2 (+3): one straight leg of a moving ball to a target range, optionally over one
// cushion. The targets are the points s ∈ [0, 1] of either a segment (a pocket mouth) or the
// ghost balls of a struck ball over its window of directions. Solved by sampling s and
// bisecting the edges of the widest run of samples that are reachable (cut angle ≤ max_cut),
// have a valid cushion contact and are clear of the obstacles not in `ignore`.
struct LegQuery {
  Vec2 start;
  Cushion cushion = Cushion::kNone;
  bool ghost_target = false;
  Vec2 segment_first, segment_second;  // segment targets
  Vec2 object;                         // ghost targets: the struck ball and its directions
  AngleWindow object_window;
  double max_cut = 1.3962634015954636;  // rad (80°)
  std::uint32_t ignore = 0;             // obstacle ids not to test
  // A kiss on the way (§2.1.2.2): the ball touches `kissed` on its `kiss_side` (+1: the
  // contact point is counter-clockwise of the kissed ball → target line) and leaves along the
  // stop-ball line towards the target. Exclusive with `cushion`; add `kissed` to `ignore`.
  bool kiss = false;
  Vec2 kissed;
  int kiss_side = 1;
  // Give up when the middle target is not reachable (cheap pre-filter for rare leg kinds).
  bool quick_reject = false;
};
struct Leg {
  AngleWindow window;    // the moving ball's directions at `start`
  double s_first = 0.0;  // the valid target range, s_first < s_second
  double s_second = 0.0;
  Vec2 target_first, target_second;  // targets at s_first / s_second
  Vec2 via_first, via_second;        // cushion or kiss contacts (= targets without either)
  AngleWindow object_window;         // ghost targets: the struck ball's reachable directions
};
std::optional<Leg> solveLeg(const LegQuery& query, const Obstacles& obstacles,
                            double min_width = 1e-6);

// Item 2 as a single call, §2.1.2.1 and figure 2.3: the cue ball's margin of error for
// sending `object` anywhere in `object_window`, with the window first rotated to the first
// reachable direction for thin cuts (cut angle ≤ max_cut), and the cue path kept clear.
struct StrikeWindow {
  AngleWindow cue;     // cue-ball directions
  AngleWindow object;  // the reachable part of the object window
  Vec2 ghost_first, ghost_second;
};
std::optional<StrikeWindow> strikeWindow(Vec2 cue, Vec2 object, AngleWindow object_window,
                                         const Obstacles& obstacles, std::uint32_t ignore,
                                         double max_cut = 1.3962634015954636);

}  // namespace ghostball::agent::shots
