// Measures how far FastFiz's noise (thesis eq. 4.1) moves the cue ball's halting point sideways
// off its noiseless path, against the distance along that path from the first contact: the
// evidence for CrossingOptions' rhombus width (min_half_width + s·tan(spread_deg)). For seeded
// random positions it plays the easiest candidate's naive shot (eq. 3.61) at `speed`, then
// `samples` noisy copies, and prints per distance band the median and 90th percentile of the
// sideways offset and the angles atan(offset / s) they span. (Robust statistics: a noisy shot
// that misses a kiss or takes another rail ends far off the path and would swamp an RMS.)
//
// Usage: crossing_calibration [positions] [samples] [speed_m_per_s] [seed]
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "agent/position/cue_path.h"
#include "agent/shots/step_tree.h"
#include "physics/constants.h"
#include "physics/noise.h"
#include "physics/simulator.h"

namespace {

using ghostball::physics::Vec2;

// The nearest point of the polyline to `p`: its arc length (m) and distance (m).
void nearest(const std::vector<Vec2>& path, Vec2 p, double& s_out, double& d_out) {
  double s = 0.0;
  d_out = 1e300;
  s_out = 0.0;
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    const Vec2 ab = path[k + 1] - path[k];
    const double len = norm(ab);
    const double t = len > 0.0 ? std::clamp(dot(p - path[k], ab) / (len * len), 0.0, 1.0) : 0.0;
    const double d = norm(p - (path[k] + ab * t));
    if (d < d_out) {
      d_out = d;
      s_out = s + t * len;
    }
    s += len;
  }
}

}  // namespace

int main(int argc, char** argv) {
  using namespace ghostball;
  const int positions = argc > 1 ? std::max(1, std::atoi(argv[1])) : 200;
  const int samples = argc > 2 ? std::max(1, std::atoi(argv[2])) : 30;
  const double speed = argc > 3 ? std::atof(argv[3]) : 2.5;
  const auto seed = static_cast<std::uint64_t>(argc > 4 ? std::atoll(argv[4]) : 1);
  agent::shots::ShotGenerator gen;
  agent::shots::ShotOptions so;
  so.pocketable = so.first_hit = 0xFEu;
  physics::Simulator sim;
  physics::Rng rng(seed);
  const physics::Noise noise = physics::Noise::fastfiz();
  physics::EventLog log;
  agent::position::CuePath path;
  constexpr std::array<double, 7> kBands = {0.0, 0.1, 0.25, 0.5, 1.0, 2.0, 1e9};
  std::array<std::vector<double>, 6> offsets;  // m
  std::array<double, 6> sum_s{};
  for (int i = 0; i < positions; ++i) {
    const auto table = agent::shots::randomTable(static_cast<std::uint64_t>(7000 + i), 15);
    const auto& shots = gen.generate(table, so);
    if (shots.empty()) continue;
    const physics::ShotParams naive{0.0, 0.0, 25.0, shots[0].phi_deg, speed};
    physics::TableState post = table;
    log.clear();
    if (!sim.simulate(post, naive, &log).ok()) continue;
    agent::position::cuePathFromLog(log, path);
    if (path.pocketed || path.first_contact < 0) continue;
    const std::vector<Vec2> tail = agent::position::afterFirstContact(path);
    for (int k = 0; k < samples; ++k) {
      physics::TableState noisy = table;
      if (!sim.simulate(noisy, noise.applied(naive, rng)).ok()) continue;
      const physics::Ball* cue = noisy.find(physics::kCueBall);
      if (cue == nullptr || !physics::isInPlay(cue->state)) continue;
      double s = 0.0, d = 0.0;
      nearest(tail, cue->pos, s, d);
      for (std::size_t b = 0; b + 1 < kBands.size(); ++b) {
        if (s < kBands[b] || s >= kBands[b + 1]) continue;
        offsets[b].push_back(d);
        sum_s[b] += s;
      }
    }
  }
  std::printf("naive shots at %.2f m/s, %d noisy samples each, FastFiz noise\n", speed, samples);
  std::printf(
      "s along path (m)   stops  mean s (m)  median off (m)  p90 off (m)  atan(median/s)  "
      "atan(p90/s) (deg)\n");
  for (std::size_t b = 0; b < offsets.size(); ++b) {
    auto& v = offsets[b];
    if (v.empty()) continue;
    std::sort(v.begin(), v.end());
    const double med = v[v.size() / 2];
    const double p90 = v[v.size() * 9 / 10];
    const double s = sum_s[b] / static_cast<double>(v.size());
    const auto deg = [s](double off) {
      return s > 0.0 ? physics::radiansToDegrees(std::atan(off / s)) : 0.0;
    };
    std::printf("[%4.2f, %5.2f)  %9zu  %10.3f  %14.4f  %11.4f  %14.2f  %17.2f\n", kBands[b],
                std::min(kBands[b + 1], 99.0), v.size(), s, med, p90, deg(med), deg(p90));
  }
  return 0;
}
