// Roots of the ball–ball contact quartic, chosen as FastFiz chooses them (spec §6.4).
#pragma once

namespace ghostball::physics {

// Coefficients constant term first: c[0] + c[1] t + c[2] t² + c[3] t³ + c[4] t⁴.
// Finds the smallest real root greater than `min_root` (roots with |Im| < 1e-11 count as
// real), as FastFiz does with gsl_poly_complex_solve. Returns false for no such root, and,
// like GSL, when c[4] == 0 or the solver fails.
bool earliestRootGsl(const double c[5], double min_root, double& root);

// A kSimpleRoot is trusted to be within this of GSL's value of the same root.
inline constexpr double kMaxRootError = 1e-9;  // s

// What a scan of the contact quartic on [t0, t1] proved (t0 >= 0).
enum class RootScan {
  kNoRoot,      // f > 0 on the whole interval, by a margin no GSL rounding can cross
  kSimpleRoot,  // the first root in the interval is simple, isolated and well conditioned:
                // `root` is within kMaxRootError of GSL's value
  kUndecided,   // f starts near zero, or a graze / near-double root: only GSL can decide
};

// Bernstein-basis subdivision scan for the first root of the quartic in [t0, t1]. Cheap
// (no allocation, tens of flops per piece) and conservative: whenever it cannot prove the
// answer it says kUndecided.
RootScan scanForFirstRoot(const double c[5], double t0, double t1, double& root);

// True if the scan proves there is no root in [t0, t1].
bool quarticClearlyPositive(const double c[5], double t0, double t1);

}  // namespace ghostball::physics
