// Roots of the ball–ball contact quartic, chosen as FastFiz chooses them (spec §6.4).
#pragma once

namespace ghostball::physics {

// Coefficients constant term first: c[0] + c[1] t + c[2] t² + c[3] t³ + c[4] t⁴.
// Finds the smallest real root greater than `min_root` (roots with |Im| < 1e-11 count as
// real), as FastFiz does with gsl_poly_complex_solve. Returns false for no such root, and,
// like GSL, when c[4] == 0 or the solver fails.
bool earliestRootGsl(const double c[5], double min_root, double& root);

// The same choice, computed by a specialised solver that looks for the first sign change of
// the quartic on [min_root, horizon] and only defers to GSL where GSL's rounding decides the
// answer (grazing contacts, near-double roots). Roots beyond `horizon` are reported as absent.
bool earliestRoot(const double c[5], double min_root, double horizon, double& root);

}  // namespace ghostball::physics
