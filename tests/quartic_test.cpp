// The fast contact-quartic scan against GSL's companion-matrix solver (the one FastFiz uses):
// whatever the scan claims must be what GSL reports, on random pairs, grazes and near-double
// roots. The simulator's exactness rests on these claims.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "physics/constants.h"
#include "physics/quartic.h"
#include "physics/vec.h"

namespace {

using namespace ghostball::physics;

constexpr double R = kBallRadius;

// Contact quartic of spec §6.4 for relative position C, velocity B, acceleration A.
void contactQuartic(Vec2 c, Vec2 b, Vec2 a, double out[5]) {
  out[0] = normSquared(c) - 4.0 * R * R;
  out[1] = 2.0 * dot(b, c);
  out[2] = normSquared(b) + 2.0 * dot(a, c);
  out[3] = 2.0 * dot(a, b);
  out[4] = normSquared(a);
}

struct Tally {
  int no_root = 0, simple = 0, undecided = 0;
};

// Checks one scan claim against GSL and counts the verdicts.
void checkAgainstGsl(const double c[5], double t0, double t1, Tally& tally) {
  double scan_root = 0.0;
  const RootScan verdict = scanForFirstRoot(c, t0, t1, scan_root);
  double gsl_root = 0.0;
  const bool gsl_found = earliestRootGsl(c, t0, gsl_root);
  switch (verdict) {
    case RootScan::kNoRoot:
      ++tally.no_root;
      // GSL may report a root outside [t0, t1], never inside.
      if (gsl_found) REQUIRE(gsl_root > t1);
      break;
    case RootScan::kSimpleRoot:
      ++tally.simple;
      REQUIRE(gsl_found);
      REQUIRE(std::fabs(gsl_root - scan_root) <= kMaxRootError);
      REQUIRE(scan_root >= t0);
      REQUIRE(scan_root <= t1);
      break;
    case RootScan::kUndecided:
      ++tally.undecided;
      break;
  }
}

Vec2 randomVec(std::mt19937_64& gen, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  return {u(gen), u(gen)};
}

}  // namespace

TEST_CASE("quartic scan agrees with GSL on random ball pairs", "[quartic]") {
  std::mt19937_64 gen(20261214);
  std::uniform_real_distribution<double> horizon(0.01, 12.0);
  Tally tally;
  for (int n = 0; n < 20000; ++n) {
    // Positions within a table, speeds up to 10 m/s, decelerations of sliding/rolling balls.
    const Vec2 c = randomVec(gen, 1.2);
    if (norm(c) < 2.0 * R) continue;
    // Half the pairs are aimed at each other (ball 2 approaching), half move at random.
    const double speed = n % 4 < 2 ? 10.0 : 1.0;
    const Vec2 b =
        n % 2 ? randomVec(gen, speed) : c * (-speed / norm(c)) + randomVec(gen, 0.05 * speed);
    const Vec2 a = randomVec(gen, 0.5 * kMuSliding * kGravity);
    double q[5];
    contactQuartic(c, b, a, q);
    checkAgainstGsl(q, 0.0, horizon(gen), tally);
  }
  // The scan must actually decide most cases, or the simulator gains nothing from it.
  INFO("no root " << tally.no_root << ", simple " << tally.simple << ", undecided "
                  << tally.undecided);
  CHECK(tally.no_root > 5000);
  CHECK(tally.simple > 1000);
  CHECK(tally.undecided < 200);
}

TEST_CASE("quartic scan defers grazing contacts to GSL", "[quartic]") {
  // Ball 2 at rest, ball 1 passes it on a straight decelerating line whose closest approach
  // is 2R + gap: from clear misses through exact tangency to shallow hits.
  Tally tally;
  for (double gap : {1e-3, 1e-6, 1e-8, 1e-10, 1e-12, 0.0, -1e-12, -1e-10, -1e-8, -1e-6}) {
    for (double speed : {0.05, 0.5, 2.0, 7.0}) {
      const double decel = 0.5 * kMuRolling * kGravity;
      const Vec2 c{0.4, 2.0 * R + gap};  // ball 2 relative to ball 1, ball 1 moving along +x
      const Vec2 b{-speed, 0.0};         // so ball 2 approaches along -x
      const Vec2 a{decel, 0.0};          // and the relative motion decelerates
      double q[5];
      contactQuartic(c, b, a, q);
      const double stop = speed / (2.0 * decel);
      checkAgainstGsl(q, 0.0, stop, tally);
      double gsl_root = 0.0;
      if (gap > 1e-9 && earliestRootGsl(q, 0.0, gsl_root)) {
        // A clear miss has no real root before the balls stop.
        CHECK(gsl_root > stop);
      }
    }
  }
  CHECK(tally.undecided > 0);  // the tangential cases do reach GSL
}

TEST_CASE("quartic scan agrees with GSL on random near-grazing pairs", "[quartic]") {
  // Ball 1 decelerating along a random direction past a resting ball 2 whose closest
  // approach to the straight path is 2R + gap, gap spread over many decades around zero.
  std::mt19937_64 gen(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Tally tally;
  for (int n = 0; n < 20000; ++n) {
    const double angle = 2.0 * M_PI * u(gen);
    const Vec2 dir{std::cos(angle), std::sin(angle)};
    const Vec2 side{-dir.y, dir.x};
    const double gap = (u(gen) < 0.5 ? -1.0 : 1.0) * std::pow(10.0, -4.0 - 10.0 * u(gen));
    const double along = 0.1 + u(gen);
    const Vec2 c = dir * along + side * (2.0 * R + gap);  // ball 2 relative to ball 1
    const double speed = 0.2 + 8.0 * u(gen);
    const double decel = 0.5 * (u(gen) < 0.5 ? kMuRolling : kMuSliding) * kGravity;
    double q[5];
    contactQuartic(c, dir * -speed, dir * decel, q);
    checkAgainstGsl(q, 0.0, speed / (2.0 * decel), tally);
  }
  INFO("no root " << tally.no_root << ", simple " << tally.simple << ", undecided "
                  << tally.undecided);
  // All three verdicts occur, so each claim above was checked against GSL many times.
  CHECK(tally.undecided > 1000);
  CHECK(tally.simple > 500);
  CHECK(tally.no_root > 500);
}

TEST_CASE("quartic scan defers near-double roots and touching starts to GSL", "[quartic]") {
  Tally tally;
  // (t - 1)² ((t - 3)² + eps): a double root at 1 and a far pair; and its perturbations.
  for (double eps : {1e-4, 1e-9, 1e-14, 0.0}) {
    for (double shift : {1e-3, 1e-7, 1e-11, 0.0, -1e-11, -1e-7}) {
      // Expand (t² - 2t + 1 + shift)(t² - 6t + 9 + eps).
      const double p0 = 1.0 + shift, p1 = -2.0, p2 = 1.0;
      const double q0 = 9.0 + eps, q1 = -6.0, q2 = 1.0;
      const double c[5] = {p0 * q0, p0 * q1 + p1 * q0, p0 * q2 + p1 * q1 + p2 * q0,
                           p1 * q2 + p2 * q1, p2 * q2};
      checkAgainstGsl(c, 0.0, 5.0, tally);
    }
  }
  // Two balls touching now (f(0) = 0) and separating: the scan must not decide alone.
  double c[5];
  contactQuartic({2.0 * R, 0.0}, {0.3, 0.0}, {-0.05, 0.02}, c);
  double root = 0.0;
  CHECK(scanForFirstRoot(c, 0.0, 2.0, root) == RootScan::kUndecided);
  checkAgainstGsl(c, kNearFutureEpsilon, 2.0, tally);
  CHECK(tally.undecided > 0);
}
