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
// measured like the 8-ball ones (the objective weighs the straight-in shot left on the lowest
// ball as much as the break, break_search.cpp). FastFiz's default break keeps the turn on 19.1%
// of the same samples at full noise.
StoredBreak nineFound(double a, double b, double theta, double phi, double v, double x, double y,
                      double noise_scale, int successes, int samples, double low, double high,
                      double default_success, double pocketed, const char* provenance) {
  StoredBreak s = found(a, b, theta, phi, v, x, y, noise_scale, successes, samples, low, high,
                        default_success, provenance);
  s.pocketed = pocketed;
  return s;
}
StoredBreak nineSearchedAtFullNoise() {
  // Searched with the balls' openness in the objective (--open-weight 1): the best break without
  // it (93.5% keep the turn, seed 1) leaves the rack's back rows frozen, and jpool ran out after
  // it 90 times in 200 (eval offbreak --game nine --noise 1); after this one, 83.1% keep the turn
  // and 93.5% of the balls left are out of any cluster. Of seeds 1-5 the best on the validation
  // set's objective.
  return nineFound(-0.8427016095771058, 1.1401866386523078, 5.631671311743153, 283.5580185099225,
                   8.575280179881544, 0.29732510051673083, 1.701499848746437, 1.0, 1662, 2000,
                   0.813945017419542, 0.8467858972802685, 0.1795, 0.9625,
                   "ghostball break-search --noise 1 --seed 5 --particles 60 --iterations 80 "
                   "--samples 160 --validation 2000 --game nine --open-weight 1");
}
StoredBreak nineSearchedAtHalfNoise() {
  // As at x1, with the openness in the objective (seed 3, the best of seeds 1-3 on the validation
  // objective): the best break without it (97.0% keep the turn, 25.7% of the balls left open)
  // gave jpool 118 off-break wins of 200 at x0.5, seed 1 of this search (87.5%, 94.4% open) 155.
  return nineFound(3.422153598051452, 8.87369851216833, 23.285432237718187, 282.58364922901865,
                   9.014476051590114, 0.26402485860146524, 1.950517284951245, 0.5, 1832, 2000,
                   0.9030311781255178, 0.9273738385364797, 0.225, 0.973,
                   "ghostball break-search --noise 0.5 --seed 3 --particles 60 --iterations 80 "
                   "--samples 160 --validation 2000 --game nine --open-weight 1");
}
StoredBreak nineSearchedWithoutNoise() {
  return nineFound(-3.329053434606778, -5.763320074207185, 11.97044996900383, 314.86510075877766,
                   9.123924521880824, 0.50101186790872, 1.9312949616071224, 0.0, 1988, 2000,
                   0.9895415516630583, 0.9965644056230637, 0.0715, 0.994,
                   "ghostball break-search --noise 0 --seed 1 --particles 60 --iterations 80 "
                   "--samples 160 --validation 2000 --game nine");
}

// `break-search --keep-turn` at x1: kept 96.8 % [95.9, 97.5] of 2000 fresh racks x noise draws
// (thesis 4.1 (a): 99.7 %), an object ball down on 79.6 % (53.8 %), 72.6 % of the balls left out
// of any cluster (56.9 %). Off the break, `eval offbreak --player jpool --noise 1`, 1000 games
// on seeds 1919, 2929 and 3939: 883 won against 845 with the sampled choice of the other breaks;
// at x2, 400 games on seeds 1919 and 2020: 202 against 168.
StoredBreak runoutAtFullNoise() {
  StoredBreak s =
      found(0.9318651808163253, 1.6076579108279485, 14.313327028646238, 308.70029558226815,
            5.878752371698414, 0.7595502293505902, 1.7469938613261544, 1.0, 1534, 2000,
            0.7479716846539881, 0.7850046120978229, 0.874,
            "ghostball break-search --noise 1 --seed 1 --particles 40 --iterations 60 "
            "--samples 200 --validation 2000 --open-weight 0.2 --keep-turn "
            "--pocket-weight 0.2");
  s.pocketed = 0.796;
  s.kept = 0.968;
  return s;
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

const StoredBreak* runoutBreak(double noise_scale) {
  static const StoredBreak full = runoutAtFullNoise();
  // Measured better off the break at x1 and x2 (and x4); equal at x0.5, where the soft breaks
  // keep the turn on nearly every rack and the run-out after them rarely fails.
  if (noise_scale >= 0.75) return &full;
  return nullptr;
}

const StoredBreak& storedBreak(rules::GameType type) {
  return storedBreak(type, 1.0);
}

}  // namespace ghostball::agent
