#include "physics/cue_strike.h"

#include <cmath>

#include "physics/constants.h"
#include "physics/motion.h"

namespace ghostball::physics {

void applyCueStrike(Ball& cue, const ShotParams& shot) {
  constexpr double R = kBallRadius;
  const double a = -shot.a / 1000.0;  // m; FastFiz flips the sign of a for the physics (§5)
  const double b = shot.b / 1000.0;   // m
  const double c = std::sqrt(R * R - a * a - b * b);
  const double theta = degreesToRadians(shot.theta);
  const double phi = degreesToRadians(shot.phi);
  const double cos_t = std::cos(theta);
  const double sin_t = std::sin(theta);
  const double cos_p = std::cos(phi);
  const double sin_p = std::sin(phi);

  const double offset_term = a * a + b * b * cos_t * cos_t + c * c * sin_t * sin_t -
                             2.0 * b * c * cos_t * sin_t;
  const double force =
      2.0 * kBallMass * shot.v /
      (1.0 + kBallMass / kCueMass + kCueStrikeFudge * (5.0 / (2.0 * R * R)) * offset_term);

  const double speed = force * cos_t / kBallMass;  // m/s
  cue.vel = {speed * cos_p, speed * sin_p};

  // Spin in the cue's frame, then rotated by phi + 90° about z.
  const double wbx = (-c * force * sin_t + b * force * cos_t) / kBallInertia;
  const double wby = (a * force * sin_t) / kBallInertia;
  const double wbz = (-a * force * cos_t) / kBallInertia;
  cue.spin = {-wbx * sin_p - wby * cos_p, wbx * cos_p - wby * sin_p, wbz};
  classify(cue);
}

}  // namespace ghostball::physics
