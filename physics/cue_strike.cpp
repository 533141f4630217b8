#include "physics/cue_strike.h"

#include <gsl/gsl_sf_trig.h>

#include <cmath>

#include "physics/constants.h"
#include "physics/motion.h"

namespace ghostball::physics {

void applyCueStrike(Ball& cue, const ShotParams& shot) {
  constexpr double R = kBallRadius;
  const double a = -shot.a / 1000.0;  // m; FastFiz flips the sign of a for the physics (§5)
  const double b = shot.b / 1000.0;   // m
  const double c = std::sqrt(R * R - a * a - b * b);
  // §5: GSL's sine and cosine, not the C library's; they differ in the last bits, and the
  // event times downstream are compared at full precision.
  const double theta = degreesToRadians(shot.theta);
  const double cos_t = gsl_sf_cos(theta);
  const double sin_t = gsl_sf_sin(theta);

  const double offset_term =
      a * a + b * b * cos_t * cos_t + c * c * sin_t * sin_t - 2.0 * b * c * cos_t * sin_t;
  const double force =
      2.0 * kBallMass * shot.v /
      (1.0 + kBallMass / kCueMass + kCueStrikeFudge * (5.0 / (2.0 * R * R)) * offset_term);

  // In the cue's frame the ball travels along −y; velocity and spin are then rotated together
  // by phi + 90° about z (§5). Rotating (0, −s) gives s·(sin ψ, −cos ψ) with ψ = phi + 90°,
  // which is not bit-identical to s·(cos phi, sin phi) (e.g. the 1e-16 residues at phi = 90).
  const double speed = force * cos_t / kBallMass;  // m/s
  constexpr double kInverseInertia = 1.0 / kBallInertia;
  const double wbx = (-c * force * sin_t + b * force * cos_t) * kInverseInertia;
  const double wby = (a * force * sin_t) * kInverseInertia;
  const double wbz = (-a * force * cos_t) * kInverseInertia;

  const double psi = degreesToRadians(shot.phi + 90.0);
  const double cos_psi = gsl_sf_cos(psi);
  const double sin_psi = gsl_sf_sin(psi);
  const double vbx = 0.0;
  const double vby = -speed;
  cue.vel = {vbx * cos_psi - vby * sin_psi, vbx * sin_psi + vby * cos_psi};
  cue.spin = {wbx * cos_psi - wby * sin_psi, wbx * sin_psi + wby * cos_psi, wbz};
  classify(cue);
}

}  // namespace ghostball::physics
