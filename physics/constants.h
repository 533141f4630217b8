// FastFiz 0.2 physical constants and tolerances, all in one place.
// Source: shared/spec/fastfiz-reference.md §2 (values as the original code uses them,
// not as its comments claim). Units are SI unless the name says otherwise.
#pragma once

namespace ghostball::physics {

inline constexpr double kPi = 3.14159265358979323846;

// --- Balls (§2) ---
inline constexpr double kBallRadius = 0.028575;  // m
inline constexpr double kBallMass = 163.01;      // g; only the ratio to the cue mass is used
inline constexpr double kCueMass = 160.0 / 0.302631579;  // g, "derived from PoolFiz"
// Moment of inertia uses 160 g, not the ball mass, times a fudge factor (§2).
inline constexpr double kBallInertia = 0.4 * 160.0 * kBallRadius * kBallRadius * 0.995473;  // g·m²
inline constexpr double kCueStrikeFudge = 0.999425;  // c1 in §5

// --- Friction (§2) ---
inline constexpr double kGravity = 9.81;  // m/s²
inline constexpr double kMuSliding = 0.2;
inline constexpr double kMuRolling = 0.015;
inline constexpr double kMuSpinning = 0.044;
inline constexpr double kMuBallBall = 0.01;               // hard-coded in the collision code
inline constexpr double kBallBallSpinDivisor = 1.000575;  // fudge, §7.1
// Spin decay about z while sliding is 4× slower, "to match PoolFiz" (§4).
inline constexpr double kSlidingSpinDecayFactor = 0.25;

// --- Cushions (§7.2) ---
inline constexpr double kRailPerpendicularFactor = -0.6;
inline constexpr double kRailParallelFactor = 0.9;
inline constexpr double kRailSpinFactor = 0.1;

// --- Table (§1) ---
inline constexpr double kTableLength = 2.236;       // m, along y
inline constexpr double kTableWidth = 1.116;        // m, along x
inline constexpr double kCornerPocketWidth = 0.11;  // m
inline constexpr double kSidePocketWidth = 0.12;    // m
inline constexpr double kSqrt2 = 1.41421356237309504880;
inline constexpr double kCornerPocketInset = kCornerPocketWidth / kSqrt2;  // d = 0.0777817 m
inline constexpr double kSidePocketHalfWidth = kSidePocketWidth / 2.0;     // s = 0.06 m
inline constexpr double kHeadStringY = 0.75 * kTableLength;                // 1.677 m
inline constexpr double kFootSpotX = 0.5 * kTableWidth;                    // 0.558 m
inline constexpr double kFootSpotY = 0.25 * kTableLength;                  // 0.559 m
inline constexpr double kRailHeight = 0.040005;  // m, cue-clearance test only (§8)
inline constexpr double kCueLength = 1.45;       // m, cue-clearance test only (§8)

// --- Shot limits (§2, §8) ---
inline constexpr double kMaxCueSpeed = 10.0;  // m/s (the header's 4.5 is not enforced)
inline constexpr double kMaxThetaDegrees = 70.0;
inline constexpr double kEpsilonBMillimetres = 0.001;  // added to b before the checks
inline constexpr double kEpsilonThetaDegrees = 0.001;  // added to theta before the checks

// --- Numerical tolerances that decide discrete branches (§2) ---
inline constexpr double kEpsilon = 1e-11;              // "fequal"
inline constexpr double kVelocityEpsilon = 1e-10;      // m/s and rad/s, state classification
inline constexpr double kNearFutureEpsilon = 1e-8;     // s, ball–ball root filtering
inline constexpr double kRootImaginaryCutoff = 1e-11;  // |Im| below this counts as real (§6.4)
inline constexpr double kOverlapNudge = 1e-11;         // m per fixOverlap move (§6.2)
inline constexpr int kMaxOverlapPasses = 100;          // §6.2
inline constexpr int kMaxLoopIterations = 5000;        // at most 4999 events (§6.2)

// --- Rack (§9) ---
inline constexpr double kRackSpacingFactor = 1.0 + 5e-5;
inline constexpr double kRackDitherSigma = kBallRadius * 5e-5 / 3.0;  // m, 4.7625e-7
inline constexpr int kMaxRackAttempts = 10000;

// FastFiz's comparisons (§2): strict, with an equality band of kEpsilon.
inline constexpr bool fequal(double a, double b) {
  return (a > b ? a - b : b - a) < kEpsilon;
}
inline constexpr bool fless(double a, double b) {
  return a < b && !fequal(a, b);
}
inline constexpr bool fgreater(double a, double b) {
  return a > b && !fequal(a, b);
}
inline constexpr bool flessequal(double a, double b) {
  return a < b || fequal(a, b);
}

inline constexpr double degreesToRadians(double deg) {
  return deg * kPi / 180.0;
}
inline constexpr double radiansToDegrees(double rad) {
  return rad * 180.0 / kPi;
}

}  // namespace ghostball::physics
