#include "agent/shots/step_tree.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "physics/constants.h"

namespace ghostball::agent::shots {
namespace {

using physics::kBallRadius;
using physics::kCueBall;

constexpr double R = kBallRadius;

AngleWindow between(Vec2 from_a, Vec2 to_a, Vec2 from_b, Vec2 to_b) {
  const double a = angleOf(to_a - from_a);
  const double b = angleOf(to_b - from_b);
  const double d = wrapAngle(b - a);
  return d >= 0.0 ? AngleWindow{a, d} : AngleWindow{b, -d};
}

// A step that starts where a leg leaves its cushion or kiss: it runs from the contacts to the
// targets, and its window is the span of those directions.
void startAfterContact(Step& step, const Leg& leg) {
  step.start = (leg.via_first + leg.via_second) * 0.5;
  step.target_first = leg.target_first;
  step.target_second = leg.target_second;
  step.window = between(leg.via_first, leg.target_first, leg.via_second, leg.target_second);
}

Cushion cushionOf(physics::Rail r) {
  switch (r) {
    case physics::Rail::kSW:
    case physics::Rail::kNW:
      return Cushion::kWest;
    case physics::Rail::kNE:
    case physics::Rail::kSE:
      return Cushion::kEast;
    case physics::Rail::kN:
      return Cushion::kNorth;
    case physics::Rail::kS:
      return Cushion::kSouth;
    case physics::Rail::kUnknown:
      break;
  }
  return Cushion::kNone;
}

}  // namespace

const char* shotTypeName(ShotType t) {
  switch (t) {
    case ShotType::kDirect:
      return "direct";
    case ShotType::kBank:
      return "bank";
    case ShotType::kKick:
      return "kick";
    case ShotType::kKickBank:
      return "kick-bank";
    case ShotType::kCombination:
      return "combination";
    case ShotType::kPulk:
      return "pulk";
    case ShotType::kKiss:
      return "kiss";
  }
  return "?";
}

std::int32_t ShotGenerator::add(const Step& s) {
  steps_.push_back(s);
  return static_cast<std::int32_t>(steps_.size() - 1);
}

void ShotGenerator::finish(const Pending& p, std::int32_t first_cue_step,
                           const AngleWindow& cue_window, int cue_rails, BallId kissed) {
  Step root;
  root.type = StepType::kCueStrike;
  root.ball = kCueBall;
  root.start = step(first_cue_step).start;
  root.window = cue_window;
  root.next = first_cue_step;
  Shot shot;
  shot.root = add(root);
  shot.ball = p.pocketed;
  shot.pocket = p.pocket;
  shot.first = kissed != physics::kUnknownBall ? kissed : p.ball;
  shot.kisses = kissed != physics::kUnknownBall ? 1 : 0;
  shot.margin_deg = cue_window.marginDegrees();
  double phi = physics::radiansToDegrees(wrapAngle(cue_window.aim()));
  if (phi < 0.0) phi += 360.0;
  shot.phi_deg = phi;
  shot.object_balls = p.object_balls;
  shot.cue_rails = cue_rails;
  shot.object_rails = p.object_rails;
  if (shot.kisses > 0) {
    shot.type = ShotType::kKiss;
  } else if (p.object_balls >= 2) {
    shot.type = p.pulk ? ShotType::kPulk : ShotType::kCombination;
  } else if (cue_rails > 0 && p.object_rails > 0) {
    shot.type = ShotType::kKickBank;
  } else if (cue_rails > 0) {
    shot.type = ShotType::kKick;
  } else if (p.object_rails > 0) {
    shot.type = ShotType::kBank;
  } else {
    shot.type = ShotType::kDirect;
  }
  shots_.push_back(shot);
}

std::int32_t ShotGenerator::addBranch(std::size_t shot, const physics::EventLog& log) {
  if (shot >= shots_.size()) return -1;
  // The shot's strike by the cue ball: the last cue-ball step of its chain.
  std::int32_t strike = -1;
  for (std::int32_t i = shots_[shot].root; i >= 0; i = step(i).next) {
    const Step& st = step(i);
    if (st.ball != kCueBall) break;
    if (st.type == StepType::kStrike || st.type == StepType::kBoth) strike = i;
  }
  if (strike < 0) return -1;
  std::int32_t first = -1;
  std::int32_t last = -1;
  // A kiss shot's cue ball touches the kissed ball before it strikes.
  int contacts_to_strike = 1 + shots_[shot].kisses;
  bool struck = false;
  Vec2 from;
  for (const physics::Event& e : log) {
    const bool is_first = e.ball1 == kCueBall;
    const bool is_second = e.type == physics::EventType::kBallCollision && e.ball2 == kCueBall;
    if (!is_first && !is_second) continue;
    const Vec2 at = (is_first ? e.ball1_after : e.ball2_after).pos;
    if (!struck) {
      // The branch starts at the cue ball's planned strike.
      if (e.type == physics::EventType::kBallCollision && --contacts_to_strike == 0) {
        struck = true;
        from = at;
      }
      continue;
    }
    Step b;
    b.ball = kCueBall;
    b.start = from;
    b.target_first = b.target_second = at;
    if (e.type == physics::EventType::kRailCollision) {
      b.type = StepType::kRail;
      b.cushion = cushionOf(e.rail);
    } else if (e.type == physics::EventType::kBallCollision) {
      b.type = StepType::kKiss;
      b.other = is_first ? e.ball2 : e.ball1;
    } else if (e.type == physics::EventType::kPocketed) {
      b.type = StepType::kPocket;
      b.pocket = e.pocket;
    } else {
      continue;  // motion changes and the stop: the path goes on from the last contact
    }
    const std::int32_t k = add(b);
    if (last >= 0) {
      steps_[static_cast<std::size_t>(last)].next = k;
    } else {
      first = k;
    }
    last = k;
    from = at;
    if (b.type == StepType::kPocket) break;
  }
  if (!struck) return -1;
  Step& s = steps_[static_cast<std::size_t>(strike)];
  s.type = StepType::kBoth;
  s.branch = first;
  return first;
}

const std::vector<Shot>& ShotGenerator::generate(const physics::TableState& table,
                                                 const ShotOptions& o) {
  steps_.clear();
  shots_.clear();
  undone_.clear();
  const Obstacles obs = obstaclesOf(table);
  const double max_cut = physics::degreesToRadians(o.max_cut_deg);
  const double min_width = physics::degreesToRadians(o.min_margin_deg);
  const physics::Ball* cue = table.find(kCueBall);
  const bool have_cue = cue != nullptr && physics::isInPlay(cue->state);
  const std::uint32_t cue_bit = ballBit(kCueBall);

  // Pocketing ways: every pocketable ball into every pocket, directly or over one cushion.
  for (int i = 0; i < obs.count; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const BallId b = obs.id[k];
    const Vec2 pos = obs.pos[k];
    if (b == kCueBall || (o.pocketable & ballBit(b)) == 0) continue;
    const std::uint32_t ignore = ballBit(b) | cue_bit;
    for (const PocketMouth& m : pocketMouths()) {
      if (const auto w =
              pocketWindow(pos, m.pocket, obs, ignore, min_width, o.cushion_assist && !o.direct)) {
        Step s;
        s.type = StepType::kPocket;
        s.ball = b;
        s.pocket = m.pocket;
        s.start = pos;
        s.target_first = m.first;
        s.target_second = m.second;
        s.window = *w;
        undone_.push_back({add(s), b, pos, *w, ballBit(b), b, m.pocket, 1, 0, false});
      }
      if (o.direct) continue;
      for (Cushion c : kCushions) {
        LegQuery q;
        q.start = pos;
        q.cushion = c;
        q.segment_first = m.first;
        q.segment_second = m.second;
        q.ignore = ignore;
        const auto leg = solveLeg(q, obs, min_width);
        if (!leg) continue;
        Step p;
        p.type = StepType::kPocket;
        p.ball = b;
        p.pocket = m.pocket;
        startAfterContact(p, *leg);
        const std::int32_t pocket_step = add(p);
        Step r;
        r.type = StepType::kRail;
        r.ball = b;
        r.cushion = c;
        r.start = pos;
        r.target_first = leg->via_first;
        r.target_second = leg->via_second;
        r.window = leg->window;
        r.next = pocket_step;
        undone_.push_back({add(r), b, pos, leg->window, ballBit(b), b, m.pocket, 1, 1, false});
      }
    }
  }

  // Backwards, one ball-ball strike per level: the cue ball finishes a shot, another ball
  // extends the chain for the next level.
  const double pulk_dist = 2.0 * R + o.pulk_gap;
  for (int level = 1; level <= o.depth; ++level) {
    next_undone_.clear();
    for (const Pending& e : undone_) {
      if (have_cue && (o.first_hit & ballBit(e.ball)) != 0) {
        LegQuery q;
        q.start = cue->pos;
        q.ghost_target = true;
        q.object = e.pos;
        q.object_window = e.window;
        q.max_cut = max_cut;
        q.ignore = cue_bit | ballBit(e.ball);
        for (int c = -1; c < (o.direct ? 0 : 4); ++c) {
          q.cushion = c < 0 ? Cushion::kNone : kCushions[static_cast<std::size_t>(c)];
          const auto leg = solveLeg(q, obs, min_width);
          if (!leg) continue;
          Step s;
          s.type = StepType::kStrike;
          s.ball = kCueBall;
          s.other = e.ball;
          s.target_first = leg->target_first;
          s.target_second = leg->target_second;
          s.next = e.step;
          if (c < 0) {
            s.start = cue->pos;
            s.window = leg->window;
            finish(e, add(s), leg->window, 0);
            continue;
          }
          startAfterContact(s, *leg);
          Step r;
          r.type = StepType::kRail;
          r.ball = kCueBall;
          r.cushion = q.cushion;
          r.start = cue->pos;
          r.target_first = leg->via_first;
          r.target_second = leg->via_second;
          r.window = leg->window;
          r.next = add(s);
          finish(e, add(r), leg->window, 1);
        }
        // Kiss shots (figure 2.5): the cue ball kisses another ball onto the ghost ball of a
        // ball running straight to its pocket (not of combinations or banks: too rare to pay).
        const bool kisses = !o.direct && e.object_balls == 1 && e.object_rails == 0;
        for (int i = 0; i < obs.count && kisses; ++i) {
          const auto k = static_cast<std::size_t>(i);
          const BallId kissed = obs.id[k];
          if (kissed == kCueBall || (e.used & ballBit(kissed)) != 0 ||
              (o.first_hit & ballBit(kissed)) == 0) {
            continue;
          }
          q.cushion = Cushion::kNone;
          q.kiss = true;
          q.quick_reject = true;
          q.kissed = obs.pos[k];
          q.ignore = cue_bit | ballBit(e.ball) | ballBit(kissed);
          for (int side : {-1, 1}) {
            q.kiss_side = side;
            const auto leg = solveLeg(q, obs, min_width);
            if (!leg) continue;
            Step s;
            s.type = StepType::kStrike;
            s.ball = kCueBall;
            s.other = e.ball;
            startAfterContact(s, *leg);
            s.next = e.step;
            Step kiss;
            kiss.type = StepType::kKiss;
            kiss.ball = kCueBall;
            kiss.other = kissed;
            kiss.start = cue->pos;
            kiss.target_first = leg->via_first;
            kiss.target_second = leg->via_second;
            kiss.window = leg->window;
            kiss.next = add(s);
            finish(e, add(kiss), leg->window, 0, kissed);
          }
        }
      }
      if (level == o.depth) continue;
      for (int i = 0; i < obs.count; ++i) {
        const auto k = static_cast<std::size_t>(i);
        const BallId x = obs.id[k];
        if (x == kCueBall || (e.used & ballBit(x)) != 0) continue;
        const Vec2 xpos = obs.pos[k];
        Step s;
        s.type = StepType::kStrike;
        s.ball = x;
        s.other = e.ball;
        s.start = xpos;
        s.next = e.step;
        bool pulk = false;
        if (norm(e.pos - xpos) < pulk_dist) {
          // Frozen: the struck ball leaves along the line of centres whatever x's direction.
          const double line = angleOf(e.pos - xpos);
          const double off = wrapAngle(line - e.window.right);
          if (off < 0.0 || off > e.window.width) continue;
          const double spread = 0.5 * physics::kPi - max_cut * 0.5;
          s.window = {line - spread, 2.0 * spread};
          s.target_first = s.target_second = e.pos - unitVector(line) * (2.0 * R);
          pulk = true;
        } else {
          LegQuery q;
          q.start = xpos;
          q.ghost_target = true;
          q.object = e.pos;
          q.object_window = e.window;
          q.max_cut = max_cut;
          q.ignore = cue_bit | ballBit(x) | ballBit(e.ball);
          const auto leg = solveLeg(q, obs, min_width);
          if (!leg) continue;
          s.window = leg->window;
          s.target_first = leg->target_first;
          s.target_second = leg->target_second;
        }
        next_undone_.push_back({add(s), x, xpos, s.window, e.used | ballBit(x), e.pocketed,
                                e.pocket, e.object_balls + 1, e.object_rails, pulk || e.pulk});
      }
    }
    undone_.swap(next_undone_);
  }
  std::stable_sort(shots_.begin(), shots_.end(),
                   [](const Shot& a, const Shot& b) { return a.margin_deg > b.margin_deg; });
  return shots_;
}

physics::TableState randomTable(std::uint64_t seed, int object_balls) {
  std::mt19937_64 rng(seed);
  auto uniform = [&rng](double lo, double hi) {
    const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;
    return lo + (hi - lo) * u;
  };
  constexpr double W = physics::kTableWidth;
  constexpr double L = physics::kTableLength;
  constexpr double D = physics::kCornerPocketInset;
  constexpr double kGap = 0.001;
  physics::TableState t;
  for (BallId id = 0; id <= object_balls && id < physics::kMaxBalls; ++id) {
    for (int attempt = 0; attempt < 10000; ++attempt) {
      const Vec2 p{uniform(R + kGap, W - R - kGap), uniform(R + kGap, L - R - kGap)};
      // Inside every corner pocket line (spec §1), with room to spare.
      const double m = D + R + 0.02;
      if (p.x + p.y < m || p.x - p.y > W - m || p.y - p.x > L - m || p.x + p.y > W + L - m) {
        continue;
      }
      bool free = true;
      for (const physics::Ball& b : t) {
        if (norm(b.pos - p) < 2.0 * R + kGap) free = false;
      }
      if (!free) continue;
      t.setBall(id, physics::BallState::kStationary, p);
      break;
    }
  }
  return t;
}

}  // namespace ghostball::agent::shots
