#include "agent/break/stored_break.h"

#include "physics/constants.h"

namespace ghostball::agent {

namespace {

// FastFiz's default break (spec, AIBase): the 9-ball break, which the search has not covered.
StoredBreak defaultBreak() {
  StoredBreak b;
  b.shot.params = physics::ShotParams{0.0, 0.0, 5.0, 270.0, 6.0};
  b.shot.cue_x = 0.5 * physics::kTableWidth;
  b.shot.cue_y = physics::kHeadStringY;
  b.noise_scale = 1.0;
  b.provenance = "FastFiz default break, not measured (9-ball)";
  return b;
}

StoredBreak found(double a, double b, double theta, double phi, double v, double x, double y,
                  double noise_scale, int successes, int samples, double low, double high,
                  double default_success, const char* provenance) {
  StoredBreak s;
  s.shot.params = physics::ShotParams{a, b, theta, phi, v};
  s.shot.cue_x = x;
  s.shot.cue_y = y;
  s.success = static_cast<double>(successes) / samples;
  s.noise_scale = noise_scale;
  s.samples = samples;
  s.ci_low = low;
  s.ci_high = high;
  s.fastfiz_default_success = default_success;
  s.provenance = provenance;
  return s;
}

// The break search's results (agent/break/break_search.h; success: an object ball down, no foul,
// the 8 on the table, the breaker to shoot again), measured on 2000 fresh racks x noise draws,
// Wilson 95% CI; FastFiz's default break measured on the same racks and draws. Found and
// measured by the command in each provenance (about a minute each on one core).
StoredBreak searchedAtFullNoise() {
  return found(-5.4408103820686, -7.856414241853705, 11.368049684868529, 271.4389353680672,
               5.977793153838115, 0.512046177120478, 1.789482663597127, 1.0, 1926, 2000,
               0.9538001190471889, 0.9704246951703708, 0.8735,
               "ghostball break-search --noise 1 --seed 1 --particles 40 --iterations 40 --samples "
               "80 --validation 2000");
}
StoredBreak searchedAtHalfNoise() {
  return found(-0.5866403998719625, -12.581851972558347, 7.726641357320602, 269.09543120893863,
               5.79168845380485, 0.5644145545494955, 1.7286915900892605, 0.5, 1981, 2000,
               0.9852096168457007, 0.9939097597713902, 0.932,
               "ghostball break-search --noise 0.5 --seed 1 --particles 40 --iterations 40 "
               "--samples 80 --validation 2000");
}
StoredBreak searchedWithoutNoise() {
  return found(2.017897482269691, -2.1386196115638256, 11.178193014320598, 267.90132148390524,
               5.9807747024417015, 0.5948118609663423, 1.678, 0.0, 1993, 2000, 0.9927928037467583,
               0.9983035683029576, 0.982,
               "ghostball break-search --noise 0 --seed 1 --particles 40 --iterations 40 --samples "
               "80 --validation 2000");
}

}  // namespace

const StoredBreak& storedBreak(rules::GameType type, double noise_scale) {
  static const StoredBreak full = searchedAtFullNoise();
  static const StoredBreak half = searchedAtHalfNoise();
  static const StoredBreak none = searchedWithoutNoise();
  static const StoredBreak nine = defaultBreak();
  if (type == rules::GameType::kNineBall) return nine;
  // The nearest of the measured noise levels.
  if (noise_scale < 0.25) return none;
  if (noise_scale < 0.75) return half;
  return full;
}

const StoredBreak& storedBreak(rules::GameType type) {
  return storedBreak(type, 1.0);
}

}  // namespace ghostball::agent
