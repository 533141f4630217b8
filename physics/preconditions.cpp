#include "physics/preconditions.h"

#include <cmath>

#include "physics/constants.h"

namespace ghostball::physics {
namespace {

struct Point3 {
  double x, y, z;
};

Point3 operator-(Point3 p, Point3 q) {
  return {p.x - q.x, p.y - q.y, p.z - q.z};
}
double dot3(Point3 p, Point3 q) {
  return p.x * q.x + p.y * q.y + p.z * q.z;
}

// The cue is a zero-thickness segment from the tip p1 to the butt p2 (§8).
bool cueHitsBall(Point3 p1, Point3 l, Point3 ball_centre) {
  const Point3 q = ball_centre - p1;
  const double lq = dot3(l, q);
  // FastFiz uses D itself where the sphere test needs √D; replicated on purpose (§16.3).
  const double d = lq * lq - dot3(q, q) + kBallRadius * kBallRadius;
  if (fless(d, 0.0)) return false;
  auto inside = [](double root) { return fgreater(root, 0.0) && fless(root, kCueLength); };
  if (fequal(d, 0.0)) return inside(lq);
  return inside(lq - d) || inside(lq + d);
}

// Height of the cue where it leaves the table over one cushion plane, if it does.
bool cueHitsRail(Point3 p1, Point3 p2) {
  auto blocks = [&](double start, double end, double plane, bool leaves) {
    if (!leaves) return false;
    const double s = (plane - start) / (end - start);
    const double h = p1.z + s * (p2.z - p1.z);
    return flessequal(h, kRailHeight);
  };
  // Order: S, E, W, N (§8).
  if (blocks(p1.y, p2.y, 0.0, fgreater(p1.y, 0.0) && fless(p2.y, 0.0))) return true;
  if (blocks(p1.x, p2.x, kTableWidth, fless(p1.x, kTableWidth) && fgreater(p2.x, kTableWidth)))
    return true;
  if (blocks(p1.x, p2.x, 0.0, fgreater(p1.x, 0.0) && fless(p2.x, 0.0))) return true;
  if (blocks(p1.y, p2.y, kTableLength, fless(p1.y, kTableLength) && fgreater(p2.y, kTableLength)))
    return true;
  return false;
}

}  // namespace

std::uint32_t checkShotPreconditions(const TableState& state, const ShotParams& shot) {
  constexpr double R = kBallRadius;
  const double a = shot.a / 1000.0;                           // m, not negated here (§16.2)
  const double b = (shot.b + kEpsilonBMillimetres) / 1000.0;  // m
  const double theta = degreesToRadians(shot.theta + kEpsilonThetaDegrees);
  const double phi = degreesToRadians(shot.phi);

  std::uint32_t bits = 0;
  if (fgreater(shot.v, kMaxCueSpeed) || fless(shot.v, 0.0)) bits |= kBadVValue;
  if (fgreater(std::fabs(phi), 2.0 * kPi)) bits |= kBadPhiValue;
  if (fgreater(theta, degreesToRadians(kMaxThetaDegrees)) || fless(theta, 0.0))
    bits |= kBadThetaValue;
  if (fgreater(std::fabs(a), R)) bits |= kBadAValue;
  if (fgreater(std::fabs(b), R)) bits |= kBadBValue;
  if ((bits & (kBadAValue | kBadBValue)) != 0) return bits;
  const double c_squared = R * R - a * a - b * b;
  if (fless(c_squared, 0.0)) return bits | kBadAValue | kBadBValue;
  const double c = std::sqrt(c_squared);

  const Ball* cue = state.find(kCueBall);
  const Vec2 cue_pos = cue ? cue->pos : Vec2{};
  const double cos_p = std::cos(phi);
  const double sin_p = std::sin(phi);
  const double cos_t = std::cos(theta);
  const double sin_t = std::sin(theta);
  // Tip point, mirrored in x as FastFiz computes it (§8, §16.3).
  const Point3 p1{cue_pos.x + c * cos_p - a * sin_p, cue_pos.y - c * sin_p - a * cos_p, R + b};
  const Point3 p2{p1.x - kCueLength * cos_t * cos_p, p1.y - kCueLength * cos_t * sin_p,
                  p1.z + kCueLength * sin_t};
  const Point3 along = p2 - p1;
  const double len = std::sqrt(dot3(along, along));
  const Point3 l{along.x / len, along.y / len, along.z / len};

  for (const Ball& ball : state) {
    if (ball.id == kCueBall || !isInPlay(ball.state)) continue;
    if (cueHitsBall(p1, l, {ball.pos.x, ball.pos.y, R})) return bits | kCueStickCollision;
  }
  if (cueHitsRail(p1, p2)) bits |= kCueStickCollision;
  return bits;
}

std::uint32_t checkBallPlacement(const TableState& state) {
  constexpr double R = kBallRadius;
  std::uint32_t bits = 0;
  for (const Ball& ball : state) {
    if (!isInPlay(ball.state)) continue;
    if (fless(ball.pos.x, R) || fgreater(ball.pos.x, kTableWidth - R)) bits |= kBadXValue;
    if (fless(ball.pos.y, R) || fgreater(ball.pos.y, kTableLength - R)) bits |= kBadYValue;
  }
  for (int i = 0; i < state.count; ++i) {
    if (!isInPlay(state.balls[i].state)) continue;
    for (int j = i + 1; j < state.count; ++j) {
      if (!isInPlay(state.balls[j].state)) continue;
      const double d2 = normSquared(state.balls[i].pos - state.balls[j].pos);
      if (4.0 * R * R - d2 > kEpsilon) return bits | kBallOverlap;
    }
  }
  return bits;
}

std::string preconditionBitNames(std::uint32_t bits) {
  static constexpr const char* kNames[] = {"BAD_A_VAL",   "BAD_B_VAL",           "BAD_THETA_VAL",
                                           "BAD_PHI_VAL", "BAD_V_VAL",           "BAD_X_VAL",
                                           "BAD_Y_VAL",   "CUE_STICK_COLLISION", "BALL_OVERLAP"};
  std::string out;
  for (int i = 0; i < 9; ++i) {
    if ((bits & (1u << i)) == 0) continue;
    if (!out.empty()) out += '|';
    out += kNames[i];
  }
  return out.empty() ? "OK" : out;
}

}  // namespace ghostball::physics
