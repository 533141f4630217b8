// Independent reference values for the physics tests.
//
// Everything here is transcribed from shared/spec/fastfiz-reference.md (§2 constants, §5 cue
// strike formula) and deliberately does NOT use physics/constants.h or any physics code: a wrong
// constant or formula in the implementation must make the tests fail, not silently agree.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>

#include "physics/ball.h"
#include "physics/events.h"
#include "physics/table_state.h"

namespace spec {

// §2, as literals.
inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double R = 0.028575;                               // m
inline constexpr double kBallMass = 163.01;                         // g
inline constexpr double kCueMass = 160.0 / 0.302631579;             // g
inline constexpr double kInertia = 0.4 * 160.0 * R * R * 0.995473;  // g m², = 0.0520213882
inline constexpr double kC1 = 0.999425;
inline constexpr double g = 9.81;
inline constexpr double kMuS = 0.2;
inline constexpr double kMuR = 0.015;
inline constexpr double kMuSp = 0.044;
inline constexpr double kMuBB = 0.01;
inline constexpr double kBBSpinDivisor = 1.000575;
inline constexpr double W = 1.116;  // table width, x
inline constexpr double L = 2.236;  // table length, y
inline constexpr double kVelocityEpsilon = 1e-10;
inline constexpr double kDitherSigma = R * 5e-5 / 3.0;  // 4.7625e-7 m

inline double rad(double deg) {
  return deg * kPi / 180.0;
}

// §5, written out term by term from the spec text.
struct Strike {
  double force = 0;
  double vx = 0, vy = 0;
  double wx = 0, wy = 0, wz = 0;
};

inline Strike cueStrike(double a_mm, double b_mm, double theta_deg, double phi_deg, double V) {
  const double a = -a_mm / 1000.0;  // sign flipped, metres
  const double b = b_mm / 1000.0;
  const double c = std::sqrt(R * R - a * a - b * b);
  const double th = rad(theta_deg);
  const double ph = rad(phi_deg);
  const double m = kBallMass;
  const double F =
      2.0 * m * V /
      (1.0 + m / kCueMass +
       kC1 * (5.0 / (2.0 * R * R)) *
           (a * a + b * b * std::cos(th) * std::cos(th) + c * c * std::sin(th) * std::sin(th) -
            2.0 * b * c * std::cos(th) * std::sin(th)));
  Strike s;
  s.force = F;
  const double speed = F * std::cos(th) / m;
  s.vx = speed * std::cos(ph);
  s.vy = speed * std::sin(ph);
  const double wbx = (-c * F * std::sin(th) + b * F * std::cos(th)) / kInertia;
  const double wby = (a * F * std::sin(th)) / kInertia;
  const double wbz = (-a * F * std::cos(th)) / kInertia;
  // ω = Rz(φ + 90°) ω_ball.
  const double rot = ph + kPi / 2.0;
  s.wx = wbx * std::cos(rot) - wby * std::sin(rot);
  s.wy = wbx * std::sin(rot) + wby * std::cos(rot);
  s.wz = wbz;
  return s;
}

// Kinetic energy in units of the ball mass (J/kg-equivalent: m = 1). The rotational term uses
// I = (2/5) m R², the inertia the §4 motion equations imply (their 5/(2R) spin rate), so that
// sliding friction is exactly dissipative in the model; see properties_test.cpp.
inline double kineticEnergy(const ghostball::physics::Ball& b) {
  const double v2 = b.vel.x * b.vel.x + b.vel.y * b.vel.y;
  const double w2 = b.spin.x * b.spin.x + b.spin.y * b.spin.y + b.spin.z * b.spin.z;
  return 0.5 * v2 + 0.2 * R * R * w2;
}

inline double translationalEnergy(const ghostball::physics::Ball& b) {
  return 0.5 * (b.vel.x * b.vel.x + b.vel.y * b.vel.y);
}

// Bit-level equality (distinguishes -0.0 from 0.0 and would flag NaN payload differences).
inline bool same(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

inline bool sameBall(const ghostball::physics::Ball& p, const ghostball::physics::Ball& q) {
  return same(p.pos.x, q.pos.x) && same(p.pos.y, q.pos.y) && same(p.vel.x, q.vel.x) &&
         same(p.vel.y, q.vel.y) && same(p.spin.x, q.spin.x) && same(p.spin.y, q.spin.y) &&
         same(p.spin.z, q.spin.z) && p.state == q.state && p.id == q.id;
}

inline bool sameTable(const ghostball::physics::TableState& p,
                      const ghostball::physics::TableState& q) {
  if (p.count != q.count) return false;
  for (int i = 0; i < p.count; ++i) {
    if (!sameBall(p.balls[i], q.balls[i])) return false;
  }
  return true;
}

inline bool sameEvent(const ghostball::physics::Event& p, const ghostball::physics::Event& q) {
  return same(p.time, q.time) && p.type == q.type && p.ball1 == q.ball1 && p.ball2 == q.ball2 &&
         p.rail == q.rail && p.pocket == q.pocket && sameBall(p.ball1_after, q.ball1_after) &&
         sameBall(p.ball2_after, q.ball2_after);
}

}  // namespace spec
