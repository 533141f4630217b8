#include "agent/break/stored_break.h"

#include "physics/constants.h"

namespace ghostball::agent {

namespace {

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

// The 9-ball searches (the 9-ball diamond of spec §9; success: an object ball down without a
// foul, the breaker to play TT_NINEBALL_FIRST_SHOT, or the 9 down, which wins; spec §10.5),
// measured like the 8-ball ones. FastFiz's default break keeps the turn on 19.1% of the same
// samples at full noise: the 9-ball diamond rarely opens to a full hit on the 1.
StoredBreak nineFound(double a, double b, double theta, double phi, double v, double x, double y,
                      double noise_scale, int successes, int samples, double low, double high,
                      double default_success, double pocketed, const char* provenance) {
  StoredBreak s = found(a, b, theta, phi, v, x, y, noise_scale, successes, samples, low, high,
                        default_success, provenance);
  s.pocketed = pocketed;
  return s;
}
StoredBreak nineSearchedAtFullNoise() {
  return nineFound(-4.472353692547951, 3.9317749425239454, 7.035231836053661, 258.5741094578408,
                   9.249200075086884, 0.8121485152315335, 1.7071611279216619, 1.0, 1837, 2000,
                   0.9056914879040412, 0.92970394352155, 0.1915, 0.9605,
                   "ghostball break-search --noise 1 --seed 1 --particles 60 --iterations 80 "
                   "--samples 160 --validation 2000 --game nine");
}

StoredBreak nineSearchedAtHalfNoise() {
  return nineFound(-2.7394883360237343, 4.075685876281707, 10.65121464602331, 270.6377830830936,
                   9.338438229402097, 0.5764597548848364, 1.809068456865442, 0.5, 1710, 2000,
                   0.8388880164142759, 0.8697508800160344, 0.2295, 0.906,
                   "ghostball break-search --noise 0.5 --seed 1 --particles 60 --iterations 80 "
                   "--samples 160 --validation 2000 --game nine");
}
StoredBreak nineSearchedWithoutNoise() {
  return nineFound(-1.7868205413397964, 6.114637493028633, 16.75208343552386, 306.3744012056063,
                   4.689767482451003, 0.7306639264467915, 2.0076289132252825, 0.0, 1998, 2000,
                   0.9963610657309616, 0.999725721082348, 0.0715, 0.999,
                   "ghostball break-search --noise 0 --seed 1 --particles 60 --iterations 80 "
                   "--samples 160 --validation 2000 --game nine");
}

}  // namespace

const StoredBreak& storedBreak(rules::GameType type, double noise_scale) {
  static const StoredBreak full = searchedAtFullNoise();
  static const StoredBreak half = searchedAtHalfNoise();
  static const StoredBreak none = searchedWithoutNoise();
  if (type == rules::GameType::kNineBall) {
    static const StoredBreak nine_full = nineSearchedAtFullNoise();
    static const StoredBreak nine_half = nineSearchedAtHalfNoise();
    static const StoredBreak nine_none = nineSearchedWithoutNoise();
    if (noise_scale < 0.25) return nine_none;
    if (noise_scale < 0.75) return nine_half;
    return nine_full;
  }
  // The nearest of the measured noise levels.
  if (noise_scale < 0.25) return none;
  if (noise_scale < 0.75) return half;
  return full;
}

const StoredBreak& storedBreak(rules::GameType type) {
  return storedBreak(type, 1.0);
}

}  // namespace ghostball::agent
