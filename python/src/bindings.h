// The pieces of the `ghostball._ghostball` extension, one per concept (python/CMakeLists.txt),
// and the conversions they share. Nothing here is used by the C++ engine: the engine knows
// nothing of Python.
#pragma once

#include <pybind11/pybind11.h>

#include "physics/noise.h"
#include "physics/shot_params.h"

namespace ghostball::python {

namespace py = pybind11;

void bindTable(py::module_& m);     // TableState, ball states, the racks
void bindSimulate(py::module_& m);  // Noise, simulate, simulate_many, events
void bindGame(py::module_& m);      // GameState, Shot, execute_shot
void bindPlayers(py::module_& m);   // Player (random, greedy, jpool): decide and plan
void bindAnalysis(py::module_& m);  // trajectory, pixel_rating
void bindEval(py::module_& m);      // eval_command, eval_merge: the CLI's eval in process

// A shot's five parameters (a, b in mm; theta, phi in degrees; v in m/s) from a sequence of five
// numbers or from an object with attributes a, b, theta, phi and v. TypeError otherwise.
physics::ShotParams shotParamsFrom(py::handle shot);

// `noise` as a Noise: None (no noise), a Noise, or a number (FastFiz's GaussianNoise factor).
physics::Noise noiseFrom(py::handle noise);

// Raises ghostball.BadShot (python/ghostball/errors.py) carrying FastFiz's precondition bits.
[[noreturn]] void raiseBadShot(std::uint32_t precondition_bits);
// Raises ghostball.SimulationError: FastFiz threw POOLFIZ_ERROR or its zero-vector string.
[[noreturn]] void raiseSimulationError(const std::string& message);

}  // namespace ghostball::python
