// The conversions the bindings share (bindings.h).
#include <cmath>
#include <string>

#include "physics/preconditions.h"
#include "python/src/bindings.h"

namespace ghostball::python {

namespace {

// FastFiz's preconditions compare in ways a NaN slips through; the server refuses non-finite
// parameters at the protocol, and so does Python.
physics::ShotParams finite(const physics::ShotParams& p) {
  for (double v : {p.a, p.b, p.theta, p.phi, p.v})
    if (!std::isfinite(v)) throw py::value_error("shot parameters must be finite");
  return p;
}

}  // namespace

physics::ShotParams shotParamsFrom(py::handle shot) {
  if (py::hasattr(shot, "a") && py::hasattr(shot, "phi")) {
    return finite({py::cast<double>(shot.attr("a")), py::cast<double>(shot.attr("b")),
                   py::cast<double>(shot.attr("theta")), py::cast<double>(shot.attr("phi")),
                   py::cast<double>(shot.attr("v"))});
  }
  if (!py::isinstance<py::sequence>(shot) || py::isinstance<py::str>(shot) || py::len(shot) != 5)
    throw py::type_error("a shot is (a, b, theta, phi, v): five numbers (mm, mm, deg, deg, m/s)");
  const auto s = py::reinterpret_borrow<py::sequence>(shot);
  return finite({py::cast<double>(s[0]), py::cast<double>(s[1]), py::cast<double>(s[2]),
                 py::cast<double>(s[3]), py::cast<double>(s[4])});
}

physics::Noise noiseFrom(py::handle noise) {
  if (noise.is_none()) return physics::Noise::none();
  if (py::isinstance<physics::Noise>(noise)) return py::cast<physics::Noise>(noise);
  if (py::isinstance<py::float_>(noise) || py::isinstance<py::int_>(noise)) {
    const double factor = py::cast<double>(noise);
    if (!(factor >= 0.0 && factor <= 1000.0))
      throw py::value_error("noise: a factor of E_FastFiz from 0 to 1000");
    return factor == 0.0 ? physics::Noise::none() : physics::Noise::fastfiz(factor);
  }
  throw py::type_error("noise: None, a ghostball.Noise or a factor of E_FastFiz");
}

void raiseBadShot(std::uint32_t bits) {
  const py::object cls = py::module_::import("ghostball.errors").attr("BadShot");
  const std::string names = physics::preconditionBitNames(bits);
  PyErr_SetObject(cls.ptr(), cls("the shot fails FastFiz's preconditions: " + names, bits).ptr());
  throw py::error_already_set();
}

void raiseSimulationError(const std::string& message) {
  const py::object cls = py::module_::import("ghostball.errors").attr("SimulationError");
  PyErr_SetObject(cls.ptr(), cls(message).ptr());
  throw py::error_already_set();
}

}  // namespace ghostball::python
