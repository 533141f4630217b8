// What a researcher plots: a shot's trajectories sampled in time (physics/replay.h, the analytic
// motion between events) and the pixel position rating of a table for the player to move
// (agent/position/pixel_rating.h, thesis §2.3).
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "agent/players.h"
#include "agent/position/pixel_rating.h"
#include "agent/shots/geometry.h"
#include "bindings.h"
#include "physics/replay.h"
#include "physics/simulator.h"
#include "rules/game_state.h"

namespace ghostball::python {

namespace {

// Every ball at each sample time: times (T,), positions (T, balls, 2), states (T, balls).
py::tuple trajectory(const physics::TableState& table, py::handle shot, double step_s) {
  if (!(step_s >= 1e-4 && step_s <= 1.0)) throw py::value_error("step: 1e-4 to 1 s");
  const physics::ShotParams params = shotParamsFrom(shot);
  physics::TableState end = table;
  physics::EventLog events;
  physics::Simulator sim;
  const physics::ShotOutcome out = sim.simulate(end, params, &events);
  if (out.error == physics::ShotError::kInvalidCueParams) raiseBadShot(out.precondition_bits);
  if (!out.ok()) raiseSimulationError("the simulation failed");
  std::vector<double> times;
  for (double t = 0.0; t < out.summary.duration; t += step_s) times.push_back(t);
  for (const physics::Event& e : events) times.push_back(e.time);
  times.push_back(out.summary.duration);
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  const auto n = static_cast<py::ssize_t>(times.size());
  const py::ssize_t balls = table.count;
  py::array_t<double> t_out(n), positions({n, balls, py::ssize_t{2}});
  py::array_t<std::uint8_t> states({n, balls});
  double* tp = t_out.mutable_data();
  double* pp = positions.mutable_data();
  std::uint8_t* sp = states.mutable_data();
  for (py::ssize_t k = 0; k < n; ++k) {
    tp[k] = times[static_cast<std::size_t>(k)];
    const physics::TableState at = physics::positionsAt(table, events, tp[k]);
    for (py::ssize_t b = 0; b < balls; ++b) {
      pp[(k * balls + b) * 2] = at.balls[b].pos.x;
      pp[(k * balls + b) * 2 + 1] = at.balls[b].pos.y;
      sp[k * balls + b] = static_cast<std::uint8_t>(at.balls[b].state);
    }
  }
  return py::make_tuple(t_out, positions, states);
}

// The margin (degrees) of the easiest direct pot for a cue ball at each cell centre, NaN where
// the cue ball would overlap a ball; (margins (ny, nx), (x0, x1, y0, y1) in m).
py::tuple pixelRating(const rules::GameState& state, double cell) {
  if (!(cell >= 0.002 && cell <= 0.2)) throw py::value_error("cell: 0.002 to 0.2 m");
  agent::position::PixelOptions options;
  options.cell = cell;
  options.pocketable = 0;
  for (physics::BallId id : agent::legalTargets(state))
    options.pocketable |= agent::shots::ballBit(id);
  const agent::position::PixelGrid grid = agent::position::pixelRating(state.table, options);
  py::array_t<float> margins({py::ssize_t{grid.ny}, py::ssize_t{grid.nx}});
  auto m = margins.mutable_unchecked<2>();
  for (int j = 0; j < grid.ny; ++j)
    for (int i = 0; i < grid.nx; ++i) {
      const float v = grid.at(i, j).margin_deg;
      m(j, i) = v == agent::position::kUnrated ? std::numeric_limits<float>::quiet_NaN() : v;
    }
  const double x0 = grid.origin.x, y0 = grid.origin.y;
  return py::make_tuple(margins,
                        py::make_tuple(x0, x0 + grid.nx * grid.cell, y0, y0 + grid.ny * grid.cell));
}

}  // namespace

void bindAnalysis(py::module_& m) {
  m.def("trajectory", &trajectory, py::arg("table"), py::arg("shot"), py::arg("step") = 0.01,
        "A shot's balls sampled every `step` s and at every event: (times (T,), positions "
        "(T, balls, 2) in m, states (T, balls)). Raises BadShot or SimulationError as simulate.");
  m.def("pixel_rating", &pixelRating, py::arg("state"), py::arg("cell") = 0.02,
        "The pixel position rating for the player to move (thesis §2.3): the angular margin in "
        "degrees of the easiest direct pot from each cell, NaN where the cue ball cannot be; "
        "returns (margins (ny, nx), extent (x0, x1, y0, y1) in m) for matplotlib's imshow.");
}

}  // namespace ghostball::python
