#include "agent/planner/selection.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace ghostball::agent::planner {
namespace {

struct Sample {
  float value = 0.0f;
  bool done = false;
  bool kept = false;
  bool foul = false;
  bool lost = false;
};

}  // namespace

std::uint64_t sampleSeed(const PlannerParams& params, std::uint64_t seed, int variant, int k) {
  const auto stream = params.common_noise ? 0u : static_cast<std::uint64_t>(variant);
  return taskSeed(seed, stream, static_cast<std::uint64_t>(k));
}

Selection selectBySuccessiveHalving(const std::vector<Variant>& variants,
                                    const std::vector<rules::GameState>& placed,
                                    const Evaluator& evaluator, const physics::Noise& noise,
                                    WorkerPool& pool, std::vector<Scratch>& scratch,
                                    std::uint64_t seed,
                                    std::chrono::steady_clock::time_point deadline) {
  Selection sel;
  const int n = static_cast<int>(variants.size());
  sel.stats.resize(static_cast<std::size_t>(n));
  if (n == 0) return sel;
  const PlannerParams& P = evaluator.params();
  std::vector<std::vector<Sample>> samples(static_cast<std::size_t>(n));
  std::vector<int> alive(static_cast<std::size_t>(n));
  std::iota(alive.begin(), alive.end(), 0);
  int target = P.samples_first_round;

  struct Task {
    int variant;
    int k;
  };
  std::vector<Task> tasks;
  for (;;) {
    tasks.clear();
    for (const int j : alive) {
      auto& s = samples[static_cast<std::size_t>(j)];
      const int have = static_cast<int>(s.size());
      if (have < target) s.resize(static_cast<std::size_t>(target));
      for (int k = have; k < target; ++k) tasks.push_back({j, k});
    }
    pool.run(static_cast<int>(tasks.size()), [&](int t, int worker) {
      if (std::chrono::steady_clock::now() >= deadline) return;
      const Task task = tasks[static_cast<std::size_t>(t)];
      const Variant& v = variants[static_cast<std::size_t>(task.variant)];
      Scratch& sc = scratch[static_cast<std::size_t>(worker)];
      sc.rng.seed(sampleSeed(P, seed, task.variant, task.k));
      const physics::ShotParams noisy = noise.applied(v.shot.params, sc.rng);
      const Outcome o =
          evaluator.simulate(placed[static_cast<std::size_t>(v.placement)], v.shot, noisy, sc);
      Sample& out =
          samples[static_cast<std::size_t>(task.variant)][static_cast<std::size_t>(task.k)];
      out.value = static_cast<float>(o.value);
      out.kept = o.kept;
      out.foul = o.foul;
      out.lost = o.lost;
      out.done = true;
    });
    ++sel.rounds;
    // Statistics over the finished samples, summed in index order (bitwise reproducible).
    for (const int j : alive) {
      VariantStats st;
      double sum = 0.0;
      int kept = 0, fouls = 0, lost = 0;
      for (const Sample& s : samples[static_cast<std::size_t>(j)]) {
        if (!s.done) continue;
        ++st.samples;
        sum += s.value;
        kept += s.kept;
        fouls += s.foul;
        lost += s.lost;
      }
      if (st.samples > 0) {
        st.mean = sum / st.samples;
        st.success = static_cast<double>(kept) / st.samples;
        st.foul = static_cast<double>(fouls) / st.samples;
        st.lost = static_cast<double>(lost) / st.samples;
      }
      sel.total_samples += st.samples - sel.stats[static_cast<std::size_t>(j)].samples;
      sel.stats[static_cast<std::size_t>(j)] = st;
    }
    const auto better = [&](int a, int b) {
      const VariantStats& x = sel.stats[static_cast<std::size_t>(a)];
      const VariantStats& y = sel.stats[static_cast<std::size_t>(b)];
      if ((x.samples > 0) != (y.samples > 0)) return x.samples > 0;
      if (x.mean != y.mean) return x.mean > y.mean;
      return a < b;
    };
    std::sort(alive.begin(), alive.end(), better);
    if (std::chrono::steady_clock::now() >= deadline) {
      sel.deadline_hit = true;
      break;
    }
    if (alive.size() == 1) {
      if (target >= P.samples_total) break;
      target = P.samples_total;
      continue;
    }
    alive.resize((alive.size() + 1) / 2);
    target = std::min(P.samples_total, target * 2);
  }
  sel.best = alive.front();
  if (sel.stats[static_cast<std::size_t>(sel.best)].samples == 0) {
    // The deadline passed before any sample: fall back on the noiseless prior.
    sel.best = 0;
    for (int j = 1; j < n; ++j) {
      if (variants[static_cast<std::size_t>(j)].prior >
          variants[static_cast<std::size_t>(sel.best)].prior) {
        sel.best = j;
      }
    }
  }
  return sel;
}

}  // namespace ghostball::agent::planner
