#include "agent/inverse/collision_inverse.h"

#include <array>
#include <cmath>

#include "physics/constants.h"

namespace ghostball::agent::inverse {
namespace {

using physics::kBallBallSpinDivisor;
using physics::kBallRadius;
using physics::kMuBallBall;

using Vec3d = std::array<double, 3>;
using Mat3 = std::array<Vec3d, 3>;

double det3(const Mat3& m) {
  return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
         m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
         m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

// Cramer's rule; false if the matrix is singular.
bool solve3(const Mat3& m, const Vec3d& rhs, Vec3d& x) {
  const double d = det3(m);
  if (!(std::fabs(d) > 0.0) || !std::isfinite(d)) return false;
  for (int c = 0; c < 3; ++c) {
    Mat3 mc = m;
    for (int r = 0; r < 3; ++r) mc[r][c] = rhs[r];
    x[c] = det3(mc) / d;
  }
  return true;
}

// The cue ball before the hit from the unknowns (v1y, ω1y, ω1z).
BallMotion cueFrom(double v1x, double w1x, const Vec3d& x) {
  return {{v1x, x[0]}, {w1x, x[1], x[2]}};
}

}  // namespace

Vec2 toCollisionFrame(Vec2 n, Vec2 v) {
  return {v.x * n.x + v.y * n.y, -v.x * n.y + v.y * n.x};
}
Vec3 toCollisionFrame(Vec2 n, Vec3 w) {
  return {w.x * n.x + w.y * n.y, -w.x * n.y + w.y * n.x, w.z};
}
Vec2 fromCollisionFrame(Vec2 n, Vec2 v) {
  return {v.x * n.x - v.y * n.y, v.x * n.y + v.y * n.x};
}
Vec3 fromCollisionFrame(Vec2 n, Vec3 w) {
  return {w.x * n.x - w.y * n.y, w.x * n.y + w.y * n.x, w.z};
}

HitResult hitRestingBall(const BallMotion& cue) {
  constexpr double R = kBallRadius;
  // Spec §7.1 in the order physics/collisions.cpp evaluates it.
  const double v0x = cue.vel.x;
  const Vec3 slip{cue.vel.x, cue.vel.y + R * cue.spin.z, -R * cue.spin.y};
  const double slip_norm = norm(slip);
  const double impulse = kMuBallBall * v0x * slip.y / slip_norm;
  const double k = -2.5 * kMuBallBall * v0x / slip_norm / R / kBallBallSpinDivisor;
  const Vec3 dw{0.0, -slip.z * k, slip.y * k};
  HitResult out;
  out.cue.vel = {0.0, cue.vel.y - impulse};
  out.cue.spin = cue.spin - dw;
  out.object.vel = {v0x, impulse};
  out.object.spin = dw;
  return out;
}

std::optional<ObjectExitNeeds> cueForObjectExit(const BallMotion& object_after) {
  constexpr double R = kBallRadius;
  const double v1x = object_after.vel.x;
  if (!(v1x > 0.0) || !std::isfinite(v1x)) return std::nullopt;
  // Eqs. 3.41–3.42 with the code's sign of the impulse: k = μ v1x ŝy, ω2'y = 2.5 μ v1x ŝz / (R d).
  const double sy = object_after.vel.y / (kMuBallBall * v1x);
  const double sz = object_after.spin.y * R * kBallBallSpinDivisor / (2.5 * kMuBallBall * v1x);
  const double sx2 = 1.0 - sy * sy - sz * sz;
  if (!(sx2 > 0.0)) return std::nullopt;          // more throw or spin than friction can give
  const double slip_norm = v1x / std::sqrt(sx2);  // eq. 3.43
  ObjectExitNeeds out;
  out.normal_speed = v1x;
  out.spin_y = -sz * slip_norm / R;  // eq. 3.44
  out.slip_y = sy * slip_norm;       // eq. 3.45
  out.consistency =
      std::fabs(object_after.spin.z + 2.5 * object_after.vel.y / (R * kBallBallSpinDivisor));
  return out;
}

std::optional<ObjectAim> aimForObjectVelocity(Vec2 object_pos, Vec2 object_vel, Vec2 cue_from,
                                              Vec3 spin_per_speed) {
  constexpr double R = kBallRadius;
  const double speed = norm(object_vel);
  if (!(speed > 0.0) || !std::isfinite(speed)) return std::nullopt;
  const double psi = std::atan2(object_vel.y, object_vel.x);
  double alpha = psi;
  ObjectAim aim{};
  double sy = 0.0;
  double cosine = 0.0;
  for (int i = 0; i < 60; ++i) {
    const Vec2 n{std::cos(alpha), std::sin(alpha)};
    const Vec2 ghost = object_pos - n * (2.0 * R);
    const Vec2 path = ghost - cue_from;
    const double path_len = norm(path);
    if (!(path_len > 0.0)) return std::nullopt;
    const Vec2 e = path / path_len;
    cosine = dot(e, n);
    if (!(cosine > 1e-6)) return std::nullopt;  // the cue ball would not reach the ghost
    const Vec2 left{-e.y, e.x};
    const Vec2 w_xy = e * spin_per_speed.x + left * spin_per_speed.y;
    const Vec2 e_f = toCollisionFrame(n, e);
    const Vec3 w_f = toCollisionFrame(n, Vec3{w_xy.x, w_xy.y, spin_per_speed.z});
    // Slip per unit cue speed (spec §7.1); only its direction matters.
    const Vec3 slip{e_f.x, e_f.y + R * w_f.z, -R * w_f.y};
    sy = slip.y / norm(slip);
    const double next = psi - std::atan(kMuBallBall * sy);
    aim.ghost = ghost;
    aim.normal = n;
    aim.cue_spin = Vec3{w_xy.x, w_xy.y, spin_per_speed.z};
    aim.cue_vel = e;
    const bool done = std::fabs(next - alpha) < 1e-15;
    alpha = next;
    if (done) break;
  }
  const double v1x = speed / std::sqrt(1.0 + kMuBallBall * kMuBallBall * sy * sy);
  const double cue_speed = v1x / cosine;
  aim.cue_vel = aim.cue_vel * cue_speed;
  aim.cue_spin = aim.cue_spin * cue_speed;
  aim.throw_angle = psi - std::atan2(aim.normal.y, aim.normal.x);
  return aim;
}

std::optional<BallMotion> cueBeforeHit(double normal_speed, double cue_vel_y_after,
                                       Vec3 cue_spin_after) {
  constexpr double R = kBallRadius;
  if (!(normal_speed > 0.0) || !std::isfinite(normal_speed)) return std::nullopt;
  const auto residual = [&](const Vec3d& x) {
    const HitResult h = hitRestingBall(cueFrom(normal_speed, cue_spin_after.x, x));
    return Vec3d{h.cue.vel.y - cue_vel_y_after, R * (h.cue.spin.y - cue_spin_after.y),
                 R * (h.cue.spin.z - cue_spin_after.z)};
  };
  // Friction moves the result by ~μ: the wanted state itself is a close first guess.
  Vec3d x{cue_vel_y_after, cue_spin_after.y, cue_spin_after.z};
  const double scale = normal_speed + std::fabs(cue_vel_y_after) + R * norm(cue_spin_after);
  for (int iter = 0; iter < 30; ++iter) {
    const Vec3d f = residual(x);
    const double size = std::fabs(f[0]) + std::fabs(f[1]) + std::fabs(f[2]);
    if (!std::isfinite(size)) return std::nullopt;
    if (size <= 1e-14 * scale) return cueFrom(normal_speed, cue_spin_after.x, x);
    Mat3 j{};
    for (int c = 0; c < 3; ++c) {
      Vec3d xh = x;
      const double h = 1e-7 * (1.0 + std::fabs(x[c]));
      xh[c] += h;
      const Vec3d fh = residual(xh);
      for (int r = 0; r < 3; ++r) j[r][c] = (fh[r] - f[r]) / h;
    }
    Vec3d dx{};
    if (!solve3(j, Vec3d{-f[0], -f[1], -f[2]}, dx)) return std::nullopt;
    for (int c = 0; c < 3; ++c) x[c] += dx[c];
  }
  const Vec3d f = residual(x);
  if (std::fabs(f[0]) + std::fabs(f[1]) + std::fabs(f[2]) > 1e-10 * scale) return std::nullopt;
  return cueFrom(normal_speed, cue_spin_after.x, x);
}

std::optional<BothNeeds> cueForBoth(Vec2 object_vel_after, double cue_vel_y_after,
                                    Vec3 cue_spin_after) {
  constexpr double R = kBallRadius;
  const double v1x = object_vel_after.x;
  if (!(v1x > 0.0) || !std::isfinite(v1x)) return std::nullopt;
  using Vec4 = std::array<double, 4>;
  const auto residual = [&](const Vec3d& x) {
    const HitResult h = hitRestingBall(cueFrom(v1x, cue_spin_after.x, x));
    return Vec4{h.cue.vel.y - cue_vel_y_after, R * (h.cue.spin.y - cue_spin_after.y),
                R * (h.cue.spin.z - cue_spin_after.z), h.object.vel.y - object_vel_after.y};
  };
  const auto size = [](const Vec4& f) {
    return std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2] + f[3] * f[3]);
  };
  // v1' y = v1y − k and k = v2' y: v1y = v1'y + v2'y is the natural first guess.
  Vec3d x{cue_vel_y_after + object_vel_after.y, cue_spin_after.y, cue_spin_after.z};
  for (int iter = 0; iter < 30; ++iter) {
    const Vec4 f = residual(x);
    if (!std::isfinite(size(f))) return std::nullopt;
    std::array<Vec3d, 4> j{};
    for (int c = 0; c < 3; ++c) {
      Vec3d xh = x;
      const double h = 1e-7 * (1.0 + std::fabs(x[c]));
      xh[c] += h;
      const Vec4 fh = residual(xh);
      for (int r = 0; r < 4; ++r) j[r][c] = (fh[r] - f[r]) / h;
    }
    Mat3 jtj{};
    Vec3d jtf{};
    for (int a = 0; a < 3; ++a) {
      for (int r = 0; r < 4; ++r) jtf[a] -= j[r][a] * f[r];
      for (int b = 0; b < 3; ++b)
        for (int r = 0; r < 4; ++r) jtj[a][b] += j[r][a] * j[r][b];
    }
    Vec3d dx{};
    if (!solve3(jtj, jtf, dx)) return std::nullopt;
    for (int c = 0; c < 3; ++c) x[c] += dx[c];
    if (std::fabs(dx[0]) + R * (std::fabs(dx[1]) + std::fabs(dx[2])) < 1e-15 * (1.0 + v1x)) break;
  }
  const Vec4 f = residual(x);
  if (!std::isfinite(size(f))) return std::nullopt;
  return BothNeeds{cueFrom(v1x, cue_spin_after.x, x), size(f)};
}

}  // namespace ghostball::agent::inverse
