// Calibrates the shape zones' [0, 1] rating (ShapeZoneOptions::aim_sigma_deg): plays the direct
// candidates of seeded random positions with the naive shot of thesis eq. 3.61 (a = b = 0,
// θ = 25°) under FastFiz's noise (eq. 4.1), then fits the σ for which erf((margin/2)/(σ·√2))
// best predicts their pocketing by maximum likelihood, and prints the success rate per margin
// band beside the fitted model. The aim error it measures is the geometric model's (throw,
// swerve, no speed model) plus the noise.
//
// Usage: rating_calibration [positions] [speed_m_per_s] [seed]
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "agent/position/shape_zones.h"
#include "agent/shots/step_tree.h"
#include "physics/noise.h"
#include "physics/simulator.h"

namespace {

struct Trial {
  double margin_deg;
  bool made;
};

double logLikelihood(const std::vector<Trial>& trials, double sigma) {
  double ll = 0.0;
  for (const Trial& t : trials) {
    const double p =
        std::clamp(ghostball::agent::position::marginRating(t.margin_deg, sigma), 1e-4, 1.0 - 1e-4);
    ll += t.made ? std::log(p) : std::log(1.0 - p);
  }
  return ll;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace ghostball;
  const int positions = argc > 1 ? std::max(1, std::atoi(argv[1])) : 300;
  const double speed = argc > 2 ? std::atof(argv[2]) : 2.5;
  const auto seed = static_cast<std::uint64_t>(argc > 3 ? std::atoll(argv[3]) : 1);
  agent::shots::ShotGenerator gen;
  agent::shots::ShotOptions so;
  so.direct = true;
  so.depth = 1;
  so.pocketable = so.first_hit = 0xFEu;
  physics::Simulator sim;
  physics::Rng rng(seed);
  const physics::Noise noise = physics::Noise::fastfiz();
  std::vector<Trial> trials;
  for (int i = 0; i < positions; ++i) {
    const auto table = agent::shots::randomTable(static_cast<std::uint64_t>(5000 + i), 15);
    for (const agent::shots::Shot& s : gen.generate(table, so)) {
      physics::TableState post = table;
      const physics::ShotParams params = noise.applied({0.0, 0.0, 25.0, s.phi_deg, speed}, rng);
      const auto out = sim.simulate(post, params);
      bool made = false;
      for (int p = 0; out.ok() && p < out.summary.num_pocketed; ++p) {
        const auto& pb = out.summary.pocketed[static_cast<std::size_t>(p)];
        made = made || (pb.ball == s.ball && pb.pocket == s.pocket);
      }
      trials.push_back({s.margin_deg, made});
    }
  }
  double best_sigma = 0.01;
  double best_ll = -1e300;
  for (double sigma = 0.01; sigma <= 3.0; sigma += 0.01) {
    const double ll = logLikelihood(trials, sigma);
    if (ll > best_ll) {
      best_ll = ll;
      best_sigma = sigma;
    }
  }
  std::printf(
      "%zu direct shots on %d positions at %.2f m/s, FastFiz noise: fitted sigma %.2f deg\n",
      trials.size(), positions, speed, best_sigma);
  constexpr std::array<double, 9> kBands = {0.0, 0.1, 0.2, 0.4, 0.7, 1.0, 1.5, 2.5, 1e9};
  std::printf("margin (deg)      shots  made   model\n");
  for (std::size_t b = 0; b + 1 < kBands.size(); ++b) {
    int n = 0, made = 0;
    double model = 0.0;
    for (const Trial& t : trials) {
      if (t.margin_deg < kBands[b] || t.margin_deg >= kBands[b + 1]) continue;
      ++n;
      made += t.made ? 1 : 0;
      model += agent::position::marginRating(t.margin_deg, best_sigma);
    }
    if (n == 0) continue;
    std::printf("[%4.1f, %5.1f)  %8d  %.3f  %.3f\n", kBands[b], std::min(kBands[b + 1], 99.0), n,
                static_cast<double>(made) / n, model / n);
  }
  return 0;
}
