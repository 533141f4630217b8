// The simulator from Python: one shot with its events, or many shots on all cores with the GIL
// released, each shot's noise seeded from (seed, shot index) so results do not depend on the
// thread count.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "bindings.h"
#include "physics/ball.h"
#include "physics/events.h"
#include "physics/noise.h"
#include "physics/preconditions.h"
#include "physics/rng.h"
#include "physics/seed_mix.h"
#include "physics/simulator.h"
#include "physics/table.h"
#include "physics/table_state.h"

namespace ghostball::python {

namespace {

using physics::ShotError;
using physics::TableState;

// One simulated shot: how it ended, the final table and FastFiz's event list.
struct SimResult {
  std::string outcome = "ok";
  TableState table;
  physics::EventLog events;
  physics::ShotSummary summary;
};

py::object optionalName(bool set, std::string_view name) {
  return set ? py::object(py::str(std::string(name))) : py::object(py::none());
}

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The outcome codes of simulate_many, in the order of SimulateMany.OUTCOMES.
enum Outcome : std::uint8_t { kOk = 0, kBadShot = 1, kPoolfizError = 2, kZeroVector = 3 };

Outcome outcomeOf(ShotError e) {
  switch (e) {
    case ShotError::kNone:
      return kOk;
    case ShotError::kInvalidCueParams:
      return kBadShot;
    case ShotError::kPoolfizError:
      return kPoolfizError;
    case ShotError::kZeroVector:
      return kZeroVector;
  }
  return kPoolfizError;
}

// The results of simulate_many: arrays filled by the worker threads, tables kept in C++ and
// turned into Python objects only when asked for.
struct ManyResult {
  py::array_t<double> positions;  // (N, balls, 2), m
  py::array_t<std::uint8_t> states;
  py::array_t<std::uint8_t> outcomes;
  py::array_t<std::uint32_t> precondition_bits;
  py::array_t<double> executed;  // (N, 5): the parameters simulated, after noise
  std::vector<TableState> tables;
};

SimResult simulateOne(const TableState& table, py::handle shot) {
  const physics::ShotParams params = shotParamsFrom(shot);
  SimResult r;
  r.table = table;
  physics::ShotOutcome out;
  {
    py::gil_scoped_release release;
    physics::Simulator sim;
    out = sim.simulate(r.table, params, &r.events);
  }
  switch (out.error) {
    case ShotError::kNone:
      break;
    case ShotError::kInvalidCueParams:
      raiseBadShot(out.precondition_bits);
    case ShotError::kPoolfizError:
      raiseSimulationError("BadShotException(POOLFIZ_ERROR): the simulation failed");
    case ShotError::kZeroVector:
      raiseSimulationError("Cannot normalize vector with magnitdue 0");
  }
  r.summary = out.summary;
  return r;
}

ManyResult simulateMany(py::handle table_arg, py::handle shots_arg, py::handle noise_arg,
                        std::uint64_t seed, int threads) {
  // One table for every shot, or a sequence of N tables, shot i from table i.
  std::vector<TableState> starts;
  if (py::isinstance<TableState>(table_arg)) {
    starts.push_back(py::cast<TableState>(table_arg));
  } else if (py::isinstance<py::sequence>(table_arg)) {
    for (py::handle t : py::reinterpret_borrow<py::sequence>(table_arg)) {
      if (!py::isinstance<TableState>(t))
        throw py::type_error("table: a TableState or a sequence of TableStates");
      starts.push_back(py::cast<TableState>(t));
    }
  } else {
    throw py::type_error("table: a TableState or a sequence of TableStates");
  }
  const auto shots =
      py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(shots_arg);
  if (!shots || shots.ndim() != 2 || shots.shape(1) != 5)
    throw py::value_error("shots: an (N, 5) array of a, b, theta, phi, v");
  if (threads < 0) throw py::value_error("threads: 0 (every core) or more");
  const physics::Noise noise = noiseFrom(noise_arg);
  const py::ssize_t n = shots.shape(0);
  for (py::ssize_t k = 0; k < 5 * n; ++k)
    if (!std::isfinite(shots.data()[k]))
      throw py::value_error("shots: row " + std::to_string(k / 5) + " is not finite");
  if (starts.size() != 1 && static_cast<py::ssize_t>(starts.size()) != n)
    throw py::value_error("table: one TableState, or one per shot (" + std::to_string(n) + ")");
  // Tables of fewer balls are padded: position NaN, state 0 (NOT_IN_PLAY).
  py::ssize_t balls = 0;
  for (const TableState& t : starts) balls = std::max<py::ssize_t>(balls, t.count);
  const TableState* start_of = starts.data();
  const bool per_shot = starts.size() > 1;
  ManyResult r;
  r.positions = py::array_t<double>({n, balls, py::ssize_t{2}});
  r.states = py::array_t<std::uint8_t>({n, balls});
  r.outcomes = py::array_t<std::uint8_t>(n);
  r.precondition_bits = py::array_t<std::uint32_t>(n);
  r.executed = py::array_t<double>({n, py::ssize_t{5}});
  r.tables.resize(static_cast<std::size_t>(n));
  const double* in = shots.data();
  double* positions = r.positions.mutable_data();
  std::uint8_t* states = r.states.mutable_data();
  std::uint8_t* outcomes = r.outcomes.mutable_data();
  std::uint32_t* bits = r.precondition_bits.mutable_data();
  double* executed = r.executed.mutable_data();
  TableState* tables = r.tables.data();
  const int workers = std::max(
      1,
      std::min<int>(threads > 0 ? threads : static_cast<int>(std::thread::hardware_concurrency()),
                    static_cast<int>(std::max<py::ssize_t>(n, 1))));
  {
    py::gil_scoped_release release;
    std::atomic<py::ssize_t> next{0};
    constexpr py::ssize_t kChunk = 64;
    auto work = [&] {
      // One simulator and one generator per thread: nothing is allocated per shot.
      auto sim = std::make_unique<physics::Simulator>();
      physics::Rng rng(0);
      for (;;) {
        const py::ssize_t start = next.fetch_add(kChunk);
        if (start >= n) return;
        for (py::ssize_t i = start; i < std::min(n, start + kChunk); ++i) {
          const double* p = in + 5 * i;
          physics::ShotParams params{p[0], p[1], p[2], p[3], p[4]};
          if (noise.kind != physics::Noise::Kind::kNone) {
            rng.seed(physics::mixSeed(seed, {static_cast<std::uint64_t>(i)}));
            noise.apply(params, rng);
          }
          TableState& t = tables[i];
          t = start_of[per_shot ? i : 0];
          const physics::ShotOutcome out = sim->simulate(t, params);
          outcomes[i] = outcomeOf(out.error);
          bits[i] = out.precondition_bits;
          double* e = executed + 5 * i;
          e[0] = params.a, e[1] = params.b, e[2] = params.theta, e[3] = params.phi, e[4] = params.v;
          for (py::ssize_t k = 0; k < balls; ++k) {
            const bool present = k < t.count;
            positions[(i * balls + k) * 2] = present ? t.balls[k].pos.x : kNaN;
            positions[(i * balls + k) * 2 + 1] = present ? t.balls[k].pos.y : kNaN;
            states[i * balls + k] = present ? static_cast<std::uint8_t>(t.balls[k].state) : 0;
          }
        }
      }
    };
    std::vector<std::thread> pool;
    for (int w = 1; w < workers; ++w) pool.emplace_back(work);
    work();
    for (auto& t : pool) t.join();
  }
  return r;
}

}  // namespace

void bindSimulate(py::module_& m) {
  py::class_<physics::Noise>(m, "Noise",
                             "Shot noise as FastFiz applies it (spec §11): independent Gaussian "
                             "errors on a, b (mm), theta, phi (degrees) and v (m/s).")
      .def_static("none", &physics::Noise::none, "No noise (FastFiz's NoNoise).")
      .def_static("fastfiz", &physics::Noise::fastfiz, py::arg("factor") = 1.0,
                  "FastFiz's GaussianNoise(factor): E_FastFiz's sigmas (0.5, 0.5, 0.1, 0.125, "
                  "0.075) times `factor`.")
      .def_static(
          "gaussian",
          [](double a, double b, double theta, double phi, double v) {
            for (double s : {a, b, theta, phi, v})
              if (!(s >= 0.0)) throw py::value_error("a standard deviation is >= 0");
            return physics::Noise::gaussian({a, b, theta, phi, v});
          },
          py::arg("a"), py::arg("b"), py::arg("theta"), py::arg("phi"), py::arg("v"),
          "Gaussian noise with these five sigmas.")
      .def_static(
          "from_string",
          [](const std::string& s) {
            auto p = physics::parseNoise(s);
            if (!p)
              throw py::value_error("not a FastFiz noise string: " + physics::describe(p.error()));
            return p.value();
          },
          py::arg("text"), "FastFiz's noise string: '1' or '2 a b theta phi v'.")
      .def("to_string", &physics::formatNoise)
      .def_property_readonly("sigmas",
                             [](const physics::Noise& n) {
                               return py::make_tuple(n.sigma.a, n.sigma.b, n.sigma.theta,
                                                     n.sigma.phi, n.sigma.v);
                             })
      .def(
          "apply",
          [](const physics::Noise& n, py::handle shot, std::uint64_t seed) {
            physics::Rng rng(seed);
            const physics::ShotParams p = n.applied(shotParamsFrom(shot), rng);
            return py::make_tuple(p.a, p.b, p.theta, p.phi, p.v);
          },
          py::arg("shot"), py::arg("seed") = 0,
          "The shot with this noise added (five draws in FastFiz's order, seeded by `seed`).")
      .def("__eq__", [](const physics::Noise& a, const physics::Noise& b) { return a == b; })
      .def("__repr__",
           [](const physics::Noise& n) {
             return "<ghostball.Noise " + physics::formatNoise(n) + ">";
           })
      .def(py::pickle([](const physics::Noise& n) { return physics::formatNoise(n); },
                      [](const std::string& s) { return physics::parseNoise(s).value(); }));

  py::class_<physics::Event>(m, "Event", "One of FastFiz's events (spec §6).")
      .def_readonly("time", &physics::Event::time, "s since the strike")
      .def_property_readonly(
          "type",
          [](const physics::Event& e) { return std::string(physics::eventTypeName(e.type)); })
      .def_property_readonly("ball1", [](const physics::Event& e) { return int(e.ball1); })
      .def_property_readonly("ball2",
                             [](const physics::Event& e) {
                               return e.type == physics::EventType::kBallCollision
                                          ? py::object(py::int_(int(e.ball2)))
                                          : py::object(py::none());
                             })
      .def_property_readonly("rail",
                             [](const physics::Event& e) {
                               return optionalName(e.type == physics::EventType::kRailCollision,
                                                   physics::railName(e.rail));
                             })
      .def_property_readonly("pocket",
                             [](const physics::Event& e) {
                               return optionalName(e.type == physics::EventType::kPocketed,
                                                   physics::pocketName(e.pocket));
                             })
      .def_property_readonly(
          "ball1_state", [](const physics::Event& e) { return int(e.ball1_after.state); },
          "ball1's state number just after the event (spec §3)")
      .def_property_readonly("ball2_state",
                             [](const physics::Event& e) {
                               return e.type == physics::EventType::kBallCollision
                                          ? py::object(py::int_(int(e.ball2_after.state)))
                                          : py::object(py::none());
                             })
      .def("__repr__", [](const physics::Event& e) {
        return "<ghostball.Event " + std::string(physics::eventTypeName(e.type)) +
               " t=" + std::to_string(e.time) + " ball " + std::to_string(int(e.ball1)) + ">";
      });

  py::class_<SimResult>(m, "SimResult", "What simulate() returns.")
      .def_readonly("outcome", &SimResult::outcome, "'ok' (errors raise instead)")
      .def_readonly("table", &SimResult::table, "the final TableState")
      .def_readonly("events", &SimResult::events, "FastFiz's events in order (a list of Event)")
      .def_property_readonly(
          "pocketed",
          [](const SimResult& r) {
            py::list out;
            for (int k = 0; k < r.summary.num_pocketed; ++k)
              out.append(
                  py::make_tuple(int(r.summary.pocketed[k].ball),
                                 std::string(physics::pocketName(r.summary.pocketed[k].pocket))));
            return out;
          },
          "(ball, pocket) in the order they dropped")
      .def_property_readonly("first_ball_hit",
                             [](const SimResult& r) {
                               const auto b = r.summary.firstBallHit();
                               return b == physics::kUnknownBall ? py::object(py::none())
                                                                 : py::object(py::int_(int(b)));
                             })
      .def_property_readonly(
          "duration", [](const SimResult& r) { return r.summary.duration; },
          "s, the time of the last event");

  m.def(
      "mix_seed",
      [](std::uint64_t base, const std::vector<std::uint64_t>& parts) {
        return physics::mixSeed(base, parts);
      },
      py::arg("base"), py::arg("parts"),
      "physics::mixSeed: the one seed mixer (SplitMix64) of the project, for (base, parts...).");

  m.def("simulate", &simulateOne, py::arg("table"), py::arg("shot"),
        "Simulates shot = (a, b, theta, phi, v) on `table` (not modified), no noise. Raises "
        "BadShot (with FastFiz's precondition bits) or SimulationError as FastFiz throws.");

  py::class_<ManyResult>(m, "ManyResult", "What simulate_many() returns.")
      .def_readonly("positions", &ManyResult::positions, "(N, balls, 2) final x, y in m")
      .def_readonly("states", &ManyResult::states, "(N, balls) final state numbers (spec §3)")
      .def_readonly("outcomes", &ManyResult::outcomes,
                    "(N,) 0 ok, 1 bad shot (preconditions), 2 poolfiz error, 3 zero vector")
      .def_readonly("precondition_bits", &ManyResult::precondition_bits, "(N,) FastFiz's bits")
      .def_readonly("executed", &ManyResult::executed, "(N, 5) the parameters simulated")
      .def_property_readonly(
          "tables",
          [](const ManyResult& r) {
            py::list out;
            for (const TableState& t : r.tables) out.append(py::cast(t));
            return out;
          },
          "the N final TableStates (built on each access)")
      .def("table", [](const ManyResult& r, std::size_t i) {
        if (i >= r.tables.size()) throw py::index_error("shot index out of range");
        return r.tables[i];
      });

  m.def("simulate_many", &simulateMany, py::arg("table"), py::arg("shots"),
        py::arg("noise") = py::none(), py::arg("seed") = 0, py::arg("threads") = 0,
        "Simulates each row of the (N, 5) array `shots` from `table` (one TableState, or a "
        "sequence of N: shot i from table i, positions padded with NaN to the largest), with "
        "`noise` (None, a "
        "Noise or a factor) drawn for shot i from (seed, i): the same results at any thread "
        "count. threads=0 uses every core; the GIL is released.");
}

}  // namespace ghostball::python
