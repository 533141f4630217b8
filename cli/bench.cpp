#include "cli/bench.h"

#include <time.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <ostream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "cli/fnv1a.h"
#include "cli/json_io.h"
#include "cli/oracle.h"
#include "physics/constants.h"
#include "physics/rack.h"
#include "physics/rng.h"
#include "physics/simulator.h"

namespace ghostball::cli {
namespace {

using namespace ghostball::physics;

// CPU time of the calling thread, s: on a single-threaded loop it equals the wall time of a
// quiet machine, and other processes sharing the cores (builds, CI) do not inflate it.
double threadSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double uniform(Rng& rng, double lo, double hi) {
  return lo + (hi - lo) * rng.uniform();
}

// FNV-1a over the bytes of the final positions and states.
struct Hasher : Fnv1a {
  using Fnv1a::add;
  void add(const TableState& s) {
    for (const Ball& ball : s) {
      add(&ball.pos.x, sizeof(double));
      add(&ball.pos.y, sizeof(double));
      const auto st = static_cast<std::uint8_t>(ball.state);
      add(&st, 1);
    }
  }
};

}  // namespace

Workload breakWorkload(int count, std::uint64_t seed) {
  Workload w{"break", {}};
  Rng rng(seed);
  Simulator sim;
  while (static_cast<int>(w.cases.size()) < count) {
    BenchCase c{rackEightBall(rng), {}};
    c.shot = {uniform(rng, -5, 5), uniform(rng, -5, 5), uniform(rng, 5, 15),
              uniform(rng, 268.5, 271.5), uniform(rng, 4, 10)};
    TableState probe = c.state;
    if (sim.simulate(probe, c.shot).error == ShotError::kInvalidCueParams) continue;
    w.cases.push_back(c);
  }
  return w;
}

Workload typicalWorkload(int count, std::uint64_t seed) {
  Workload w{"typical", {}};
  Rng rng(seed);
  Simulator sim;
  constexpr double R = kBallRadius;
  while (static_cast<int>(w.cases.size()) < count) {
    BenchCase c;
    const int object_balls = 3 + static_cast<int>(rng.uniform() * 6);  // 3..8
    for (BallId id = 0; id <= object_balls; ++id) {  // the cue ball and 1..object_balls
      for (int attempt = 0; attempt < 100; ++attempt) {
        const Vec2 p{uniform(rng, R, kTableWidth - R), uniform(rng, R, kTableLength - R)};
        bool free = true;
        for (const Ball& b : c.state) free = free && norm(b.pos - p) > 2 * R + 1e-4;
        if (!free) continue;
        c.state.setBall(id, BallState::kStationary, p);
        break;
      }
    }
    c.shot = {uniform(rng, -10, 10), uniform(rng, -10, 10), uniform(rng, 5, 30),
              uniform(rng, 0, 360), uniform(rng, 1, 3)};
    TableState probe = c.state;
    if (sim.simulate(probe, c.shot).error == ShotError::kInvalidCueParams) continue;
    w.cases.push_back(c);
  }
  return w;
}

Workload fixtureWorkload(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  const nlohmann::json fixture = nlohmann::json::parse(in);
  Workload w{"fixtures", {}};
  for (const auto& c : fixture.at("cases")) {
    w.cases.push_back({tableStateFromJson(c.at("input")), shotFromJson(c.at("shot"))});
  }
  return w;
}

Workload oracleWorkload(const std::string& path) {
  Workload w{"oracle", {}};
  for (const OracleCase& c : readOracleFile(path)) w.cases.push_back({c.input, c.shot});
  return w;
}

BenchResult runWorkload(const Workload& w, int repeats) {
  BenchResult r;
  r.name = w.name;
  r.shots = static_cast<int>(w.cases.size());
  std::vector<TableState> states(w.cases.size());
  Simulator sim;
  for (int rep = 0; rep < repeats; ++rep) {
    for (std::size_t k = 0; k < w.cases.size(); ++k) states[k] = w.cases[k].state;
    long events = 0;
    double simulated = 0.0;
    const double start = threadSeconds();
    for (std::size_t k = 0; k < w.cases.size(); ++k) {
      const ShotOutcome out = sim.simulate(states[k], w.cases[k].shot);
      events += out.summary.num_events;
      simulated += out.summary.duration;
    }
    const double seconds = threadSeconds() - start;
    if (rep == 0 || seconds < r.seconds) r.seconds = seconds;
    r.events = events;
    r.simulated_seconds = simulated;
  }
  Hasher h;
  for (const TableState& s : states) h.add(s);
  r.signature = h.h;
  return r;
}

std::uint64_t combineSignatures(const std::vector<BenchResult>& results) {
  Hasher h;
  for (const BenchResult& r : results) h.add(&r.signature, sizeof r.signature);
  return h.h;
}

void printBench(std::ostream& os, const std::vector<BenchResult>& results) {
  os << std::left << std::setw(10) << "workload" << std::right << std::setw(7) << "shots"
     << std::setw(12) << "shots/s" << std::setw(10) << "us/shot" << std::setw(12) << "events/s"
     << std::setw(13) << "events/shot" << std::setw(10) << "us/event" << std::setw(20)
     << "signature"
     << "\n";
  for (const BenchResult& r : results) {
    const double per_shot = r.seconds / r.shots;
    os << std::left << std::setw(10) << r.name << std::right << std::setw(7) << r.shots
       << std::fixed << std::setprecision(0) << std::setw(12) << r.shots / r.seconds
       << std::setprecision(2) << std::setw(10) << per_shot * 1e6 << std::setprecision(0)
       << std::setw(12) << static_cast<double>(r.events) / r.seconds << std::setprecision(1)
       << std::setw(13) << static_cast<double>(r.events) / r.shots << std::setprecision(3)
       << std::setw(10) << r.seconds / static_cast<double>(r.events) * 1e6 << std::setw(20)
       << std::hex << r.signature << std::dec << "\n";
  }
  os << "signature " << std::hex << combineSignatures(results) << std::dec << "\n";
}

}  // namespace ghostball::cli
